#!/bin/sh
# check_hunter.sh BIN -- steady viscoelastic sliding without adhesion
# against Hunter's (1961) half-space solution.
#
# Objective: a rigid cylinder (R = 100 eps) pressed with F_hat = 0.012
# (relaxed Hertz half-width a0 = 12.36 eps, glassy 3.91 eps) slides at
# constant speed over a standard linear solid (E0/Einf = 0.1, nu = 0.49),
# frictionless and non-adhesive.  After the run-in, recip's friction
# coefficient mu = -Ft_hat_steady/Fn_hat, its steady contact length L0_eps,
# the contact edges b1, b2 (relative to the axis, from profile.dat with the
# code's own p^2 extrapolation) and its pressure profile must match the
# steady half-space solution of tests/hunter.c (doc/theory.md sec. 10), an
# independent integral-equation solver (no recip code).  Before that the
# oracle is checked on its own: its creep kernel against quadrature, the
# relaxed and glassy Hertz limits (V -> 0, V -> inf) and the slow-sliding
# law mu = (Einf/E0 - 1) V tau / R, each with the tolerance it prints.
#
# Mesh: H/EPS 0.5 (a0/25), DEPTH/EPS 1000 (80 a0), default width and
# growth; stroke (= minimum run-in) 50 eps, 150 eps at V_hat = 3 and
# 300 eps (3 relaxation lengths V T) at V_hat = 10.  What limits the
# agreement (doc/verification-hunter.md): the depth when the relaxation
# length V T = 10 V_hat eps approaches it (error ~ 0.35 (V T/D)^2 in mu),
# at low speed a spurious tangential force of ~1e-5 F_n from the mesh (the
# fine zone ends 1.5 a0 ahead of the axis at the end of the run-in, and the
# box is finite; 1-2% of mu at V_hat = 0.01), the run-in (3-4 V T), and for
# the edges and L0 the nodal contact (the outermost loaded node carries
# the edge's half-element force: edges off by up to ~0.5 h, depending on
# where the edges fall between nodes).
#
# Reference (the oracle, N = 200 panels, converged to 2e-5 in L and 1e-8
# in mu) and the tolerances asserted (the table `cases` below): mu and L0
# as FE/ref - 1, the edges b1 (trailing) and b2 (leading) as FE - ref in
# eps, and the largest p_FE - p_ref at the nodes 2 h or more inside the
# edges over the reference pmax:
#   V_hat  mu_ref     L_ref   b1_ref   b2_ref | tol mu  tol L0  tol edges  tol p
#   0.01   8.9600e-4  24.632  -12.271  12.361 | 3.5%    2%      0.30 eps   1%
#   0.1    8.6000e-3  23.823  -11.471  12.351 | 2.5%    2%      0.45 eps   2%
#   1      5.3323e-2  16.412   -4.763  11.648 | 0.5%    3%      0.35 eps   2%
#   3      5.1744e-2   9.436   -0.265   9.171 | 0.6%    4%      0.40 eps   2%
#   10     2.4693e-2   7.979   -1.697   6.282 | 1.2%    1.6%    0.10 eps   1.5%
# and steady 1 at every speed.  The tolerances are about twice the largest
# error over strokes S, S+0.1, ..., S+0.4 eps (which move the edges against
# the nodes) at GROWTH 1.3 and 1.15, at least 0.5% for mu, 0.1 eps for the
# edges and 1% for p; each ok line prints the error measured beside its
# tolerance (doc/verification-hunter.md, "The test", tabulates them).  The
# V_hat = 10 run, the longest, runs in the background meanwhile.
. tests/lib.sh

# the oracle, built by the Makefile into the build folder (make test, make
# check T=check_hunter; RECIP_BUILD from tests/run.sh, else build/opt)
hunter=${RECIP_BUILD:-build/opt}/hunter
[ -x "$hunter" ] || { echo "FAIL oracle: no $hunter (make $hunter builds it from tests/hunter.c)"; exit 1; }

