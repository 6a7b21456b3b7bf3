#!/bin/sh
# excursion.sh [BIN [OUTDIR]] -- the contact-length excursion after a
# reversal in the periodic state of the Fig. 4a scene (mu_T = 1,
# E0/Einf = 0.1, nu = 0.49), and what it depends on: the speed, the
# stroke, R/eps and the mean dent left by earlier cycles (doc/excursion.md).
#
#   sh tools/verif/excursion.sh bin/recip output/excursion
#
# BIN defaults to bin/recip, OUTDIR to output/excursion (one folder per
# run, the deck beside it as NAME.deck, stderr as NAME.err).  The runs go
# one at a time (1-10 s each, about 70 s in all; a finished run of the same
# deck in OUTDIR is reused).  EXC_QUICK=1 runs
# only the stroke-60, R = 100 cases.  Prints the tables on stdout.
#
# Every run: LOAD F_hat, SLIDING V_hat STROKE 20 (NCYCLES), the CYCLE
# defaults (ACCEL ANDERSON), no MESH card (automatic mesh), STEP reversals.
# A run counts only if summary.dat says periodic 1 and cycle_err_est is
# within the default CYCLE TOL (1e-4).
#
# The excursion after a reversal (history.dat columns 2 r_hat, 3 dir,
# 9 L/eps): L0 = L on the row before the reversal; over the first half of
# the next leg (travel <= STROKE/2: the second half belongs to the next
# reversal, and after the run-in it would reach the run-in's start),
#   peak   largest L/L0 - 1 (%) and the travel (eps) where it is
#   back   the first travel after the peak with |L/L0 - 1| <= 1%
#          ("-" when the peak is below 1%, "none" if not by mid-leg)
#   min    smallest L/L0 - 1 (%) there, and its travel
#   mid    L/L0 - 1 (%) at mid-leg (the step nearest to half the stroke)
#   before the largest L/L0 - 1 of the leg before the reversal at the same
#          positions (what the place on the track gives)
#   added  the largest (L_after - L_before)/L0 at the same position, and
#          its travel (what the reversal itself adds)
# measured after reversal 1 (end of the run-in, +x to -x: the dent of the
# cycles not there yet), reversal 2 (cycle 1, -x to +x) and the last
# reversal (-x to +x of the last, periodic cycle).  Cycles 1 and 2 are
# always the plain cycle map (the accelerated starts begin at cycle 3), so
# reversals 1 and 2 are the physical first cycle.
#
# The dent: profile.dat column 6 (uy/eps) at the end of the run (the
# indenter at the +x end of the track, x from its axis, the track
# -STROKE < x < 0) of the periodic run, against that of the same deck with
# NCYCLES 1 (after cycle 1): uy at x = +40 eps (ahead, never traveled),
# -STROKE/2 (mid-track), -STROKE (the far end of the track), and the
# mean of uy over -STROKE <= x <= -20 (off the contact) minus uy at +40.
set -u
BIN=${1:-bin/recip}
OUT=${2:-output/excursion}
mkdir -p "$OUT" || exit 1
NC=20

card() { printf '%-10s' "$1"; shift; for _f in "$@"; do printf '%10s' "$_f"; done; printf '\n'; }
key() { awk -v k="$2" '$1 == k { v = $2 } END { print (v == "" ? "nan" : v) }' "$1/summary.dat" 2>/dev/null || echo nan; }

# run NAME V_HAT STROKE R FN_HAT NCYCLES: write OUT/NAME.deck, run it into
# OUT/NAME (skipped when a finished run of the same deck is there)
run() {
    _n=$1
    { card TITLE "excursion: $_n"
      card MATERIAL 0.1 0.49
      card INDENTER "$4"
      card ADHESION 1.0
      card LOAD "$5"
      card SLIDING "$2" "$3" "$6"
      echo END; } >"$OUT/$_n.deck.new"
    if [ -f "$OUT/$_n/summary.dat" ] && cmp -s "$OUT/$_n.deck.new" "$OUT/$_n.deck"; then
        rm -f "$OUT/$_n.deck.new"; return 0
    fi
    mv "$OUT/$_n.deck.new" "$OUT/$_n.deck"
    rm -rf "$OUT/$_n"
    "$BIN" -q -o "$OUT/$_n" "$OUT/$_n.deck" 2>"$OUT/$_n.err"
    _rc=$?
    [ $_rc -eq 0 ] || echo "excursion.sh: $_n: exit $_rc (see $OUT/$_n.err)" >&2
    return $_rc
}

