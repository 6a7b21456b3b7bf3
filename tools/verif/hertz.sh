#!/bin/sh
# hertz.sh BIN -- verification study 1: Hertz line contact (no adhesion).
# Run from the repo root:  sh tools/verif/hertz.sh bin/recip
# Reference (doc/theory.md sec. 10): a = R sqrt(4 F_hat/pi) (half-width),
# p0 = E0* sqrt(F_hat/pi); R = 100 eps, nu = 0.49, F_hat = 0.012 (a = 12.36 eps).
# Writes doc/data/hertz_mesh.dat, hertz_depth.dat, hertz_growth.dat and
# doc/fig/hertz_mesh.png, hertz_depth.png.
# 1. mesh: h = a/4 .. a/128 at DEPTH 80 a, GROWTH 1.15, FINE 20 eps; at each
#    h eight loads that move the contact edge across one element (the edge
#    error depends on where the edge falls between two nodes).
# 2. depth: 5 a .. 160 a at h = a/64.  3. growth of the graded far mesh.
set -u
BIN=${1:-bin/recip}
# one BLAS thread per run unless told otherwise (dense solves of a few
# thousand unknowns; two runs may share the machine)
OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1}; export OPENBLAS_NUM_THREADS
. tools/verif/lib.sh
TMPV=$(mktemp -d); trap 'rm -rf "$TMPV"' EXIT
mkdir -p doc/data doc/fig
R=100; F=0.012
A=$(awk -v f=$F -v r=$R 'BEGIN { printf "%.6f", r * sqrt(4 * f / atan2(0, -1)) }')

