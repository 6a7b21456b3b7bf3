#!/bin/sh
# check_units.sh BIN -- decks in physical units (doc/deck.md, cards in
# physical units) against their dimensionless twins.
# Objective: a deck in physical units runs exactly its twin, the deck of
# the same groups typed in MATERIAL, INDENTER, ADHESION, LOAD, SLIDING,
# APPROACH and PRONY: (1) the echo's groups are the twin's values, and the
# echo reads back to itself; (2) a sliding run (SOLID, CYLINDER, WORK,
# FORCE, MOTION V and STROKE), a Prony sliding run (ARM), an approach
# (MOTION V) and a static LOAD (FORCE) give tables identical byte for
# byte to the twin's, and summary.dat holds the twin's keys with the same
# values; (3) the SI keys are those values times their units (W_J_m =
# W_hat E0* R l0, Fn_N_m = Fn_hat E0* R, L_m = L_eps eps, pmax_Pa = pmax_E0s
# E0*; to 1e-11 relative: both are printed to 12 digits), and the
# result line says them; (4) a sweep of FN (N/m) is the sweep of FN_HAT:
# the same tasks, each task's deck the twin's; (5) input/polymer-
# nanowire.deck reads and gives the groups its comments quote.
# The physical values are chosen so that every group is a short decimal
# that both decks hold as the same double (powers of two: E0* = 8 Pa, eps
# = 0.25 m, R = 64 m, nu = 0.25), so "identical" can be asked byte for
# byte; the scene is tests/lib.sh's short sliding one.  About 3 s of CPU.
. tests/lib.sh
export RECIP_GCACHE=off OPENBLAS_NUM_THREADS=1

# E0 = 7.5 Pa, nu = 0.25: E0* = 7.5/0.9375 = 8 Pa; R = 64 m, eps = 0.25 m:
# R/EPS 256; dgamma = 0.125 J/m^2: mu_T^3 = 64 0.125^2/(8^2 0.25^3) = 1;
# FN = -2.4064 N/m: F_hat = FN/(E0* R) = -2.4064/512 = -0.0047; tau = 1 s,
# V = 0.25 m/s: V_HAT = 1; STROKE = 15 m: STROKE/EPS 60; CUTOFF 1.25 m: 5 eps
phys_sliding() {
    card SOLID 7.5 75 0.25 1; card CYLINDER 64; card WORK 0.125 0.25 1.25
    card FORCE -2.4064; card SLIDING '' '' 1 0.5; card MOTION 0.25 15
    card MESH 0.5 300.0 60.0
}
twin_sliding() {
    card MATERIAL 0.1 0.25; card INDENTER 256; card ADHESION 1.0 5.0
    card LOAD -0.0047; card SLIDING 1.0 60.0 1 0.5; card MESH 0.5 300.0 60.0
}
{ echo 'TITLE     units: sliding'; phys_sliding; echo END; } >"$tmp/ps.deck"
{ echo 'TITLE     units: sliding'; twin_sliding; echo END; } >"$tmp/ds.deck"
# Prony arms: E_k 33.75 Pa at 1 s and 0.125 s (WEIGHT 0.5 each, TAU/TAU
# 1 and 0.125; tau = the longest, 1 s); EINF blank: E0 + 67.5 = 75 Pa
{ echo 'TITLE     units: prony'; card SOLID 7.5 '' 0.25; card CYLINDER 64
  card WORK 0.125 0.25 1.25; card FORCE -2.4064; card SLIDING '' '' 1 0.5
  card MOTION 0.25 15; card MESH 0.5 300.0 60.0; card ARM 33.75 1; card ARM 33.75 0.125
  echo END; } >"$tmp/pp.deck"
{ echo 'TITLE     units: prony'; twin_sliding; card PRONY 0.5 1; card PRONY 0.5 0.125
  echo END; } >"$tmp/dp.deck"
# approach: MOTION V 0.5 m/s = V_HAT 2 (its speed without SLIDING)
{ echo 'TITLE     units: approach'; card SOLID 7.5 75 0.25 1; card CYLINDER 64
  card WORK 0.125 0.25 1.25; card APPROACH 0.5 -3 '' 0.1; card MOTION 0.5
  card MESH 0.5 300 60; echo END; } >"$tmp/pa.deck"
{ echo 'TITLE     units: approach'; card MATERIAL 0.1 0.25; card INDENTER 256
  card ADHESION 1.0 5.0; card APPROACH 0.5 -3 2.0 0.1; card MESH 0.5 300 60
  echo END; } >"$tmp/da.deck"
# static, without adhesion: eps = R/100 = 0.64 m, R/EPS 100;
# FN = 0.012 E0* R = 6.144 N/m
{ echo 'TITLE     units: static'; card SOLID 7.5 75 0.25 1; card CYLINDER 64
  card FORCE 6.144; card MESH 1.0; echo END; } >"$tmp/pl.deck"
{ echo 'TITLE     units: static'; card MATERIAL 0.1 0.25; card INDENTER 100
  card LOAD 0.012; card MESH 1.0; echo END; } >"$tmp/dl.deck"

