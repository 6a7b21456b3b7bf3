#!/bin/sh
# accuracy.sh -- doc/verification-accuracy.md and doc/performance.md
# ("Accuracy against CPU"): the map's eight scenes with a reference, each
# at ACCURACY RTOL 1e-1, 1e-2 and 1e-3, everything else at its default
# (one BLAS thread, no G cache), into doc/data/accuracy.dat; then
# tools/verif/accuracy.gp draws doc/fig/accuracy.png.  The references W*
# are those of verification-accuracy.md sec. 2 (recip at fine settings,
# extrapolated).  About an hour of CPU, most of it at 1e-3.
#   sh tools/verif/accuracy.sh [BIN]
BIN=${1:-bin/recip}
OUT=${OUT:-output/verif/accuracy}
. tools/verif/lib.sh
export OPENBLAS_NUM_THREADS=1 RECIP_GCACHE=off
mkdir -p "$OUT"
dat=doc/data/accuracy.dat
{
echo "# recip accuracy.dat: the error bars against the true error (doc/verification-accuracy.md, doc/performance.md)"
echo "# col 1: scene; col 2: rtol; col 3: W_hat; col 4: W_hat_err; col 5: reference W*; col 6: |W_hat - W*|/W*; col 7: W_hat_err/W_hat; col 8: cpu_s"
echo "# scene rtol W_hat W_hat_err W_ref err_rel bar_rel cpu_s"
# scene mu_T cutoff F_hat V_hat W*
while read -r sc mu cut f v ref; do
    for t in 1E-1 1E-2 1E-3; do
        n=$OUT/$sc-$t
        { card MATERIAL 0.1 0.49; card INDENTER 100.0; card ADHESION "$mu" "$cut"; card LOAD "$f"
          card SLIDING "$v" 60.0 20; card ACCURACY "$t"; echo END; } >"$n.deck"
        runrecip "$n.deck" "$n"
        [ "$rc" = 0 ] || { echo "accuracy.sh: $sc at RTOL $t: exit $rc (see $n.err)" >&2; continue; }
        awk -v sc="$sc" -v t="$t" -v r="$ref" -v cpu="$(awk '$1 == "cpu_s" { print $2 }' "$n/run.info")" \
            '{ v[$1] = $2 } END { w = v["W_hat"]; e = v["W_hat_err"]; x = (w - r) / r; if (x < 0) x = -x
              printf "%s %s %.9e %.4e %.7e %.4e %.4e %.2f\n", sc, t, w, e, r, x, e / w, cpu }' "$n/summary.dat"
    done
done <<'MAP'
M2 2.0 0 0.005 0.01 4.98176e-4
M3 1.0 0 -0.0047 0.1 6.68805e-4
M4 6.08 4.0 -0.009 100 4.739281e-3
M5 1.0 0 -0.0047 1.25 2.307532e-3
M6 0.5 0 0.012 1.0 2.116336e-3
M7 3.0 0 -0.04 10 4.611860e-3
M8 1.0 0 0.012 10000 1.437622e-6
M9 6.08 0 0.012 1.25 8.799058e-2
MAP
} >"$dat.tmp" && mv "$dat.tmp" "$dat"
gnuplot tools/verif/accuracy.gp
