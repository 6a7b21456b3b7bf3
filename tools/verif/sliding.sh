#!/bin/sh
# sliding.sh BIN -- data and figures of doc/verification-sliding.md
# (reciprocating sliding: energy balance, elastic limits, the paper's claims).
# Run from the repo root:  sh tools/verif/sliding.sh bin/recip
# Writes doc/data/sliding_*.dat and, with gnuplot, doc/fig/sliding_*.png
# (tools/verif/sliding.gp).  JOBS recip processes at a time (default 2;
# about 15 min of CPU in all; the periodic V_hat = 100 run is 40 cycles).
# The data's headers name no code version (doc/ names no commit): the
# commit that writes them says which code made them.
# Scenes: R = 100 eps, E0/Einf = 0.1, nu = 0.49, stroke 60 eps, MESH 0.5
# unless said otherwise; those of tests/check_energy.sh, check_elastic.sh,
# check_claims.sh.
set -u
BIN=${1:-bin/recip}
TMPV=$(mktemp -d); trap 'rm -rf "$TMPV"' EXIT
mkdir -p doc/data doc/fig
JOBS=${JOBS:-2}

card() { printf '%-10s' "$1"; shift; for _cf in "$@"; do printf '%10s' "$_cf"; done; printf '\n'; }
key() { awk -v k="$2" '$1 == k { v = $2 } END { print (v == "" ? "nan" : v) }' "$1/summary.dat" 2>/dev/null || echo nan; }
# sdeck NAME MU_T|- CUTOFF FN_HAT V_HAT STROKE NCYC H DSTEP [CARD-LINE...]
# ($WT and $PROF, when set, fill the SLIDING fields WTOL and PROFILE)
WT=; PROF=
sdeck() {
    _n=$1 _mu=$2 _c=$3 _f=$4 _v=$5 _s=$6 _nc=$7 _h=$8 _ds=$9; shift 9
    { card TITLE "verification-sliding: $_n"
      card MATERIAL 0.1 0.49
      card INDENTER 100.0
      [ "$_mu" != - ] && card ADHESION "$_mu" "$_c"
      card LOAD "$_f"
      card SLIDING "$_v" "$_s" "$_nc" "$_ds" "$WT" "$PROF"
      card MESH "$_h"
      for _l in "$@"; do echo "$_l"; done
      echo END; } >"$TMPV/$_n.deck"
    echo "$_n" >>"$TMPV/jobs"
}
# run every deck listed in $TMPV/jobs, JOBS at a time; CPU seconds in NAME.time
runjobs() {
    xargs -P "$JOBS" -I{} sh -c '/usr/bin/time -f "%U %S" -o "$1/$2.time" "$0" -q -o "$1/$2" "$1/$2.deck" 2>"$1/$2.err"
        echo $? >"$1/$2.rc"' "$BIN" "$TMPV" {} <"$TMPV/jobs"
    : >"$TMPV/jobs"
    for _r in "$TMPV"/*.rc; do
        [ "$(cat "$_r")" = 0 ] || { echo "sliding.sh: $(basename "$_r" .rc) failed:" >&2; cat "${_r%.rc}.err" >&2; }
    done
}
cpu() { awk 'END { printf "%.1f", $1 + $2 }' "$TMPV/$1.time" 2>/dev/null || echo nan; }
: >"$TMPV/jobs"

# ------------------------------------------------ 1. W against V, four loads
VS="1.0E-3 0.01 0.1 0.3 1.0 3.0 10.0 100.0 1000.0 1.0E4 1.0E5"
for f in -0.0047 -0.0026 0.0042 0.012; do
    for v in $VS; do sdeck "w_${f}_$v" 1.0 "" $f $v 60.0 2 0.5 ""; done
done
for v in $VS; do sdeck "w_na_$v" - "" 0.012 $v 60.0 2 0.5 ""; done
# ------------------------------------------------ 2. energy balance (mesh, PRONY, SINE)
sdeck e_sls05 1.0 "" -0.0047 1.0 60.0 2 0.5 ""
sdeck e_sls025 1.0 "" -0.0047 1.0 60.0 2 0.25 ""
sdeck e_prony 1.0 "" -0.0047 1.0 60.0 2 0.5 "" "$(card PRONY 0.5 0.2)" "$(card PRONY 0.5 5.0)"
PROF=SINE; sdeck e_sine 1.0 "" -0.0047 1.0 60.0 2 0.5 ""; PROF=
sdeck e_v100 1.0 "" -0.0026 100.0 60.0 2 0.5 ""
# ------------------------------------------------ 3. lag, snapshots
SNAPX=$(card OUTPUT SNAPX 0. 5.0 10.0 20.0 40.0)
sdeck l_0.1 1.0 "" -0.0047 0.1 60.0 2 0.5 0.05
for v in 0.01 1.0 10.0 100.0 1000.0; do sdeck "l_$v" 1.0 "" -0.0047 $v 60.0 2 0.5 "" "$SNAPX"; done
for v in 1.0 10.0 100.0; do sdeck "lh_$v" 1.0 "" -0.0047 $v 60.0 2 0.25 ""; done
# ------------------------------------------------ 4. L/L0 at F_hat = -0.0026
for v in 1.0 5.0 10.0 50.0 100.0 500.0 1000.0; do sdeck "x_$v" 1.0 "" -0.0026 $v 60.0 2 0.5 ""; done
for v in 5.0 100.0; do sdeck "xh_$v" 1.0 "" -0.0026 $v 60.0 2 0.25 ""; done
WT=1E-12; sdeck x_100p 1.0 "" -0.0026 100.0 60.0 40 0.5 ""; WT=
# ------------------------------------------------ 5. W against mu_T
for mu in 0.5 1.0 2.0; do sdeck "m_$mu" $mu 4.0 0.012 1.25 80.0 2 0.25 ""; done
sdeck m_2.0f 2.0 4.0 0.012 1.25 60.0 2 0.125 0.25
sdeck m_2.0c 2.0 4.0 0.012 1.25 60.0 2 0.25 ""
runjobs

# ------------------------------------------------ tables
{
echo "# recip verification: W_hat against V_hat (tools/verif/sliding.sh)"
echo "# mu_T = 1 (na: no adhesion), R = 100 eps, E0/Einf = 0.1, nu = 0.49, stroke 60 eps, MESH 0.5, 2 cycles"
echo "# one block per load (gnuplot index): -0.0047, -0.0026, 0.0042, 0.012, 0.012 without adhesion"
echo "# col: V_hat W_hat W_hat_bulk L0_eps Ft_hat_steady reldiff cpu_s"
for f in -0.0047 -0.0026 0.0042 0.012 na; do
    echo "# block: F_hat = $f"
    for v in $VS; do
        n="w_${f}_$v"; [ $f = na ] && n="w_na_$v"
        d="$TMPV/$n"
        awk -v v=$v -v w="$(key $d W_hat)" -v b="$(key $d W_hat_bulk)" -v l="$(key $d L0_eps)" -v ft="$(key $d Ft_hat_steady)" -v c="$(cpu $n)" \
            'BEGIN { printf "%-8s %.6e %.6e %.5f %.6e %+.3e %s\n", v, w, b, l, ft, b / w - 1, c }'
    done
    printf '\n\n'
done
} >doc/data/sliding_W_vs_V.dat

{
echo "# recip verification: energy balance, last cycle (tools/verif/sliding.sh)"
echo "# mu_T = 1, F_hat = -0.0047 (v100: -0.0026), V_hat = 1 (v100: 100), stroke 60 eps"
echo "# col: case h_eps W_hat W_hat_bulk reldiff cycles cpu_s"
for n in e_sls05 e_sls025 e_prony e_sine e_v100; do
    d="$TMPV/$n"
    awk -v n=${n#e_} -v h="$(key $d h_eps)" -v w="$(key $d W_hat)" -v b="$(key $d W_hat_bulk)" -v k="$(key $d cycles_run)" -v c="$(cpu $n)" \
        'BEGIN { printf "%-8s %.4f %.6e %.6e %+.3e %s %s\n", n, h, w, b, b / w - 1, k, c }'
done
} >doc/data/sliding_energy.dat

# lag: F_t dir / |F_n| against the travel after the last -x -> +x reversal
lagrows() {
    awk -v R=100 '!/^#/ && NF >= 13 { n++; c[n] = $2; d[n] = $3; ft[n] = $6; fn[n] = $5 }
        END { for (i = n; i > 1; i--) if (d[i] == 1 && d[i-1] == -1) break
              r = i; c0 = c[r-1]; a = fn[r-1] < 0 ? -fn[r-1] : fn[r-1]; b = ft[r-1] < 0 ? -ft[r-1] : ft[r-1]
              printf "%.5f %+.6e %+.6e\n", 0, ft[r-1] * d[r] / a, ft[r-1] * d[r] / b
              for (j = r; j <= n && (c[j] - c0) * R <= 30; j++) { a = fn[j] < 0 ? -fn[j] : fn[j]
                  printf "%.5f %+.6e %+.6e\n", (c[j] - c0) * R, ft[j] * d[j] / a, ft[j] * d[j] / b } }' "$1"
}
lagval() {
    awk -v R=100 '!/^#/ && NF >= 13 { n++; c[n] = $2; d[n] = $3; ft[n] = $6 }
        END { for (i = n; i > 1; i--) if (d[i] == 1 && d[i-1] == -1) break
              r = i; c0 = c[r-1]
              for (i = r; i <= n && ft[i] * d[i] > 0; i++) ;
              x = i > r ? (c[i-1] + (c[i] - c[i-1]) * ft[i-1] / (ft[i-1] - ft[i]) - c0) * R : 0
              printf "%.4f", x }' "$1"
}
{
echo "# recip verification: friction after the reversal from -x to +x motion (tools/verif/sliding.sh)"
echo "# mu_T = 1, F_hat = -0.0047, stroke 60 eps, MESH 0.5 (V_hat = 0.1: DSTEP 0.05)"
echo "# one block per speed: 0.1, 1, 10, 100, 1000; col: travel/eps  F_t dir/|F_n| (> 0: along the new motion)  F_t dir/|F_t at the reversal|"
for v in 0.1 1.0 10.0 100.0 1000.0; do echo "# block: V_hat = $v, lag $(lagval $TMPV/l_$v/history.dat) eps"; lagrows $TMPV/l_$v/history.dat; printf '\n\n'; done
} >doc/data/sliding_lag.dat
{
echo "# recip verification: lag distance (travel until F_t opposes the motion), mu_T = 1, F_hat = -0.0047 (tools/verif/sliding.sh)"
echo "# col: V_hat lag_eps(MESH 0.5) lag_eps(MESH 0.25)"
for v in 0.1 1.0 10.0 100.0 1000.0; do
    l2=nan; [ -d "$TMPV/lh_$v" ] && l2=$(lagval $TMPV/lh_$v/history.dat)
    echo "$v $(lagval $TMPV/l_$v/history.dat) $l2"
done
} >doc/data/sliding_lagdist.dat

# snapshots at travel 0 and 10 eps
{
echo "# recip verification: pressure p/sigma_max against (x - c)/eps after the last -x -> +x reversal (tools/verif/sliding.sh)"
echo "# mu_T = 1, F_hat = -0.0047; blocks: V_hat = 0.01, 1, 1000 at travel 0, then at travel 10.4 eps"
echo "# col: xc/eps p_hat"
for b in 0 2; do for v in 0.01 1.0 1000.0; do
    echo "# block: V_hat = $v, snapshot $b"
    awk -v b=$b 'BEGIN { k = -1 } /^# block/ { k++ } k == b && !/^#/ && NF == 3 && $2 * 100 > -30 && $2 * 100 < 30 { printf "%.5f %.6e\n", $2 * 100, $3 }' $TMPV/l_$v/snapshots.dat
    printf '\n\n'
done; done
} >doc/data/sliding_snap.dat

# L/L0 over the last cycle; excursion table
exc() { awk '!/^#/ && NF >= 13 && $10 > 0 { n++; d[n] = $3; l[n] = $10 }
        END { for (i = n; i > 1; i--) if (d[i] == -1 && d[i-1] == 1) break
              m = 0; for (j = i; j <= n; j++) { e = l[j] - 1; if (e < 0) e = -e; if (e > m) m = e }
              printf "%.4e", m }' "$1"; }
{
echo "# recip verification: L/L0 against c/R over the last cycle, mu_T = 1, F_hat = -0.0026 (tools/verif/sliding.sh)"
echo "# blocks: V_hat = 1, 5, 10, 50, 100 (2 cycles), 100 periodic (40 cycles); col: r_hat L/L0 (c - c_top)/R"
for n in x_1.0 x_5.0 x_10.0 x_50.0 x_100.0 x_100p; do
    echo "# block: $n"
    awk '!/^#/ && NF >= 13 && $10 > 0 { n++; d[n] = $3; r[n] = $2; l[n] = $10 }
        END { for (i = n; i > 1; i--) if (d[i] == -1 && d[i-1] == 1) break
              top = r[i]; for (j = i; j <= n; j++) if (r[j] > top) top = r[j]
              for (j = i; j <= n; j++) printf "%.6f %.6f %+.6f\n", r[j], l[j], r[j] - top }' $TMPV/$n/history.dat
    printf '\n\n'
done
} >doc/data/sliding_LL0.dat
{
echo "# recip verification: excursion max |L/L0 - 1| over the last cycle, mu_T = 1, F_hat = -0.0026 (tools/verif/sliding.sh)"
echo "# col: V_hat cycles excursion(MESH 0.5) excursion(MESH 0.25) W_hat"
for v in 1.0 5.0 10.0 50.0 100.0 500.0 1000.0; do
    e2=nan; [ -d "$TMPV/xh_$v" ] && e2=$(exc $TMPV/xh_$v/history.dat)
    echo "$v $(key $TMPV/x_$v cycles_run) $(exc $TMPV/x_$v/history.dat) $e2 $(key $TMPV/x_$v W_hat)"
done
echo "100.0 $(key $TMPV/x_100p cycles_run) $(exc $TMPV/x_100p/history.dat) nan $(key $TMPV/x_100p W_hat)"
echo "# per cycle at V_hat = 100 (40 cycles), max |L/L0 - 1| of the +x leg:"
awk '!/^#/ && NF >= 13 && $10 > 0 { if ($3 != pd) { if (n && pd == 1) { k++; printf "#   cycle %d: %.4e\n", k, m } pd = $3; m = 0; n = 0 }
        n++; e = $10 - 1; if (e < 0) e = -e; if (e > m) m = e }
     END { k++; printf "#   cycle %d: %.4e\n", k, m }' $TMPV/x_100p/history.dat
echo "# cycles.dat of the 40-cycle run (cycle W_hat W_hat_bulk reldiff change L0):"
awk '!/^#/ { print "#   " $0 }' $TMPV/x_100p/cycles.dat
} >doc/data/sliding_excursion.dat

{
echo "# recip verification: W_hat against mu_T, V_hat = 1.25, F_hat = 0.012, CUTOFF 4 eps (tools/verif/sliding.sh)"
echo "# col: mu_T stroke_eps h_eps W_hat W_hat_bulk L0_eps cpu_s"
for n in m_0.5 m_1.0 m_2.0 m_2.0c m_2.0f; do
    d=$TMPV/$n; mu=${n#m_}; mu=${mu%c}; mu=${mu%f}
    s=80; case $n in *c|*f) s=60;; esac
    echo "$mu $s $(key $d h_eps) $(key $d W_hat) $(key $d W_hat_bulk) $(key $d L0_eps) $(cpu $n)"
done
} >doc/data/sliding_W_vs_mu.dat

command -v gnuplot >/dev/null && gnuplot tools/verif/sliding.gp
echo "sliding.sh: wrote doc/data/sliding_*.dat$(command -v gnuplot >/dev/null && echo ' and doc/fig/sliding_*.png')"