# (1) the echo's groups
want='MATERIAL E0/EINF 0.1, NU 0.25
INDENTER R/EPS 256
ADHESION MU_T 1, CUTOFF/EPS 5
LOAD FN_HAT -0.0047
SLIDING V_HAT 1, STROKE/EPS 60'
# (the echo's auto-values comments after END name ADHESION and SLIDING too:
# only the lines before END are the groups)
got=$("$bin" --echo "$tmp/ps.deck" | sed '/^END/q' | sed -n 's/^\$   \([A-Z][A-Z]*\)  *\(.*\)$/\1 \2/p' | grep -v '^units')
if [ "$got" = "$want" ]; then ok "(1) the echo's groups are the twin's: $(echo "$got" | tr '\n' ';')"
else fail "(1) the echo's groups:"; echo "$got" | sed 's/^/    got  /'; echo "$want" | sed 's/^/    want /'; fi
"$bin" --echo "$tmp/pp.deck" | sed '/^END/q' | grep -q '^\$   PRONY     WEIGHT 0.5, TAU/TAU 0.125$' &&
    "$bin" --echo "$tmp/pp.deck" | grep -q '^\$   units     eps = 0.25 m, tau = 1 s (the longest arm.s), E0\* = 8 Pa, R = 64 m$' &&
    ok "(1) the ARM cards give PRONY WEIGHT 0.5, TAU/TAU 1 and 0.125, tau the longest arm's 1 s" ||
    { fail "(1) the ARM deck's echo:"; "$bin" --echo "$tmp/pp.deck" | grep '^\$   ' | sed 's/^/    /'; }
back=ok
for d in ps pp pa pl; do
    "$bin" --echo "$tmp/$d.deck" >"$tmp/$d.echo" && "$bin" --echo "$tmp/$d.echo" | cmp -s - "$tmp/$d.echo" ||
        { fail "(1) $d.deck: its echo does not read back to itself"; back=no; }
done
[ $back = ok ] && ok "(1) the echoes of the four decks in physical units read back to themselves"
grep -q '^SOLID ' "$tmp/ps.echo" && ! grep -q '^MATERIAL' "$tmp/ps.echo" && grep -q '^SLIDING  *1 ' "$tmp/ps.echo" &&
    ok "(1) the echo writes SOLID (not MATERIAL) and SLIDING with V_HAT and STROKE/EPS blank" ||
    { fail "(1) the echo's cards:"; grep -v '^\$' "$tmp/ps.echo" | sed 's/^/    /'; }

