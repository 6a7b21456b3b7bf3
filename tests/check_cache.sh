#!/bin/sh
# check_cache.sh BIN -- the cache of G and of loaded starts is a folder a
# user can trust (doc/batch.md, "The cache"; tests/check_gcache.sh checks
# what it holds, and that runs at once share it).
# Objective: (1) without RECIP_GCACHE the cache is $XDG_CACHE_HOME/recip,
# else $HOME/.cache/recip, whatever the working directory: a run started
# in an empty folder with -o elsewhere creates nothing there; a home where
# it cannot be made means no cache, silently.  (2) It is
# bounded by RECIP_GCACHE_MAX, the least recently used entries first: of
# three meshes' G (static decks, MESH 1.0, 0.9, 0.8: about 61, 75 and 95
# KiB), A and B made (their times set 2 h and 1 h ago: no clock races), A
# read again (now the most recent), then C made under a cap that holds
# two: B goes, A and C stay; an entry larger than the cap alone is not
# kept (the run goes on, silent); a malformed cap is warned of.  (3) A run
# that fails (exit 3: a sliding step that cannot converge, tests/
# check_cli.sh (9)) leaves none of the entries it made (its loaded start,
# its G); one interrupted (exit 4) keeps them for its --restart.  (4)
# `recip --cache` lists the entries, `recip --cache clear` removes them,
# `--cache` with a deck is bad usage (exit 2).  (5) The slow tasks of a
# speed sweep share one mesh, so that they share its G and loaded start:
# at mu_T 6.08 (R 100 eps, E0/Einf 0.1, cutoff 4) the relaxed cohesive
# zone is 0.2468 eps; at V_hat 0.01 and 0.0316 the modulus its edges see
# is within 1e-10 and 3.7e-3 of the relaxed one (taken as it: one mesh),
# at 0.1 it is 1.33 times it (another mesh), by the deck.echo's MESH
# comment of each task (no run).  About 1 s.
. tests/lib.sh
case $bin in /*) ;; */*) bin=$(pwd)/$bin ;; esac
unset RECIP_GCACHE RECIP_GCACHE_MAX XDG_CACHE_HOME
# (no error estimate: its companions' meshes would add entries of their own)
mesh() { { card MATERIAL 1.0 0.49; card INDENTER 100; card LOAD 0.012; card MESH "$1"
           card ACCURACY 1E-2 QUADRATIC 0 OFF; echo END; } >"$tmp/m$1.deck"; }
for h in 1.0 0.9 0.8; do mesh $h; done
entries() { ls "$1" 2>/dev/null | grep -c '^[GL]-.*\.bin$'; }

# (1) where it lives
mkdir -p "$tmp/cwd" "$tmp/home"
(cd "$tmp/cwd" && HOME="$tmp/home" "$bin" -q -o "$tmp/o1" "$tmp/m1.0.deck") 2>"$tmp/e1"; rc=$?
if [ $rc -eq 0 ] && [ -z "$(ls -A "$tmp/cwd")" ] && [ "$(entries "$tmp/home/.cache/recip")" = 1 ]; then
    ok "(1) the cache in \$HOME/.cache/recip, nothing made in the working directory"
else fail "(1) HOME: exit $rc, the working directory holds '$(ls -A "$tmp/cwd")', $(entries "$tmp/home/.cache/recip") entries in \$HOME/.cache/recip: $(cat "$tmp/e1")"; fi
(cd "$tmp/cwd" && HOME="$tmp/home" XDG_CACHE_HOME="$tmp/xdg" "$bin" -q -o "$tmp/o2" "$tmp/m1.0.deck") 2>"$tmp/e2"; rc=$?
[ $rc -eq 0 ] && [ -z "$(ls -A "$tmp/cwd")" ] && [ "$(entries "$tmp/xdg/recip")" = 1 ] &&
    ok "(1) with XDG_CACHE_HOME: the cache in \$XDG_CACHE_HOME/recip" ||
    fail "(1) XDG_CACHE_HOME: exit $rc, $(entries "$tmp/xdg/recip") entries in \$XDG_CACHE_HOME/recip"
(cd "$tmp/cwd" && HOME=/proc/nope "$bin" -q -o "$tmp/o3" "$tmp/m1.0.deck") 2>"$tmp/e3"; rc=$?
[ $rc -eq 0 ] && [ ! -s "$tmp/e3" ] && [ -z "$(ls -A "$tmp/cwd")" ] &&
    ok "(1) a home where the cache cannot be made (HOME=/proc/nope): no cache, not a word" ||
    fail "(1) HOME=/proc/nope: exit $rc: $(cat "$tmp/e3")"

# (2) the cap, least recently used first
export RECIP_GCACHE="$tmp/c"
"$bin" -q -o "$tmp/a" "$tmp/m1.0.deck" && fa=$(ls "$tmp/c"/G-*.bin)
"$bin" -q -o "$tmp/b" "$tmp/m0.9.deck" && fb=$(ls "$tmp/c"/G-*.bin | grep -v "$fa")
RECIP_GCACHE="$tmp/c0" "$bin" -q -o "$tmp/c0r" "$tmp/m0.8.deck" && fc=$(ls "$tmp/c0"/G-*.bin)
sa=$(wc -c <"$fa"); sb=$(wc -c <"$fb"); sc=$(wc -c <"$fc")
touch -d '2 hours ago' "$fa"; touch -d '1 hour ago' "$fb"
"$bin" -q -o "$tmp/a2" "$tmp/m1.0.deck"
cap=$((sa + sc + sb / 2))
RECIP_GCACHE_MAX=$cap "$bin" -q -o "$tmp/c1" "$tmp/m0.8.deck" 2>"$tmp/e3"; rc=$?
left=$(ls "$tmp/c" | tr '\n' ' ')
if [ $rc -eq 0 ] && [ "$(key "$tmp/a2" G_cached)" -gt 0 ] && [ -f "$fa" ] && [ ! -f "$fb" ] &&
   [ -f "$tmp/c/$(basename "$fc")" ] && [ ! -s "$tmp/e3" ]; then
    ok "(2) cap $cap bytes (A $sa, B $sb, C $sc): B, the least recently used, removed; A (read again) and C kept"
