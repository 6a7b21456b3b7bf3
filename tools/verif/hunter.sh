#!/bin/sh
# hunter.sh BIN -- verification study: steady viscoelastic sliding without
# adhesion against Hunter's (1961) half-space solution (tests/hunter.c).
# Run from the repo root:  sh tools/verif/hunter.sh bin/recip
# Scene: E0/Einf = 0.1, nu = 0.49, R = 100 eps, F_hat = 0.012 (relaxed
# Hertz a0 = 12.36 eps, glassy 3.91 eps), retardation time T = 10 tau, so
# the relaxation length is V T = 10 V_hat eps.
# Writes doc/data/hunter.dat (gnuplot index blocks, each with its header)
# and doc/fig/hunter.png.  Takes about 20 min on the (shared) 2-core machine,
# the V_hat = 100 run alone 7 min and V_hat = 30 3 min; QUICK=1 leaves out
# V_hat = 100.  Sequential runs; the oracle is built by make (build/opt/hunter).
#   index 0  oracle: mu, edges, L over V_hat = 1e-3 .. 1e3 (N = 200 panels)
#   index 1  recip on the reference meshes: h = 0.5 eps (0.75 at V_hat = 100),
#            depth max(1000, 10 V T), stroke (minimum run-in) max(50, 4 V T)
#   index 2-5 pressure profiles, recip and oracle, V_hat = 0.1, 1, 3, 10
#   index 6  depth study at V_hat = 1 and 10 (h = 0.5, stroke 50 / 300)
#   index 7  run-in study at V_hat = 10 (h = 0.5, depth 2000)
#   index 8  mesh study at V_hat = 0.01, 0.1, 1, 3 (depth 1000, width 8000)
#   index 9  low speed: spurious friction against h, width and fine zone
#   index 10 oracle convergence in the number of panels N
set -u
BIN=${1:-bin/recip}
QUICK=${QUICK:-0}
TMPV=$(mktemp -d); trap 'rm -rf "$TMPV"' EXIT
mkdir -p doc/data doc/fig
DAT=doc/data/hunter.dat
make -s build/opt/hunter && cp build/opt/hunter "$TMPV/hunter" || exit 1
H="$TMPV/hunter"

card() { printf '%-10s' "$1"; shift; for f in "$@"; do printf '%10s' "$f"; done; printf '\n'; }

# fe E0/EINF V STROKE H WIDTH DEPTH [FINE] -> $fe: "mu L0 b1 b2 steady runin secs h"
# (edges from profile.dat by the code's p^2 extrapolation); profile kept in
# $TMPV/o/profile.dat
fe() {
    { card TITLE "hunter study"; card MATERIAL "$1" 0.49; card INDENTER 100
      card LOAD 0.012; card SLIDING "$2" "$3" 0; card MESH "$4" "$5" "$6" "" "${7:-0}"; echo END; } >"$TMPV/d.deck"
    rm -rf "$TMPV/o"
    t0=$(date +%s.%N)
    if ! "$BIN" -q -o "$TMPV/o" "$TMPV/d.deck" 2>"$TMPV/err"; then
        echo "hunter.sh: recip failed for V_hat=$2 stroke=$3 h=$4 W=$5 D=$6" >&2; cat "$TMPV/err" >&2; fe="nan nan nan nan 0 nan nan nan"; return
    fi
    t1=$(date +%s.%N)
    fe=$(awk -v t="$t0" -v u="$t1" '
        FNR == NR { s[$1] = $2; next }
        /^#/ { next }
        { n++; x[n] = $2; p[n] = $3 }
        END {
            for (i = 1; i <= n; i++) if (p[i] > 0) { if (!i0) i0 = i; i1 = i }
            q0 = p[i0]^2; q1 = p[i0 + 1]^2; e = x[i0] - x[i0 - 1]
            d = q1 > q0 ? q0 * (x[i0 + 1] - x[i0]) / (q1 - q0) : e; b1 = x[i0] - (d < e ? d : e)
            q0 = p[i1]^2; q1 = p[i1 - 1]^2; e = x[i1 + 1] - x[i1]
            d = q1 > q0 ? q0 * (x[i1] - x[i1 - 1]) / (q1 - q0) : e; b2 = x[i1] + (d < e ? d : e)
            printf "%.9g %.9g %.6f %.6f %d %g %.1f %.6g", -s["Ft_hat_steady"] / s["Fn_hat"], s["L0_eps"], b1, b2,
                s["steady"], s["runin_eps"], u - t, s["h_eps"]
        }' "$TMPV/o/summary.dat" "$TMPV/o/profile.dat")
}
# ref V -> $ref: "b1 b2 L mu" of the oracle (N = 200)
ref() { ref=$("$H" -n 200 0.1 100 0.012 "$1" | awk '!/^#/ { print $3, $4, $5, $6 }'); }
# line: V D S  + fe + ref -> a data row with errors
row() {
    echo "$1 $2 $3 $fe $ref" | awk '{ printf "%-8s %-7s %-7s %.6e %.5f %.4f %.4f %d %-6g %-7s %.4g  %.6e %.5f %.4f %.4f  %+.5f %+.5f %+.4f %+.4f\n",
        $1, $2, $3, $4, $5, $6, $7, $8, $9, $10, $11, $15, $14, $12, $13, $4 / $15 - 1, $5 / $14 - 1, $6 - $12, $7 - $13 }'
}
HDR='# V_hat D/eps S/eps mu L0/eps b1/eps b2/eps steady runin/eps secs h/eps  mu_ref L_ref b1_ref b2_ref  err_mu err_L db1 db2'