# (2) the twins' tables
keys_of() { awk '!/^#/ && NF { print $1 }' "$1/summary.dat"; }
twin() {   # twin PHYS DIM LABEL
    one "$1"; one "$2"
    if [ "$(cat "$tmp/$1.rc")" != 0 ] || [ "$(cat "$tmp/$2.rc")" != 0 ]; then
        fail "(2) $3: exit $(cat "$tmp/$1.rc") and $(cat "$tmp/$2.rc"): $(head -2 "$tmp/$1.err" "$tmp/$2.err")"; return
    fi
    diffs=""
    for f in "$tmp/$2"/*.dat; do
        b=$(basename "$f")
        [ "$b" = summary.dat ] && continue   # (the physical one adds the SI keys)
        cmp -s "$f" "$tmp/$1/$b" || diffs="$diffs $b"
    done
    for k in $(keys_of "$tmp/$2"); do
        [ "$(key "$tmp/$1" "$k")" = "$(key "$tmp/$2" "$k")" ] || diffs="$diffs summary.dat:$k"
    done
    if [ -z "$diffs" ]; then ok "(2) $3: every table identical to the twin's ($(cd "$tmp/$2" && ls *.dat | grep -v summary | tr '\n' ' ')and the summary keys)"
    else fail "(2) $3: differs from the twin:$diffs"; fi
}
twin ps ds "sliding (SOLID CYLINDER WORK FORCE MOTION)"
twin pp dp "Prony sliding (ARM)"
twin pa da "approach (MOTION V)"
twin pl dl "static LOAD (FORCE, eps = R/100)"

# (3) the SI keys: E0* = 8 Pa, R = 64 m, eps = 0.25 m (0.64 m without WORK), l0 = 15 m
near() {  # near NAME GOT WANT
    awk -v g="$2" -v w="$3" 'BEGIN { d = g - w; if (d < 0) d = -d; s = w < 0 ? -w : w; exit !(g != "" && d <= 1e-11 * s + 1e-300) }' ||
        { fail "(3) $1 = $2, expected $3"; return 1; }
}
si_ok=0
w=$(key "$tmp/ps" W_hat); e=$(key "$tmp/ps" W_hat_err)
near W_J_m "$(key "$tmp/ps" W_J_m)" "$(awk -v w="$w" 'BEGIN { printf "%.12g", w * 8 * 64 * 15 }')" || si_ok=1
near W_err_J_m "$(key "$tmp/ps" W_err_J_m)" "$(awk -v w="$e" 'BEGIN { printf "%.12g", w * 8 * 64 * 15 }')" || si_ok=1
near L0_m "$(key "$tmp/ps" L0_m)" "$(awk -v l="$(key "$tmp/ps" L0_eps)" 'BEGIN { printf "%.12g", l * 0.25 }')" || si_ok=1
near Ft_steady_N_m "$(key "$tmp/ps" Ft_steady_N_m)" "$(awk -v f="$(key "$tmp/ps" Ft_hat_steady)" 'BEGIN { printf "%.12g", f * 512 }')" || si_ok=1
near pulloff_N_m "$(key "$tmp/pa" pulloff_N_m)" "$(awk -v f="$(key "$tmp/pa" pulloff_Fn_hat)" 'BEGIN { printf "%.12g", f * 512 }')" || si_ok=1
near Fn_N_m "$(key "$tmp/pl" Fn_N_m)" 6.144 || si_ok=1
near L_m "$(key "$tmp/pl" L_m)" "$(awk -v l="$(key "$tmp/pl" L_eps)" 'BEGIN { printf "%.12g", l * 0.64 }')" || si_ok=1
near pmax_Pa "$(key "$tmp/pl" pmax_Pa)" "$(awk -v p="$(key "$tmp/pl" pmax_E0s)" 'BEGIN { printf "%.12g", p * 8 }')" || si_ok=1
[ $si_ok = 0 ] && ok "(3) W_J_m $(key "$tmp/ps" W_J_m) = W_hat E0* R l0, L0_m, Ft_steady_N_m, pulloff_N_m, Fn_N_m 6.144, L_m, pmax_Pa: each its key times its unit"
for k in W_J_m Fn_N_m L_m; do
    grep -q "^$k " "$tmp/ds/summary.dat" && fail "(3) the dimensionless deck writes $k"
done
"$bin" -o "$tmp/ps2" "$tmp/ps.deck" 2>"$tmp/ps2.err"
grep -q "^recip: result in SI units: W = .* J/m a cycle +- .* J/m, F_t' (steady) = .* N/m, L0 = .* m" "$tmp/ps2.err" &&
    ok "(3) stderr: $(grep 'result in SI' "$tmp/ps2.err" | cut -c1-110)..." ||
    { fail "(3) no SI result line:"; tail -3 "$tmp/ps2.err" | sed 's/^/    /'; }

# (4) a sweep of FN against the sweep of FN_HAT: -0.0047 and 0.012 of E0* R = 512 N/m
{ echo 'TITLE     units: sweep'; card SOLID 7.5 75 0.25 1; card CYLINDER 64; card FORCE
  card MESH 1.0; card SWEEP FN LIST -2.4064 6.144; echo END; } >"$tmp/pw.deck"
{ echo 'TITLE     units: sweep'; card MATERIAL 0.1 0.25; card INDENTER 100; card LOAD
  card MESH 1.0; card SWEEP FN_HAT LIST -0.0047 0.012; echo END; } >"$tmp/dw.deck"
same=1
[ "$("$bin" --list "$tmp/pw.deck")" = 2 ] || same=0
for k in 0 1; do
    g=$("$bin" --echo --task $k "$tmp/pw.deck" | sed -n 's/^\$   LOAD *FN_HAT //p')
    h=$("$bin" --echo --task $k "$tmp/dw.deck" | awk '$1 == "LOAD" { print $2 }')
    [ -n "$g" ] && [ "$g" = "$h" ] || { same=0; echo "    task $k: FN_HAT $g against $h"; }
done
[ $same = 1 ] && ok "(4) SWEEP FN LIST -2.4064 6.144 (N/m): 2 tasks whose FN_HAT are the twin sweep's -0.0047 and 0.012" ||
    fail "(4) the sweep of FN is not the sweep of FN_HAT"
# (5) input/polymer-nanowire.deck reads, and gives the groups its comments quote
if g=$("$bin" --echo input/polymer-nanowire.deck 2>&1 | sed '/^END/q'); then
    printf '%s\n' "$g" | awk '
        $2 == "MATERIAL" { e = $4 + 0 } $2 == "INDENTER" { r = $4 + 0 } $2 == "ADHESION" { m = $4 + 0 }
        $2 == "LOAD" { f = $4 + 0 } $2 == "SLIDING" { v = $4 + 0; l = $6 + 0 }
        END { exit !(e > 0.0340 && e < 0.0342 && r == 50 && m > 2.04 && m < 2.06 && f > 0.00330 && f < 0.00332 &&
                     v > 5130 && v < 5132 && l == 100) }' &&
        ok "(5) input/polymer-nanowire.deck: the groups its comments quote (E0/EINF 0.0341, R/EPS 50, MU_T 2.05, FN_HAT 0.00331, V_HAT 5131, STROKE/EPS 100)" ||
        { fail "(5) input/polymer-nanowire.deck's groups:"; printf '%s\n' "$g" | grep '^\$   ' | sed 's/^/    /'; }
else fail "(5) input/polymer-nanowire.deck does not read: $g"; fi
exit $bad
