#!/bin/sh
# check_prony.sh BIN -- recip-prony (doc/prony.md): a Prony series fitted to
# measured moduli.
# Objective: (1) data made from a known 6-arm series (E0 = 1 MPa, arms of
# 500 ... 10 MPa at 100 ... 0.001 s, on the times the tool spaces over the
# data's range, 0.01 to 1000 rad/s) give its moduli back to 1e-6
# (relative; the fit's own error is round-off, 1e-13); so do the same data
# given in Hz with tan delta and in MPa (--hz --tan --scale 1e6), as shear
# moduli (--shear, G = E/(2 (1 + nu))), and cut into three temperatures
# shifted back by WLF and by Arrhenius (--tref); (2) data with 1%
# multiplicative Gaussian noise (a seeded Park-Miller generator: the same
# numbers on every machine) are fitted within the noise: the rms relative
# residual between 0.8% and 1.2%, while the fitted curve is within 0.5% (rms)
# of the noiseless one, and --tol 0.012 needs no more arms than the 6 the
# data were made of; (3) a one-arm fit of a standard linear solid's data
# (E0 = 1 MPa, Einf = 10 MPa, tau = 1 s = 1/sqrt(w_min w_max)) writes
# MATERIAL .1 with PRONY 1 1, whose short sliding run gives tables
# identical byte for byte to the SLS deck's (MATERIAL .1 alone), and --si
# writes SOLID 1000000 (EINF blank, E0 + the arm) with ARM 9000000 1; (4) --plot writes the table, the
# script and the picture; (5) a table without its frequency unit, or with
# a modulus <= 0, exits 2; (6) doc/prony.md's worked example: its table
# fed to its command writes the cards it shows, line for line.  About 1 s
# of CPU.
. tests/lib.sh
case $bin in
    *-san) prony=${bin%recip-san}recip-prony-san ;;
    *) prony=$(dirname "$bin")/recip-prony ;;
esac
[ -x "$prony" ] || { fail "no $prony (make builds it beside $bin)"; exit 1; }
export RECIP_GCACHE=off OPENBLAS_NUM_THREADS=1

# the known series: tau_k = 100 10^-(k-1) s, k = 1..6, the times the tool
# spaces over 0.01 .. 1000 rad/s (1/w_min to 1/w_max)
series='E0 = 1e6; split("5e8 2e8 1e8 5e7 2e7 1e7", E, " "); n = 6
        for (k = 1; k <= n; k++) tau[k] = 100 / 10^(k - 1)'