# ---- index 0: the oracle curve
{
    echo "# index 0: oracle (tests/hunter.c, N = 200), E0/Einf 0.1, R 100 eps, F_hat 0.012"
    echo "# V_hat lam/eps b1/eps b2/eps L/eps mu xc/eps pmax/E0* x_pmax/eps delta/eps its"
    vs=$(awk 'BEGIN { for (i = 0; i <= 48; i++) printf "%.6g ", 10^(-3 + i / 8) }')
    # shellcheck disable=SC2086
    "$H" -n 200 0.1 100 0.012 $vs | grep -v '^#'
    printf '\n\n'
} >"$TMPV/hunter.dat"
echo "hunter.sh: oracle curve done" >&2

# ---- index 1: recip on the reference meshes
{
    echo "# index 1: recip, h 0.5 eps (0.75 at V_hat 100), depth max(1000, 10 V T), stroke max(50, 4 V T), default width"
    echo "$HDR"
    vlist="0.01 0.03 0.1 0.3 1 3 10 30"
    [ "$QUICK" = 1 ] || vlist="$vlist 100"
    for v in $vlist; do
        d=$(awk -v v="$v" 'BEGIN { d = 100 * v; print (d < 1000 ? 1000 : d) }')
        s=$(awk -v v="$v" 'BEGIN { s = 40 * v; print (s < 50 ? 50 : s) }')
        h=$(awk -v v="$v" 'BEGIN { print (v >= 100 ? 0.75 : 0.5) }')
        fe 0.1 "$v" "$s" "$h" 0 "$d"; ref "$v"; row "$v" "$d" "$s"
        echo "hunter.sh: V_hat=$v done" >&2
    done
    printf '\n\n'
} >>"$TMPV/hunter.dat"

# ---- index 2-5: profiles
for v in 0.1 1 3 10; do
    s=$(awk -v v="$v" 'BEGIN { s = 40 * v; print (s < 50 ? 50 : s) }')
    fe 0.1 "$v" "$s" 0.5 0 1000
    "$H" -n 200 -p "$TMPV/p.ref" 0.1 100 0.012 "$v" >/dev/null
    {
        echo "# index: profile at V_hat = $v (h 0.5, depth 1000, stroke $s): x/eps p/E0* (recip nodes) then x/eps p/E0* (oracle) in the same rows while both last"
        echo "# x_recip p_recip x_hunter p_hunter"
        awk '!/^#/ && $3 > 0 { print $2, $3 }' "$TMPV/o/profile.dat" >"$TMPV/pf"
        grep -v '^#' "$TMPV/p.ref" >"$TMPV/pr"
        awk 'FNR == NR { a[++n] = $0; next } { b[++m] = $0 }
             END { k = n > m ? n : m; for (i = 1; i <= k; i++) print (i <= n ? a[i] : "nan nan"), (i <= m ? b[i] : "nan nan") }' "$TMPV/pf" "$TMPV/pr"
        printf '\n\n'
    } >>"$TMPV/hunter.dat"
