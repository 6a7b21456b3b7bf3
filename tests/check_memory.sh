#!/bin/sh
# check_memory.sh BIN -- the memory ceiling comes from the machine, can be
# set, and its refusal says what the deck can change (doc/interface.md,
# RECIP_MEM_MAX).
# Objective: (1) RECIP_MEM_MAX sets the ceiling: a static adhesive deck
# at mu_T 20, G dense (about 24 GiB by the estimate) is checked fine under
# RECIP_MEM_MAX=64G (--list exits 0: a ceiling above recip's old fixed
# 16 GiB) and refused under 16G; a refusal exits 2 before anything is
# written and names the ceiling's source and what this kind of deck can
# change: a static deck MESH H/EPS and FINE/EPS, never a stroke; an
# APPROACH deck DMAX/EPS; a sliding deck STROKE/EPS and RUNIN TRAVEL/EPS.
# (2) Without RECIP_MEM_MAX, SLURM's allocation is a ceiling
# (SLURM_MEM_PER_NODE; SLURM_MEM_PER_CPU times SLURM_CPUS_PER_TASK, in MB),
# and RECIP_MEM_MAX wins over it.  (3) --echo shows the estimate and
# whether it fits.  (4) A malformed RECIP_MEM_MAX is warned of.  No run is
# made: the checks read the decks only (well under a second).
. tests/lib.sh
unset RECIP_MEM_MAX SLURM_MEM_PER_NODE SLURM_MEM_PER_CPU SLURM_CPUS_PER_TASK
# (G dense, PRODUCT FFT: compressed, as AUTO holds it, it needs about 4 GiB)
{ card MATERIAL 0.1 0.49; card INDENTER 100; card ADHESION 20; card LOAD 0.012
  card SOLVER SURFACE "" "" "" "" "" FFT; echo END; } >"$tmp/mu20.deck"
{ card MATERIAL 0.1 0.49; card INDENTER 100; card ADHESION 1.0; card APPROACH 2.0 -5.0; echo END; } >"$tmp/appr.deck"
# refused MAX DECK WHAT PATTERN [NOT]: exit 2, nothing written, PATTERN in the message (and not NOT)
refused() {
    RECIP_MEM_MAX=$1 "$bin" -q -o "$tmp/out" "$2" 2>"$tmp/err"; _rc=$?
    if [ $_rc -eq 2 ] && [ ! -e "$tmp/out" ] && grep -q "this run may use (RECIP_MEM_MAX)" "$tmp/err" &&
       grep -Eq "$4" "$tmp/err" && { [ -z "${5:-}" ] || ! grep -Eiq "$5" "$tmp/err"; }; then
        ok "(1) $3 under RECIP_MEM_MAX=$1: exit 2, nothing written: $(head -n 1 "$tmp/err" | sed 's/.*would be needed/... would be needed/' | cut -c 1-200)"
    else fail "(1) $3 under RECIP_MEM_MAX=$1: exit $_rc: $(cat "$tmp/err")"; fi
}
n=$(RECIP_MEM_MAX=64G "$bin" --list "$tmp/mu20.deck" 2>"$tmp/err"); rc=$?
[ $rc -eq 0 ] && [ "$n" = 1 ] && ok "(1) the mu_T 20 static deck under RECIP_MEM_MAX=64G: checked fine (--list exits 0)" ||
    fail "(1) the mu_T 20 static deck under RECIP_MEM_MAX=64G: exit $rc: $(cat "$tmp/err")"
refused 16G "$tmp/mu20.deck" "the mu_T 20 static deck" 'about 2[0-9.]* GiB would be needed.*MESH H/EPS.*MESH FINE/EPS' 'stroke'
refused 1M "$tmp/appr.deck" "an APPROACH deck" 'MESH H/EPS.*APPROACH DMAX/EPS' 'stroke'
refused 1M input/default.deck "the default sliding deck" 'MESH H/EPS.*RUNIN TRAVEL/EPS.*SLIDING STROKE/EPS'
# (2) SLURM's allocation
SLURM_MEM_PER_NODE=1000 "$bin" --list "$tmp/mu20.deck" >/dev/null 2>"$tmp/e1"; r1=$?
SLURM_MEM_PER_CPU=1000 SLURM_CPUS_PER_TASK=2 "$bin" --list "$tmp/mu20.deck" >/dev/null 2>"$tmp/e2"; r2=$?
SLURM_MEM_PER_NODE=1000 RECIP_MEM_MAX=64G "$bin" --list "$tmp/mu20.deck" >/dev/null 2>"$tmp/e3"; r3=$?
if [ $r1 -eq 2 ] && grep -q 'more than the 1000 MiB this run may use (SLURM_MEM_PER_NODE; RECIP_MEM_MAX overrides it)' "$tmp/e1" &&
   [ $r2 -eq 2 ] && grep -q 'more than the 1.953 GiB this run may use (SLURM_MEM_PER_CPU' "$tmp/e2" && [ $r3 -eq 0 ]; then
    ok "(2) SLURM_MEM_PER_NODE, SLURM_MEM_PER_CPU x SLURM_CPUS_PER_TASK are ceilings, RECIP_MEM_MAX wins"
else fail "(2) SLURM: exits $r1 $r2 $r3: $(cat "$tmp/e1" "$tmp/e2" "$tmp/e3")"; fi
# (3) --echo
RECIP_MEM_MAX=16G "$bin" --echo "$tmp/mu20.deck" >"$tmp/echo1" 2>&1
RECIP_MEM_MAX=64G "$bin" --echo "$tmp/mu20.deck" >"$tmp/echo2" 2>&1
"$bin" --echo input/default.deck >"$tmp/echo3" 2>&1
if grep -q '^\$   MEMORY    about 2[0-9.]* GiB at most: DOES NOT FIT in the 16 GiB this run may use (RECIP_MEM_MAX): recip refuses to run it$' "$tmp/echo1" &&
   grep -q '^\$   MEMORY    about 2[0-9.]* GiB at most: fits in the 64 GiB this run may use (RECIP_MEM_MAX)$' "$tmp/echo2" &&
   grep -Eq '^\$   MEMORY    about [0-9.]+ MiB at most: fits in ' "$tmp/echo3" &&
   "$bin" --echo "$tmp/echo1" >/dev/null 2>&1; then
    ok "(3) --echo: '$(grep MEMORY "$tmp/echo1")'; the default deck: '$(grep MEMORY "$tmp/echo3")'"
else fail "(3) --echo's MEMORY line: $(grep -h MEMORY "$tmp/echo1" "$tmp/echo2" "$tmp/echo3")"; fi
# (4) a malformed value
RECIP_MEM_MAX=plenty "$bin" --list input/default.deck >/dev/null 2>"$tmp/e4"; rc=$?
[ $rc -eq 0 ] && grep -q "warning: RECIP_MEM_MAX='plenty' ignored" "$tmp/e4" &&
    ok "(4) a malformed RECIP_MEM_MAX is warned of and ignored" || fail "(4) RECIP_MEM_MAX=plenty: exit $rc: $(cat "$tmp/e4")"
exit $bad