# ---------------------------------------------------------------- oracle
"$hunter" -t || bad=1
# relaxed and glassy Hertz limits, slow sliding (N = 200 panels)
"$hunter" -n 200 0.1 100 0.012 1e-8 1e8 1e-4 1e-3 >"$tmp/lim.txt" || { echo "FAIL oracle: no solution in the limits"; bad=1; }
awk '!/^#/ { n++; b1[n] = $3; b2[n] = $4; mu[n] = $6; pm[n] = $8; v[n] = $1 }
    END {
        pi = atan2(0, -1); R = 100; F = 0.012 * R; bad = 0
        for (k = 1; k <= 2; k++) {
            J = k == 1 ? 1 : 0.1
            a = sqrt(4 * R * F * J / pi); p0 = 2 * F / (pi * a)
            ea = (b2[k] - b1[k]) / 2 / a - 1; es = (b1[k] + b2[k]) / 2 / a; ep = pm[k] / p0 - 1
            ok = ea < 2e-5 && ea > -2e-5 && es < 1e-6 && es > -1e-6 && ep < 2e-4 && ep > -2e-4 && mu[k] < 1e-7 && mu[k] > -1e-7
            printf "%s oracle: %s limit V_hat = %g: a/eps %.6f (Hertz %.6f, err %+.1e, tol 2e-5), centre/a %+.1e (tol 1e-6), pmax %.6f (Hertz %.6f, err %+.1e, tol 2e-4), mu %.1e (tol 1e-7)\n",
                ok ? "ok  " : "FAIL", k == 1 ? "relaxed" : "glassy", v[k], (b2[k] - b1[k]) / 2, a, ea, es, pm[k], p0, ep, mu[k]
            if (!ok) bad = 1
        }
        for (k = 3; k <= 4; k++) {
            ms = (1 / 0.1 - 1) * v[k] / R; e = mu[k] / ms - 1
            ok = e < 1e-3 && e > -1e-3
            printf "%s oracle: slow sliding V_hat = %g: mu %.6e, (Einf/E0 - 1) V tau/R = %.6e, err %+.1e (tol 1e-3)\n",
                ok ? "ok  " : "FAIL", v[k], mu[k], ms, e
            if (!ok) bad = 1
        }
        exit bad
    }' "$tmp/lim.txt" || bad=1

# The oracle converges at every speed solved alone (from its Hertz guess,
# as the cases below use it) and lands on the same edges as when continued
# from the neighbouring speed: its answer does not depend on the path, nor
# on the BLAS kernel (the same within 1e-9 L under Zen, Haswell, Prescott
# and Sandybridge kernels).
speeds='0.01 0.1 0.5 1 2 2.9 3 3.1 5 10 100'
: >"$tmp/alone.txt"
for v in $speeds; do "$hunter" -n 200 0.1 100 0.012 "$v" | grep -v '^#' >>"$tmp/alone.txt" || echo "nan $v" >>"$tmp/alone.txt"; done
# shellcheck disable=SC2086
"$hunter" -n 200 0.1 100 0.012 $speeds | grep -v '^#' >"$tmp/cont.txt" || :
awk 'NR == FNR { b1[FNR] = $3; b2[FNR] = $4; v[FNR] = $1; n = FNR; next }
    { d = (b1[FNR] - $3)^2 > (b2[FNR] - $4)^2 ? b1[FNR] - $3 : b2[FNR] - $4; d = d < 0 ? -d : d
      e = d / ($4 - $3); if (!(e <= 1e-9)) { bad = 1; printf "FAIL oracle: V_hat = %s alone and continued differ by %.1e L\n", $1, e }
      if (e > w) w = e; m++ }
    END { ok = !bad && m == n && n > 0
          printf "%s oracle: %d speeds solved alone and by continuation (V_hat 0.01..100): edges agree to %.1e L (tol 1e-9)\n", ok ? "ok  " : "FAIL", n, w
          exit !ok }' "$tmp/alone.txt" "$tmp/cont.txt" || bad=1

# ---------------------------------------------------------------- recip
# cases: V_HAT STROKE/EPS tol_mu tol_L tol_edge(eps) tol_p(max |dp|/pmax
# at the nodes 2 h or more inside the edges)
cases='0.01 50 0.035 0.02 0.30 0.01
0.1 50 0.025 0.02 0.45 0.02
1 50 0.005 0.03 0.35 0.02
3 150 0.006 0.04 0.40 0.02
10 300 0.012 0.016 0.10 0.015'

deck() {   # deck V STROKE -> $tmp/v$V.deck
    {
        printf '%-10s%s\n' TITLE "Hunter check, V_hat = $1"
        printf '%-10s%10s%10s\n' MATERIAL 0.1 0.49
        printf '%-10s%10s\n' INDENTER 100
        printf '%-10s%10s\n' LOAD 0.012
        printf '%-10s%10s%10s%10s\n' SLIDING "$1" "$2" 0
        printf '%-10s%10s%10s%10s\n' MESH 0.5 0 1000
        printf 'END\n'
    } >"$tmp/v$1.deck"
}
run() {    # run V: recip and the oracle for V
    "$bin" -q -o "$tmp/o$1" "$tmp/v$1.deck" 2>"$tmp/o$1.err"; echo $? >"$tmp/o$1.rc"
    "$hunter" -n 200 -p "$tmp/p$1.ref" 0.1 100 0.012 "$1" >"$tmp/r$1.ref" 2>&1
}
echo "$cases" | while read -r v s rest; do deck "$v" "$s"; done
# the longest run in the background, the others meanwhile (2 cores)
run 10 &
pid=$!
for v in 0.01 0.1 1 3; do run "$v"; done
wait "$pid"