# hertz_run F H DEPTH GROWTH -> "h_eps L_eps pmax delta a_fit unknowns" in $out
hertz_run() {
    { card TITLE; card MATERIAL 1.0 0.49; card INDENTER $R; card LOAD "$1"
      card MESH "$2" 0 "$3" "$4" 20.0; echo END; } >"$TMPV/h.deck"
    runrecip "$TMPV/h.deck" "$TMPV/o"
    if [ "$rc" -ne 0 ]; then echo "hertz.sh: run failed (F=$1 h=$2 D=$3)" >&2; cat "$TMPV/o.err" >&2; exit 1; fi
    afit=$(awk '!/^#/ && $3 > 0 { n++; X = $2 * $2; Y = $3 * $3; sx += X; sy += Y; sxx += X * X; sxy += X * Y }
        END { b = (n * sxy - sx * sy) / (n * sxx - sx * sx); c = (sy - b * sx) / n; printf "%.9g", sqrt(-c / b) }' "$TMPV/o/profile.dat")
    out="$(key "$TMPV/o" h_eps) $(key "$TMPV/o" L_eps) $(key "$TMPV/o" pmax_E0s) $(key "$TMPV/o" delta_eps) $afit $(key "$TMPV/o" unknowns)"
}
# errors: ea = L/2 / a_H - 1, ep = pmax / p0 - 1 at load f
errs() { echo "$1" | awk -v f="$2" -v r=$R '{ pi = atan2(0, -1); a = r * sqrt(4 * f / pi); p0 = sqrt(f / pi)
    printf "%.6e %.6e %.6e %.9f", $2 / 2 / a - 1, $3 / p0 - 1, $5 / a - 1, $4 }'; }

# 1. mesh refinement
D80=$(awk -v a=$A 'BEGIN { printf "%.5g", 80 * a }')
{
echo "# recip verification: Hertz line contact, mesh refinement (tools/verif/hertz.sh)"
echo "# R/eps = $R, nu = 0.49, F_hat = $F (a_H = $A eps), DEPTH = 80 a, GROWTH 1.15, FINE 20 eps"
echo "# ea = L_eps/2 / a_H - 1 over 8 loads F_hat (1 + j h/(4a)), j = 0..7 (edge swept across one element)"
echo "# col: h/a h_eps max|ea| rms(ea) ea(F) ea_fit(F) ep(F) delta_eps(F) unknowns"
echo "# (ea_fit: a from a least-squares fit of p^2 = p0^2 (1 - x^2/a^2) to the loaded nodes; ep = pmax/p0 - 1)"
for k in 4 8 16 32 64 128; do
    h=$(awk -v a=$A -v k=$k 'BEGIN { printf "%.6g", a / k }')
    mx=0; ss=0
    for j in 0 1 2 3 4 5 6 7; do
        f=$(awk -v j=$j -v k=$k -v f=$F 'BEGIN { printf "%.8f", f * (1 + j / (4 * k)) }')
        hertz_run "$f" "$h" "$D80" 1.15
        e=$(errs "$out" "$f")
        [ $j -eq 0 ] && { e0=$e; o0=$out; }
        ea=${e%% *}
        mx=$(awk -v m=$mx -v e=$ea 'BEGIN { e = e < 0 ? -e : e; print (e > m ? e : m) }')
        ss=$(awk -v s=$ss -v e=$ea 'BEGIN { print s + e * e }')
    done
    set -- $o0; he=$1; nun=$6
    set -- $e0
    awk -v ha=$(awk -v h=$he -v a=$A 'BEGIN{print h/a}') -v he=$he -v mx=$mx -v ss=$ss -v ea=$1 -v ep=$2 -v ef=$3 -v d=$4 -v n=$nun \
        'BEGIN { printf "%.6e %.6e %.4e %.4e %+.4e %+.4e %+.4e %.9f %d\n", ha, he, mx, sqrt(ss / 8), ea, ef, ep, d, n }'
done
} >"$TMPV/mesh.dat"
# delta: the change from the previous (twice coarser) mesh, and the observed
# order from the last three meshes, p = log2(dd(n-1)/dd(n))
awk '/^#/ { print; next } { printf "%s %s\n", $0, (n++ ? sprintf("%+.3e", $8 - prev) : "nan"); prev = $8 }' "$TMPV/mesh.dat" |
    sed 's/^# col: h\/a h_eps max|ea| rms(ea) ea(F) ea_fit(F) ep(F) delta_eps(F) unknowns$/& ddelta(h) = delta(h) - delta(2h)/' >doc/data/hertz_mesh.dat
echo "slope of max|ea| vs h:   $(awk '!/^#/ { print $2, $3 }' doc/data/hertz_mesh.dat | fitslope)"
echo "slope of max|ea| vs h, h >= a/32: $(awk '!/^#/ && $1 > 0.02 { print $2, $3 }' doc/data/hertz_mesh.dat | fitslope)"
echo "slope of |ea_fit| vs h:  $(awk '!/^#/ { print $2, $6 }' doc/data/hertz_mesh.dat | fitslope)"
echo "order of delta from the last three meshes: $(awk '!/^#/ { n++; d[n] = $10 } END { printf "%.2f", log(d[n-1] / d[n]) / log(2) }' doc/data/hertz_mesh.dat)"

# 2. depth at h = a/64
H64=$(awk -v a=$A 'BEGIN { printf "%.6g", a / 64 }')
{
echo "# recip verification: Hertz line contact, substrate depth (tools/verif/hertz.sh)"
echo "# R/eps = $R, nu = 0.49, F_hat = $F, h = a/64, GROWTH 1.15, FINE 20 eps, WIDTH auto = 2 (FINE + DEPTH)"
echo "# ddelta = delta(D) - delta(D/2); half-space 2D theory: 2 F ln2 / (pi E0*) = $(awk -v f=$F -v r=$R 'BEGIN { printf "%.6f", 2 * f * r * log(2) / atan2(0, -1) }') per doubling"
echo "# col: D/a D_eps ea ea_fit ep delta_eps ddelta"
prev=""
for k in 5 10 20 40 80 160; do
    d=$(awk -v a=$A -v k=$k 'BEGIN { printf "%.6g", k * a }')
    hertz_run $F "$H64" "$d" 1.15
    set -- $(errs "$out" $F)
    dd=$(awk -v p="$prev" -v d=$4 'BEGIN { if (p == "") print "nan"; else printf "%.6f", d - p }')
    printf '%d %s %+.4e %+.4e %+.4e %.6f %s\n' $k "$d" "$1" "$3" "$2" "$4" "$dd"
    prev=$4
done
} >doc/data/hertz_depth.dat

# 3. growth of the graded far mesh at h = a/64, D = 80 a
{
echo "# recip verification: Hertz line contact, growth ratio of the graded mesh (tools/verif/hertz.sh)"
echo "# R/eps = $R, F_hat = $F, h = a/64, DEPTH 80 a"
echo "# col: growth ea ep delta_eps unknowns"
for g in 1.05 1.1 1.15 1.3; do
    hertz_run $F "$H64" "$D80" $g
    set -- $out; nun=$6
    set -- $(errs "$out" $F)
    printf '%s %+.4e %+.4e %.6f %d\n' $g "$1" "$2" "$4" "$nun"
done
} >doc/data/hertz_growth.dat
cat doc/data/hertz_mesh.dat doc/data/hertz_depth.dat doc/data/hertz_growth.dat
gnuplot tools/verif/hertz.gp