# rev DIR R STROKE K: the measures after reversal K (1, 2, ... or 0 = the
# last -x to +x): "peak_% at back min_% at mid_%"
rev() {
    awk -v r="$2" -v l0="$3" -v want="$4" '
    !/^#/ && NF { n++; c[n] = $2; d[n] = $3; L[n] = $9 }
    END {
        k = 0; s = 0
        for (i = 2; i <= n; i++) if (d[i] != d[i - 1]) {
            k++
            if (want > 0 && k == want) s = i - 1
            if (want == 0 && d[i] > 0) s = i - 1
        }
        if (s == 0) { print "nan nan nan nan nan nan nan nan nan"; exit }
        L0 = L[s]; mx = -1e30; mn = 1e30; back = ""; md = 1e30
        for (i = s + 1; i <= n && d[i] == d[s + 1]; i++) {
            t = (c[i] - c[s]) * r; if (t < 0) t = -t
            e = L[i] / L0 - 1
            h = t - l0 / 2; if (h < 0) h = -h
            if (h < md) { md = h; emid = e }
            if (t > l0 / 2 + 1e-9) continue
            if (e > mx) { mx = e; tmx = t; back = "" }
            if (e < mn) { mn = e; tmn = t }
            a = e < 0 ? -e : e
            if (back == "" && mx > 0.01 && a <= 0.01) back = sprintf("%.1f", t)
        }
        if (mx <= 0.01) back = "-"; else if (back == "") back = "none"
        # the leg before the reversal at the same positions: its largest
        # L/L0 - 1 within half a stroke of the reversal, and the largest
        # (L_after - L_before)/L0 (what the reversal itself adds)
        for (ps = s; ps > 1 && d[ps - 1] == d[s]; ps--) ;
        bmx = -1e30; dmx = -1e30
        for (i = s + 1; i <= n && d[i] == d[s + 1]; i++) {
            for (j = s; j > ps; j--)
                if ((c[j] - c[i]) * (c[j - 1] - c[i]) <= 0) break
            if (j == ps) continue
            t = (c[i] - c[s]) * r; if (t < 0) t = -t
            if (t > l0 / 2) continue
            w = (c[j] == c[j - 1]) ? 0 : (c[i] - c[j]) / (c[j - 1] - c[j])
            lb = L[j] + w * (L[j - 1] - L[j])
            if (lb / L0 - 1 > bmx) bmx = lb / L0 - 1
            if ((L[i] - lb) / L0 > dmx) { dmx = (L[i] - lb) / L0; tdmx = t }
        }
        printf "%+.2f %.1f %s %+.2f %.1f %+.2f %+.2f %+.2f %.1f\n", 100 * mx, tmx, back, 100 * mn, tmn, 100 * emid, 100 * bmx, 100 * dmx, tdmx
    }' "$1/history.dat"
}

# ok DIR: "yes" when periodic 1 and cycle_err_est <= 1e-4
ok() {
    awk '$1 == "periodic" { p = $2 } $1 == "cycle_err_est" { e = $2 }
         END { print (p == 1 && e + 0 <= 1e-4) ? "yes" : "NO" }' "$1/summary.dat" 2>/dev/null || echo NO
}

# row NAME V STROKE R FN: one line of the excursion table
row() {
    _d=$OUT/$1
    if [ ! -f "$_d/summary.dat" ]; then printf '%-5s %6s %5s %9s  (failed)\n' "$2" "$3" "$4" "$5"; return; fi
    set -- "$@" "$(key "$_d" L0_eps)" "$(key "$_d" cycles_run)" "$(ok "$_d")"
    printf '%-5s %6s %5s %9s %6.2f %3s %4s |' "$2" "$3" "$4" "$5" "$6" "$7" "$8"
    rev "$_d" "$4" "$3" 1 | awk '{ printf " %6s @%5s %5s |", $1, $2, $3 }'
    rev "$_d" "$4" "$3" 2 | awk '{ printf " %6s @%5s %5s %6s |", $1, $2, $3, $8 }'
    rev "$_d" "$4" "$3" 0 | awk '{ printf " %6s @%5s %5s | %6s %6s @%5s | %6s @%5s %6s\n", $1, $2, $3, $7, $8, $9, $4, $5, $6 }'
}

header() {
    echo "# L/L0 - 1 (%) after a reversal against the travel (eps) from it; L0 = L just before the reversal"
    echo "#   rev 1: end of the run-in (+x to -x); rev 2: cycle 1 (-x to +x); last: the periodic cycle (-x to +x)"
    echo "#   peak @ at: largest L/L0 - 1 and its travel; back: travel where it is back within 1%"
    echo "#   before: largest L/L0 - 1 of the leg before the reversal over the same positions"
    echo "#   (within half a stroke of the reversal); added @ at: largest (L_after - L_before)/L0 at"
    echo "#   the same position there (what the reversal adds to what the position gives)"
    echo "#   min @ at, mid: smallest L/L0 - 1, and at mid-leg; all over the first half of the leg"
    echo "# V     stroke     R    F_hat     L0 cyc  per |  rev 1: peak @   at  back |  rev 2: peak @   at  back  added |   last: peak @   at  back | before  added @   at |    min @   at    mid"
}

