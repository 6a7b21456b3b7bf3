#!/bin/sh
# check_pulloff.sh BIN -- force control near the pull-off.
# Scene: elastic, nu = 0.49, R = 100 eps, mu_T = 1, cutoff 10, default mesh.
# 1. APPROACH 0.5 -> -10 eps, DSTEP 0.05 gives the pull-off F_c (lj2d on a
#    half-space -0.0163462; 2D JKR -0.017437).  Asserted: jump_out_delta
#    not nan and F_c within 2% of -0.0163545 (a guard: the force-control
#    checks below are relative to F_c).
# 2. LOAD at 0.98 F_c: exit 0 and Fn_hat equal to the target to 1e-6
#    relative (the solver tolerance is 1e-8): the force sums every node
#    within the cutoff, also when nodes leave it during the solve (the LJ
#    solve's window holds them, and a node past the cutoff carries
#    nothing: lj.h).
# 3. LOAD at 1.05 F_c: no equilibrium exists.  Asserted: exit status 3, one
#    message naming the load ("no equilibrium at F_n/(E0* R) = <target>")
#    and the last equilibrium ("the last equilibrium found is F_n/(E0* R) =
#    X at delta/eps = Y") with X between the target and 0.95 F_c (the ramp
#    got close to the fold), and no summary.dat written.
. tests/lib.sh
# small dense solves: one BLAS thread is faster and does not oversubscribe
OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1}; export OPENBLAS_NUM_THREADS
check() { if [ "$1" = 1 ]; then echo "ok   $2"; else echo "FAIL $2"; bad=1; fi; }
scene() { card MATERIAL 1.0 0.49; card INDENTER 100; card ADHESION 1.0 10.0; }

{ card TITLE "check_pulloff: approach"; scene; card APPROACH 0.5 -10.0 1.0 0.05; echo END; } >"$tmp/app.deck"
if ! "$bin" -q -o "$tmp/app" "$tmp/app.deck"; then echo "FAIL approach run failed"; exit 1; fi
fc=$(key "$tmp/app" pulloff_Fn_hat); jo=$(key "$tmp/app" jump_out_delta)
check "$(awk -v f="$fc" -v j="$jo" 'BEGIN { print (j != "nan" && f / -0.0163545 > 0.98 && f / -0.0163545 < 1.02) }')" \
    "approach: pulloff_Fn_hat $fc (within 2% of -0.0163545), jump_out_delta $jo"

t98=$(awk -v f="$fc" 'BEGIN { printf "%.6g", 0.98 * f }')
{ card TITLE "check_pulloff: 0.98 F_c"; scene; card LOAD "$t98"; echo END; } >"$tmp/l98.deck"
"$bin" -q -o "$tmp/l98" "$tmp/l98.deck" 2>"$tmp/l98.err"; rc=$?
check "$([ $rc -eq 0 ] && echo 1)" "LOAD 0.98 F_c = $t98: exit status $rc (expected 0) $(head -c 300 "$tmp/l98.err")"
if [ $rc -eq 0 ]; then
    fn=$(key "$tmp/l98" Fn_hat)
    check "$(awk -v f="$fn" -v t="$t98" 'BEGIN { d = f / t - 1; print (d < 1e-6 && d > -1e-6) }')" \
        "LOAD 0.98 F_c: Fn_hat $fn for the target $t98 (rel. diff $(awk -v f="$fn" -v t="$t98" 'BEGIN { printf "%+.2e", f / t - 1 }'), tol 1e-6), L_eps $(key "$tmp/l98" L_eps)"
fi

t105=$(awk -v f="$fc" 'BEGIN { printf "%.6g", 1.05 * f }')
{ card TITLE "check_pulloff: 1.05 F_c"; scene; card LOAD "$t105"; echo END; } >"$tmp/l105.deck"
"$bin" -q -o "$tmp/l105" "$tmp/l105.deck" 2>"$tmp/l105.err"; rc=$?
check "$([ $rc -eq 3 ] && echo 1)" "LOAD 1.05 F_c = $t105: exit status $rc (expected 3)"
msg=$(cat "$tmp/l105.err")
check "$(grep -F -q "no equilibrium at F_n/(E0* R) = $t105" "$tmp/l105.err" && echo 1)" \
    "LOAD 1.05 F_c: message names the load: $(printf '%s' "$msg" | head -c 400)"
last=$(sed -n 's/.*last equilibrium found is F_n\/(E0\* R) = \([-+0-9.eE]*\) at delta\/eps = \([-+0-9.eE]*\).*/\1 \2/p' "$tmp/l105.err")
check "$(echo "$last" | awk -v t="$t105" -v f="$fc" 'NF == 2 { x = $1; print (x > t && x < 0.95 * f) }')" \
    "LOAD 1.05 F_c: last equilibrium (F_hat, delta/eps) = ($last), between the target $t105 and 0.95 F_c"
check "$([ ! -f "$tmp/l105/summary.dat" ] && echo 1)" "LOAD 1.05 F_c: no summary.dat written"
exit $bad