else fail "(2) cap $cap (A $sa, B $sb, C $sc): exit $rc, left $left: $(cat "$tmp/e3")"; fi
RECIP_GCACHE="$tmp/c2" RECIP_GCACHE_MAX=1K "$bin" -q -o "$tmp/c2r" "$tmp/m1.0.deck" 2>"$tmp/e4"; rc=$?
[ $rc -eq 0 ] && [ "$(entries "$tmp/c2")" = 0 ] && [ ! -s "$tmp/e4" ] &&
    ok "(2) RECIP_GCACHE_MAX=1K: an entry larger than the cap is not kept, the run silent" ||
    fail "(2) RECIP_GCACHE_MAX=1K: exit $rc, $(entries "$tmp/c2") entries: $(cat "$tmp/e4")"
RECIP_GCACHE="$tmp/c2" RECIP_GCACHE_MAX=lots "$bin" -q -o "$tmp/c3r" "$tmp/m1.0.deck" 2>"$tmp/e5"; rc=$?
[ $rc -eq 0 ] && grep -q "warning: RECIP_GCACHE_MAX='lots' ignored" "$tmp/e5" &&
    ok "(2) a malformed RECIP_GCACHE_MAX is warned of" || fail "(2) RECIP_GCACHE_MAX=lots: exit $rc: $(cat "$tmp/e5")"

# (3) a failed run keeps nothing, an interrupted one its entries
{ short_sliding | sed 's/^SLIDING .*/SLIDING          1.0      10.0         1       6.0/'
  printf '%-10s%10s%10s%10s%10s%10s\n' SOLVER SURFACE '' '' 12 0
  card ACCURACY 1E-2 QUADRATIC 0 OFF; echo END; } >"$tmp/f.deck"
RECIP_GCACHE="$tmp/cf" "$bin" -q -o "$tmp/f" "$tmp/f.deck" 2>"$tmp/e6"; rc=$?
[ $rc -eq 3 ] && [ "$(entries "$tmp/cf")" = 0 ] &&
    ok "(3) a run that failed (exit 3) left no entry" ||
    fail "(3) a failed run: exit $rc, entries left: $(ls -A "$tmp/cf" 2>/dev/null | tr '\n' ' ')"
{ short_sliding; card ACCURACY 1E-2 QUADRATIC 0 OFF; echo END; } >"$tmp/s.deck"
RECIP_GCACHE="$tmp/ci" RECIP_TEST_RAISE="TERM 60" "$bin" -q -o "$tmp/i" "$tmp/s.deck" 2>/dev/null; rc=$?
n=$(entries "$tmp/ci")
[ $rc -eq 4 ] && [ "$n" = 2 ] && ok "(3) an interrupted run (exit 4) kept its G and its loaded start" ||
    fail "(3) an interrupted run: exit $rc, $n entries"

# (4) recip --cache, --cache clear
"$bin" --cache >"$tmp/l1" 2>&1; r1=$?
"$bin" --cache clear >"$tmp/l2" 2>&1; r2=$?
"$bin" --cache list >"$tmp/l3" 2>&1; r3=$?
"$bin" --cache "$tmp/s.deck" >/dev/null 2>&1; r4=$?
if [ $r1 -eq 0 ] && grep -q "$(basename "$fa")" "$tmp/l1" && grep -q "$(basename "$fc")" "$tmp/l1" &&
   grep -q "recip: 2 entries" "$tmp/l1" && [ $r2 -eq 0 ] && grep -q 'removed 2 entries' "$tmp/l2" &&
   [ "$(entries "$tmp/c")" = 0 ] && [ $r3 -eq 0 ] && grep -q 'recip: 0 entries' "$tmp/l3" && [ $r4 -eq 2 ]; then
    ok "(4) --cache lists the 2 entries, --cache clear removes them, --cache DECK exits 2"
else fail "(4) --cache: exits $r1 $r2 $r3 $r4: $(cat "$tmp/l1" "$tmp/l2" "$tmp/l3")"; fi
# (5) one mesh for the slow tasks of a speed sweep
{ card MATERIAL 0.1 0.49; card INDENTER 100; card ADHESION 6.08 4; card LOAD 0.012
  card SLIDING 1.0 120 20; card RUNIN 0 STEADY; card SWEEP V_HAT LIST 0.01 0.0316 0.1
  echo END; } >"$tmp/v.deck"
for t in 0 1 2; do "$bin" --echo --task $t "$tmp/v.deck" | grep '^\$   MESH' >"$tmp/v$t"; done
if [ -s "$tmp/v0" ] && cmp -s "$tmp/v0" "$tmp/v1" && ! cmp -s "$tmp/v0" "$tmp/v2"; then
    ok "(5) V_hat 0.01 and 0.0316 on one mesh, 0.1 on its own"
else fail "(5) the sweep's meshes: $(cat "$tmp/v0" "$tmp/v1" "$tmp/v2")"; fi
exit $bad