VS="10 50 100"
FN=-0.0026

# 1. the speed and the stroke, R/eps = 100, F_hat = -0.0026
STROKES="60 120 240"; [ "${EXC_QUICK:-0}" = 1 ] && STROKES=60
for v in $VS; do for s in $STROKES; do run "v${v}_s${s}_r100" "$v" "$s" 100 "$FN" $NC; done; done
echo "## 1. stroke (R/eps = 100, F_hat = -0.0026)"
header
for v in $VS; do for s in $STROKES; do row "v${v}_s${s}_r100" "$v" "$s" 100 "$FN"; done; done
echo

# 2. R/eps at stroke 60: F_hat R/eps = -0.26 held (F_n/(E0* eps), the
#    same fraction of the pull-off, which scales as eps/R at fixed mu_T),
#    and F_hat = -0.0026 held
if [ "${EXC_QUICK:-0}" != 1 ]; then
    for v in $VS; do
        run "v${v}_s60_r200" "$v" 60 200 -0.0013 $NC
        run "v${v}_s60_r400" "$v" 60 400 -0.00065 $NC
        run "v${v}_s60_r200f" "$v" 60 200 "$FN" $NC
    done
    echo "## 2. R/eps (stroke 60): F_hat R/eps = -0.26 held (rows with F_hat -0.0013, -0.00065), and F_hat = -0.0026 held"
    header
    for v in $VS; do
        row "v${v}_s60_r100" "$v" 60 100 "$FN"
        row "v${v}_s60_r200" "$v" 60 200 -0.0013
        row "v${v}_s60_r400" "$v" 60 400 -0.00065
        row "v${v}_s60_r200f" "$v" 60 200 "$FN"
    done
    echo
fi

# 3. the dent: the profile after the periodic cycle against after cycle 1
DS="60"; [ "${EXC_QUICK:-0}" = 1 ] || DS="60 240"
for v in $VS; do for s in $DS; do run "v${v}_s${s}_r100_c1" "$v" "$s" 100 "$FN" 1; done; done
echo "## 3. surface displacement uy/eps (up positive) at the end of the run: the indenter at the +x end of the"
echo "#  track, x from its axis, the track -s < x < 0; after cycle 1 (NCYCLES 1) and after the periodic cycle"
echo "#  ahead: uy(+40), never traveled; mid: uy(-s/2); trough: smallest uy inside the far end (-s < x < -s/2)"
echo "#  and where; ridge: largest uy just outside it (-s-20 < x < -s) and where; relief: ridge - trough"
echo "#  d = periodic - cycle 1 (the displacement the cycles built up)"
echo "# V   stroke  after       ahead     mid  trough @    x   ridge @    x  relief   d_ahead  d_mid"
for v in $VS; do for s in $DS; do
    c1=$OUT/v${v}_s${s}_r100_c1/profile.dat; pe=$OUT/v${v}_s${s}_r100/profile.dat
    [ -f "$c1" ] && [ -f "$pe" ] || { echo "$v $s (missing)"; continue; }
    for w in cycle1 periodic; do
        f=$c1; [ $w = periodic ] && f=$pe
        grep -v '^#' "$c1" | awk -v s="$s" -v v="$v" -v lab="$w" -v f="$f" '
        function at(A, x,   i, b, bi) { b = 1e30; for (i = 1; i <= n; i++) if ((X[i] - x) ^ 2 < b) { b = (X[i] - x) ^ 2; bi = i } return A[bi] }
        NF { n++; X[n] = $2; C[n] = $6 }
        END {
            m = 0; while ((getline ln < f) > 0) { if (ln ~ /^#/ || ln == "") continue; split(ln, a); P[++m] = a[6] }
            for (i = 1; i <= n; i++) U[i] = (lab == "periodic") ? P[i] : C[i]
            tr = 1e30; rg = -1e30
            for (i = 1; i <= n; i++) {
                if (X[i] > -s && X[i] < -s / 2 && U[i] < tr) { tr = U[i]; xt = X[i] }
                if (X[i] > -s - 20 && X[i] < -s && U[i] > rg) { rg = U[i]; xr = X[i] }
            }
            printf "%-4s %5s  %-8s %8.4f %7.4f %7.4f @ %5.1f %7.4f @ %5.1f %7.4f", v, s, lab, at(U, 40), at(U, -s / 2), tr, xt, rg, xr, rg - tr
            if (lab == "periodic") printf "   %+.4f %+.4f", at(P, 40) - at(C, 40), at(P, -s / 2) - at(C, -s / 2)
            printf "\n"
        }'
    done
done; done