echo "$cases" | {
    b=0
    while read -r v s tmu tl tb tp; do
        if [ "$(cat "$tmp/o$v.rc")" != 0 ] || [ ! -f "$tmp/o$v/summary.dat" ]; then
            echo "FAIL V_hat=$v: recip failed (exit $(cat "$tmp/o$v.rc"))"; sed 's/^/    /' "$tmp/o$v.err"; b=1; continue
        fi
        if ! grep -q '^[0-9]' "$tmp/r$v.ref"; then
            echo "FAIL V_hat=$v: the oracle failed"; cat "$tmp/r$v.ref"; b=1; continue
        fi
        awk -v v="$v" -v tmu="$tmu" -v tl="$tl" -v tb="$tb" -v tp="$tp" '
            FILENAME ~ /r[^\/]*\.ref$/ { if ($1 !~ /^#/) { b1r = $3; b2r = $4; Lr = $5; mur = $6; pmr = $8 } next }
            FILENAME ~ /p[^\/]*\.ref$/ { if ($1 !~ /^#/) { nr++; XR[nr] = $1; PR[nr] = $2 } next }
            FILENAME ~ /summary.dat$/ { s[$1] = $2; next }
            /^#/ { next }
            { n++; x[n] = $2; p[n] = $3 }
            END {
                mu = -s["Ft_hat_steady"] / s["Fn_hat"]; L = s["L0_eps"]; h = s["h_eps"]
                # edges as the code measures L: p^2 linear from the two
                # outermost loaded nodes, within the next interval
                for (i = 1; i <= n; i++) if (p[i] > 0) { if (!i0) i0 = i; i1 = i }
                q0 = p[i0]^2; q1 = p[i0 + 1]^2; e = x[i0] - x[i0 - 1]
                d = q1 > q0 ? q0 * (x[i0 + 1] - x[i0]) / (q1 - q0) : e; b1 = x[i0] - (d < e ? d : e)
                q0 = p[i1]^2; q1 = p[i1 - 1]^2; e = x[i1 + 1] - x[i1]
                d = q1 > q0 ? q0 * (x[i1] - x[i1 - 1]) / (q1 - q0) : e; b2 = x[i1] + (d < e ? d : e)
                # pressure at the nodes two elements or more inside the edges
                dp = 0
                for (i = 1; i <= n; i++) {
                    if (x[i] < b1r + 2 * h || x[i] > b2r - 2 * h) continue
                    for (k = 1; k < nr && XR[k + 1] < x[i]; k++) {}
                    pr = PR[k] + (PR[k + 1] - PR[k]) * (x[i] - XR[k]) / (XR[k + 1] - XR[k])
                    if ((p[i] - pr)^2 > dp^2) dp = p[i] - pr
                }
                dp /= pmr
                em = mu / mur - 1; el = L / Lr - 1
                ok = s["steady"] == 1
                printf "%s V_hat=%s: steady %d after a run-in of %g eps (relaxation length %g eps)\n",
                    ok ? "ok  " : "FAIL", v, s["steady"], s["runin_eps"], s["relax_len_eps"]
                bad = !ok
                ok = em <= tmu && em >= -tmu
                printf "%s V_hat=%s: mu %.6e (Hunter %.6e, err %+.2f%%, tol %g%%)\n",
                    ok ? "ok  " : "FAIL", v, mu, mur, 100 * em, 100 * tmu
                bad = bad || !ok
                ok = el <= tl && el >= -tl
                printf "%s V_hat=%s: L0/eps %.4f (Hunter %.4f, err %+.2f%%, tol %g%%)\n",
                    ok ? "ok  " : "FAIL", v, L, Lr, 100 * el, 100 * tl
                bad = bad || !ok
                ok = b1 - b1r <= tb && b1 - b1r >= -tb && b2 - b2r <= tb && b2 - b2r >= -tb
                printf "%s V_hat=%s: edges/eps trailing %.3f leading %.3f (Hunter %.3f %.3f, diff %+.3f %+.3f = %+.2f h %+.2f h, tol %g eps)\n",
                    ok ? "ok  " : "FAIL", v, b1, b2, b1r, b2r, b1 - b1r, b2 - b2r, (b1 - b1r) / h, (b2 - b2r) / h, tb
                bad = bad || !ok
                ok = dp <= tp && dp >= -tp
                printf "%s V_hat=%s: pressure at the nodes inside the contact: largest p - p_Hunter (2 h or more inside the edges) = %+.2f%% of pmax %.5f (tol %g%%)\n",
                    ok ? "ok  " : "FAIL", v, 100 * dp, pmr, 100 * tp
                bad = bad || !ok
                exit bad
            }' "$tmp/r$v.ref" "$tmp/p$v.ref" "$tmp/o$v/summary.dat" "$tmp/o$v/profile.dat" || b=1
    done
    exit $b
} || bad=1
exit $bad