moduli='function mod(w) { a = E0; b = 0; for (k = 1; k <= n; k++) { wt = w * tau[k]; d = 1 + wt * wt; a += E[k] * wt * wt / d; b += E[k] * wt / d } }'
awk "$moduli BEGIN { $series
    for (i = 0; i <= 50; i++) { w = 0.01 * 10^(i / 10); mod(w); printf \"%.17g %.17g %.17g\\n\", w, a, b } }" >"$tmp/exact.dat"
# arms FILE: 0 when FILE's E0 and arms are the series' to 1e-6
arms_ok() {
    awk "BEGIN { $series } \$1 == 0 { if (\$3 < E0 * (1 - 1e-6) || \$3 > E0 * (1 + 1e-6)) bad = 1; n0++ }
         \$1 ~ /^[1-9]/ { k = \$1; if (\$2 < tau[k] * (1 - 1e-6) || \$2 > tau[k] * (1 + 1e-6) ||
             \$3 < E[k] * (1 - 1e-6) || \$3 > E[k] * (1 + 1e-6)) bad = 1; m++ }
         END { exit bad || n0 != 1 || m != 6 }" "$1"
}
"$prony" --rad -n 6 --arms "$tmp/a1" "$tmp/exact.dat" >"$tmp/c1" 2>"$tmp/e1" && arms_ok "$tmp/a1" &&
    ok "(1) a known 6-arm series, rad/s, E' and E'': E0 and the arms back to 1e-6 ($(grep -o 'rms [^,]*' "$tmp/e1"))" ||
    { fail "(1) the known series (rad/s):"; cat "$tmp/e1" "$tmp/a1" | sed 's/^/    /'; }

# the same in Hz, tan delta, MPa
awk '{ printf "%.17g %.17g %.17g\n", $1 / (2 * atan2(0, -1)), $2 / 1e6, $3 / $2 }' "$tmp/exact.dat" >"$tmp/hz.dat"
"$prony" --hz --tan --scale 1e6 -n 6 --arms "$tmp/a2" "$tmp/hz.dat" >/dev/null 2>"$tmp/e2" && arms_ok "$tmp/a2" &&
    ok "(1) the same data in Hz, with tan delta, in MPa (--hz --tan --scale 1e6): the same arms" ||
    { fail "(1) --hz --tan --scale:"; cat "$tmp/e2" "$tmp/a2" | sed 's/^/    /'; }
# as shear moduli, nu = 0.4: G = E/2.8
awk '{ printf "%.17g %.17g %.17g\n", $1, $2 / 2.8, $3 / 2.8 }' "$tmp/exact.dat" >"$tmp/g.dat"
"$prony" --rad --shear --nu 0.4 -n 6 --arms "$tmp/a3" "$tmp/g.dat" >"$tmp/c3" 2>"$tmp/e3" && arms_ok "$tmp/a3" &&
    grep -q '^MATERIAL .* \.4$' "$tmp/c3" &&
    ok "(1) the same as shear moduli (--shear --nu 0.4, E = 2.8 G): the same arms, NU .4 on the card" ||
    { fail "(1) --shear:"; cat "$tmp/e3" "$tmp/a3" "$tmp/c3" | sed 's/^/    /'; }

# three temperatures, each a third of the master curve at its own
# frequencies w / a_T: WLF (C1 8.86, C2 101.6 K; Tref 40 C) and Arrhenius
# (200 kJ/mol)
for law in wlf arr; do
    awk -v law=$law 'BEGIN { R = 8.314462618; split("20 40 60", T, " ") }
        { i = NR - 1; t = T[1 + int(i * 3 / 51)];
          la = law == "wlf" ? -8.86 * (t - 40) / (101.6 + t - 40) : 200e3 / (R * log(10)) * (1 / (t + 273.15) - 1 / 313.15)
          printf "%.17g %.17g %.17g %g\n", $1 / 10^la, $2, $3, t }' "$tmp/exact.dat" >"$tmp/$law.dat"
done
"$prony" --rad --tref 40 --wlf 8.86 101.6 -n 6 --arms "$tmp/a4" "$tmp/wlf.dat" >"$tmp/c4" 2>"$tmp/e4" && arms_ok "$tmp/a4" &&
    "$prony" --rad --tref 40 --arrhenius 200e3 -n 6 --arms "$tmp/a5" "$tmp/arr.dat" >/dev/null 2>"$tmp/e5" && arms_ok "$tmp/a5" &&
    ok "(1) the data at 20, 40, 60 C shifted to a master curve at 40 C, by WLF (8.86, 101.6) and by Arrhenius (200 kJ/mol): the same arms" ||
    { fail "(1) the shifted master curves:"; cat "$tmp/e4" "$tmp/a4" "$tmp/e5" "$tmp/a5" | sed 's/^/    /'; }

# (2) 1% noise: x (1 + 0.01 g), g standard normal by Box-Muller on a
# Park-Miller sequence (seed 12345; 16807 x mod 2^31-1 is exact in doubles)
awk 'BEGIN { s = 12345; M = 2147483647 }
     function u() { s = (16807 * s) % M; return s / M }
     function g() { return sqrt(-2 * log(u())) * cos(2 * atan2(0, -1) * u()) }
     { printf "%.17g %.17g %.17g\n", $1, $2 * (1 + 0.01 * g()), $3 * (1 + 0.01 * g()) }' "$tmp/exact.dat" >"$tmp/noisy.dat"
"$prony" --rad -n 6 --arms "$tmp/an" --plot "$tmp/noisefit" "$tmp/noisy.dat" >"$tmp/cn" 2>"$tmp/en"
rms=$(sed -n 's/.*rms relative residual \([0-9.e+-]*\)%.*/\1/p' "$tmp/en")
# the fitted curve against the noiseless one, rms relative over the points
dev=$(awk "$moduli BEGIN { $series } NR == FNR { if (\$1 == 0) F0 = \$3; else if (\$1 ~ /^[1-9]/) { ft[\$1] = \$2; fe[\$1] = \$3 } next }
     { w = \$1; mod(w); ta = a; tb = b; fa = F0; fb = 0
       for (k = 1; k <= 6; k++) if (k in fe) { wt = w * ft[k]; d = 1 + wt * wt; fa += fe[k] * wt * wt / d; fb += fe[k] * wt / d }
       s += ((fa - ta) / ta)^2 + ((fb - tb) / tb)^2; m += 2 }
     END { printf \"%.3g\", 100 * sqrt(s / m) }" "$tmp/an" "$tmp/exact.dat")
if awk -v r="$rms" -v d="$dev" 'BEGIN { exit !(r >= 0.8 && r <= 1.2 && d <= 0.5) }'; then
    ok "(2) 1% noise: rms relative residual $rms% (within the noise), the fit $dev% (rms) from the noiseless curve"
else fail "(2) 1% noise: rms relative residual '$rms'% (expected 0.8 to 1.2), the fit '$dev'% from the noiseless curve (expected <= 0.5)"; fi
nt=$("$prony" --rad --tol 0.012 --arms "$tmp/at" "$tmp/noisy.dat" 2>&1 >/dev/null | sed -n 's/^recip-prony: \([0-9]*\) arms\{0,1\}, rms.*/\1/p')
[ -n "$nt" ] && [ "$nt" -le 6 ] && ok "(2) --tol 0.012 on the noisy data: $nt arms (no more than the 6 it was made of)" ||
    fail "(2) --tol 0.012: '$nt' arms"

# (3) one arm: the standard linear solid
awk 'BEGIN { for (i = 0; i <= 40; i++) { w = 0.01 * 10^(i / 10); d = 1 + w * w
     printf "%.17g %.17g %.17g\n", w, 1e6 + 9e6 * w * w / d, 9e6 * w / d } }' >"$tmp/sls.dat"