done
echo "hunter.sh: profiles done" >&2

# ---- index 6: depth
{
    echo "# index 6: depth study (h 0.5, default width; stroke 50 at V_hat 1, 300 at V_hat 10)"
    echo "$HDR"
    for d in 62.5 125 250 500 1000 2000; do fe 0.1 1 50 0.5 0 "$d"; ref 1; row 1 "$d" 50; done
    for d in 125 250 500 1000 2000 4000; do fe 0.1 10 300 0.5 0 "$d"; ref 10; row 10 "$d" 300; done
    printf '\n\n'
} >>"$TMPV/hunter.dat"
echo "hunter.sh: depth study done" >&2

# ---- index 7: run-in
{
    echo "# index 7: run-in study at V_hat 10 (V T = 100 eps; h 0.5, depth 2000); the auto run-in is at least 12 a0 = 148 eps"
    echo "$HDR"
    for s in 50 150 200 300 400 600; do fe 0.1 10 "$s" 0.5 0 2000; ref 10; row 10 2000 "$s"; done
    printf '\n\n'
} >>"$TMPV/hunter.dat"
echo "hunter.sh: run-in study done" >&2

# ---- index 8: mesh
{
    echo "# index 8: mesh study (depth 1000, width 8000; stroke 50, 150 at V_hat 3); col 11 is h"
    echo "$HDR"
    for v in 0.01 0.1 1 3; do
        s=$(awk -v v="$v" 'BEGIN { print (v >= 3 ? 150 : 50) }')
        ref "$v"
        for h in 1 0.5 0.25 0.125; do fe 0.1 "$v" "$s" "$h" 8000 1000; row "$v" 1000 "$s"; done
    done
    printf '\n\n'
} >>"$TMPV/hunter.dat"
echo "hunter.sh: mesh study done" >&2

# ---- index 9: spurious friction at low speed
{
    echo "# index 9: low speed: elastic sliding (E0/Einf 1: mu must vanish) and V_hat 0.01, 0.001 against the oracle,"
    echo "# against h, WIDTH and FINE (depth 1000, stroke 50: the run-in ends with the axis at c = +25 eps;"
    echo "# FINE 0 = auto = 1.5 a0 + 2 a0 + 25 = 68.3 eps, i.e. the fine zone ends 3.5 a0 ahead of the axis)"
    echo "# h/eps W/eps FINE/eps mu_elastic mu(0.01) err(0.01) mu(0.001) err(0.001)"
    ref 0.01; m1=$(echo "$ref" | cut -d' ' -f4)
    ref 0.001; m2=$(echo "$ref" | cut -d' ' -f4)
    for h in 0.5 0.25 0.125; do
        for wf in "0 0" "8000 0" "8000 100"; do
            set -- $wf
            fe 1.0 0.01 50 "$h" "$1" 1000 "$2"; mel=$(echo "$fe" | cut -d' ' -f1)
            fe 0.1 0.01 50 "$h" "$1" 1000 "$2"; mv1=$(echo "$fe" | cut -d' ' -f1)
            fe 0.1 0.001 50 "$h" "$1" 1000 "$2"; mv2=$(echo "$fe" | cut -d' ' -f1)
            echo "$h $1 $2 $mel $mv1 $m1 $mv2 $m2" | awk '{ printf "%-6s %-5s %-4s %+.4e %.6e %+.5f %.6e %+.5f\n", $1, $2, $3, $4, $5, $5 / $6 - 1, $7, $7 / $8 - 1 }'
        done
    done
    printf '\n\n'
} >>"$TMPV/hunter.dat"
echo "hunter.sh: low-speed study done" >&2

# ---- index 10: oracle convergence
{
    echo "# index 10: oracle convergence: N, then per V_hat = 0.01 1 10 100: L/eps mu"
    for n in 25 50 100 200 400 800; do
        "$H" -n "$n" 0.1 100 0.012 0.01 1 10 100 | awk -v n="$n" '!/^#/ { s = s sprintf(" %.12g %.12g", $5, $6) } END { print n s }'
    done
} >>"$TMPV/hunter.dat"
mv "$TMPV/hunter.dat" "$DAT"
echo "hunter.sh: wrote $DAT" >&2