"$prony" --rad -n 1 "$tmp/sls.dat" >"$tmp/sls.cards" 2>/dev/null
"$prony" --rad -n 1 --si "$tmp/sls.dat" >"$tmp/sls.si" 2>/dev/null
if grep -q '^MATERIAL          \.1       \.49$' "$tmp/sls.cards" && grep -q '^PRONY              1         1$' "$tmp/sls.cards" &&
   grep -q '^SOLID        1000000                 \.49$' "$tmp/sls.si" && grep -q '^ARM          9000000         1$' "$tmp/sls.si"; then
    ok "(3) one arm fitted to an SLS: MATERIAL .1 .49 with PRONY 1 1; --si: SOLID 1000000 (EINF blank: E0 + the arm) .49, ARM 9000000 1"
else fail "(3) the one-arm cards:"; cat "$tmp/sls.cards" "$tmp/sls.si" | sed 's/^/    /'; fi
{ grep -v '^\$' "$tmp/sls.cards"; short_sliding | grep -v '^MATERIAL'; echo END; } >"$tmp/fit.deck"
{ short_sliding; echo END; } >"$tmp/sls.deck"
one fit; one sls
same=1
for f in history.dat cycles.dat profile.dat summary.dat; do
    cmp -s "$tmp/fit/$f" "$tmp/sls/$f" || { same=0; echo "    $f differs"; }
done
[ "$(cat "$tmp/fit.rc")" = 0 ] && [ $same = 1 ] &&
    ok "(3) the fitted one-arm deck's sliding run is the SLS deck's, table for table" ||
    fail "(3) the one-arm deck against the SLS (exit $(cat "$tmp/fit.rc")): $(head -2 "$tmp/fit.err")"

# (4) the picture (the table and the script even without gnuplot)
if [ -s "$tmp/noisefit.dat" ] && [ -s "$tmp/noisefit.gp" ] && grep -q "^# block 1" "$tmp/noisefit.dat"; then
    if command -v gnuplot >/dev/null 2>&1; then
        [ -s "$tmp/noisefit.png" ] && ok "(4) --plot: noisefit.dat, noisefit.gp and noisefit.png" || fail "(4) --plot: no noisefit.png"
    else ok "(4) --plot: noisefit.dat and noisefit.gp (no gnuplot: no picture)"; fi
else fail "(4) --plot wrote no table or script"; fi

# (5) refused
"$prony" -n 2 "$tmp/exact.dat" >/dev/null 2>"$tmp/u.err"; rc=$?
awk 'NR == 3 { $2 = -1 } { print }' "$tmp/exact.dat" >"$tmp/neg.dat"
"$prony" --rad -n 2 "$tmp/neg.dat" >/dev/null 2>"$tmp/n.err"; rc2=$?
[ $rc = 2 ] && grep -q -- '--hz or --rad' "$tmp/u.err" && [ $rc2 = 2 ] && grep -q 'neg.dat:3: ' "$tmp/n.err" &&
    ok "(5) no frequency unit: exit 2 ($(cat "$tmp/u.err")); E' <= 0 on line 3: exit 2" ||
    fail "(5) exits $rc and $rc2: $(cat "$tmp/u.err" "$tmp/n.err")"
# (6) doc/prony.md's worked example
doc=doc/prony.md
mkdir -p "$tmp/tut"
awk '/^<!-- table: tut\/dma.dat -->/ { t = 1; next } t && /^```/ { if (in_) exit; in_ = 1; next } t && in_ { print }' "$doc" >"$tmp/tut/dma.dat"
awk '/^<!-- output -->/ { t = 1; next } t && /^```/ { if (in_) exit; in_ = 1; next } t && in_ { print }' "$doc" >"$tmp/want.cards"
cmd=$(awk '/^<!-- command -->/ { t = 1; next } t && /bin\/recip-prony/ { sub(/^ */, ""); print; exit }' "$doc")
args=$(printf '%s\n' "$cmd" | sed -e 's|^bin/recip-prony ||' -e 's| > tut/material.cards$||' -e "s|tut/|$tmp/tut/|g")
if [ -s "$tmp/tut/dma.dat" ] && [ -s "$tmp/want.cards" ] && [ -n "$args" ]; then
    # shellcheck disable=SC2086
    $prony $args >"$tmp/got.cards" 2>"$tmp/doc.err"
    sed "s|$tmp/tut/|tut/|g" "$tmp/got.cards" >"$tmp/got2.cards"
    if cmp -s "$tmp/got2.cards" "$tmp/want.cards"; then
        ok "(6) doc/prony.md: its table and command give the $(grep -c '^PRONY' "$tmp/want.cards") PRONY cards it shows (rms residual $(grep -o 'residual [0-9.]*%' "$tmp/doc.err" | head -1 | cut -d' ' -f2))"
    else fail "(6) doc/prony.md's worked example writes other cards:"; diff "$tmp/want.cards" "$tmp/got2.cards" | sed 's/^/    /'; fi
else fail "(6) doc/prony.md: no table, command or output block found"; fi
exit $bad