gnuplot <<'EOF'
set terminal pngcairo size 1200,900 font ",10"
set output 'doc/fig/hunter.png'
f = 'doc/data/hunter.dat'
set datafile missing 'nan'
set multiplot layout 2,2 title "Steady sliding without adhesion: recip against Hunter's half-space solution (E_0/E_{inf} = 0.1, nu = 0.49, R = 100 eps, F\\_hat = 0.012)"
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set grid
set xlabel 'V\_hat = V tau / eps   (relaxation length V T = 10 V\_hat eps)'
set ylabel "friction coefficient mu = -F_t'/F_n"
set key bottom center
set title '(a) friction coefficient'
plot [1e-3:1e3] [1e-5:0.1] f index 0 u 1:6 w l lw 2 lc rgb 'black' t 'Hunter (tests/hunter.c)', \
     f index 1 u 1:4 w p pt 7 ps 1.2 lc rgb 'red' t 'recip (h = 0.5 eps, depth max(1000, 10 V T) eps)', \
     0.09*x w l dt 2 lc rgb 'gray' t '(E_{inf}/E_0 - 1) V tau / R'
unset logscale y
set format y '%g'
set ylabel 'x / eps from the indenter axis'
set title '(b) contact edges and pressure centroid'
set key top right
plot [1e-3:1e3] f index 0 u 1:3 w l lw 2 lc rgb 'black' t 'Hunter trailing edge b_1', \
     f index 0 u 1:4 w l lw 2 dt 2 lc rgb 'black' t 'Hunter leading edge b_2', \
     f index 0 u 1:7 w l lw 1 lc rgb 'blue' t 'Hunter centroid x_c = mu R', \
     f index 1 u 1:6 w p pt 7 lc rgb 'red' t 'recip b_1', \
     f index 1 u 1:7 w p pt 5 lc rgb 'red' t 'recip b_2', \
     f index 1 u 1:($4*100) w p pt 6 lc rgb 'blue' t 'recip x_c'
unset logscale x
set format x '%g'
set xlabel 'x / eps from the indenter axis (motion towards +x)'
set ylabel 'p / E_0^*'
set title '(c) pressure, h = 0.5 eps, depth 1000 eps (lines: Hunter, N = 200)'
set key top left
plot [-14:14] f index 2 u 3:4 w l lc rgb 'black' notitle, f index 2 u 1:2 w p pt 7 ps 0.6 lc rgb 'red' t 'recip V\_hat = 0.1', \
     f index 3 u 3:4 w l lc rgb 'black' notitle, f index 3 u 1:2 w p pt 5 ps 0.6 lc rgb 'blue' t 'V\_hat = 1', \
     f index 4 u 3:4 w l lc rgb 'black' notitle, f index 4 u 1:2 w p pt 9 ps 0.7 lc rgb 'dark-green' t 'V\_hat = 3', \
     f index 5 u 3:4 w l lc rgb 'black' notitle, f index 5 u 1:2 w p pt 11 ps 0.7 lc rgb 'magenta' t 'V\_hat = 10'
set logscale xy
set format x '%g'
set format y '10^{%L}'
set xlabel 'substrate depth D / (V T)'
set ylabel '|relative error|'
set title '(d) effect of the depth D, h = 0.5 eps'
set key bottom left
plot [1:300] [1e-4:0.3] f index 6 u ($1==10 ? $2/100 : 1/0):(abs($16)) w lp pt 7 lc rgb 'red' t 'mu, V\_hat = 10', \
     f index 6 u ($1==10 ? $2/100 : 1/0):(abs($17)) w lp pt 6 lc rgb 'red' dt 2 t 'L_0, V\_hat = 10', \
     f index 6 u ($1==1 ? $2/10 : 1/0):(abs($16)) w lp pt 5 lc rgb 'blue' t 'mu, V\_hat = 1', \
     f index 6 u ($1==1 ? $2/10 : 1/0):(abs($17)) w lp pt 4 lc rgb 'blue' dt 2 t 'L_0, V\_hat = 1', \
     0.35/x**2 w l dt 3 lc rgb 'gray' t '0.35 (V T / D)^2'
unset multiplot
EOF
echo "hunter.sh: wrote doc/fig/hunter.png" >&2
