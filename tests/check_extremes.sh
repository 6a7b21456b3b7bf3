#!/bin/sh
# check_extremes.sh BIN -- numerical stability at the extremes.
# Objective: every case either converges with results inside their
# physical bounds (no NaN or Inf in summary.dat, F_n on target under force
# control, L >= 0, W_hat >= 0 within round-off, energy balance
# |W_hat_bulk - W_hat| <= 2% of W_hat where W_hat is not negligible and
# the cycle is periodic, W_hat changing by <= 0.5% from the last) or
# stops with exit status 3 and a message on stderr: never silently wrong.
# (Ft_hat_steady_err is nan, as documented, where the run-in was not
# steady.)
# Cases: V_hat 1e-4 and 1e5; mu_T 0.05 and 10; a load just inside pull-off
# and a strongly compressive one; nu 0.3 and 0.4999; E0/EINF 1e-3 and 1;
# a very coarse and a very fine mesh.  Short runs on small meshes.
# The mu_T = 0.05 case loads to F_hat = -2e-4, inside its rigid-limit
# pull-off -2.76e-4 (a load of -5e-4 is past it: the force ramp stops near
# -2.73e-4).  mu_T = 10 at h = eps/4 (two cohesive zones an element) may
# end either way: converged within the bounds, or exit 3.
. tests/lib.sh
n=0
# case NAME EXPECT CARDS...: EXPECT is "ok" (must converge) or "any" (0 or 3)
case_() {
    name=$1; expect=$2; shift 2
    n=$((n + 1))
    { for c in "$@"; do printf '%s\n' "$c"; done; echo END; } >"$tmp/$name.deck"
    "$bin" -q -o "$tmp/$name" "$tmp/$name.deck" 2>"$tmp/$name.err"; rc=$?
    if [ "$rc" -eq 3 ] && [ "$expect" = any ] && [ -s "$tmp/$name.err" ]; then
        echo "ok   $name: stopped with status 3: $(head -c 160 "$tmp/$name.err" | head -1)"; return
    fi
    if [ "$rc" -ne 0 ]; then
        echo "FAIL $name: exit status $rc: $(head -c 300 "$tmp/$name.err")"; bad=1; return
    fi
    awk -v name="$name" -v target="$FN" '
        $1 !~ /^#/ && ($2 ~ /nan|inf/) && $1 !~ /jump|change|Ft_hat_steady_err/ { bad = bad " " $1 "=" $2 }
        $1 == "Fn_hat" { fn = $2 } $1 == "L_eps" { l = $2 }
        $1 == "W_hat" { w = $2; hw = 1 } $1 == "W_hat_bulk" { wb = $2 }
        $1 == "W_change" { ch = $2 < 0 ? -$2 : $2 }
        END {
            if (target != "" && (fn - target > 1e-9 || target - fn > 1e-9)) bad = bad " Fn_hat=" fn "!=" target
            if (l < 0) bad = bad " L<0"
            if (hw && w < -1e-9) bad = bad " W_hat<0"
            # the balance holds over a periodic cycle: where W_hat still
            # changed by more than 0.5% the stored energy has not returned
            if (hw && w > 1e-6 && ch <= 0.005 && (wb - w > 0.02 * w || w - wb > 0.02 * w)) bad = bad " energy balance " w " vs " wb
            if (bad != "") { printf "FAIL %s:%s\n", name, bad; exit 1 }
            printf "ok   %s: Fn_hat %s, L/eps %s%s\n", name, fn, l, hw ? ", W_hat " w " (bulk " wb ")" : ""
        }' "$tmp/$name/summary.dat" || bad=1
}
M='MATERIAL         0.1      0.49'
I='INDENTER       100.0'
A='ADHESION         1.0       5.0'
G='MESH             0.5     250.0      80.0'
S() { printf 'SLIDING   %10s      10.0         4       0.5' "$1"; }
R='RUNIN           10.0      FULL'
FN=-0.0047
case_ v-1e-4 ok "$M" "$I" "$A" "LOAD      $(printf '%10s' $FN)" "$(S 1e-4)" "$R" "$G"
case_ v-1e5 ok "$M" "$I" "$A" "LOAD      $(printf '%10s' $FN)" "$(S 1e5)" "$R" "$G"
case_ nu-0.3 ok 'MATERIAL         0.1       0.3' "$I" "$A" "LOAD      $(printf '%10s' $FN)" "$(S 1.0)" "$R" "$G"
case_ nu-0.4999 ok 'MATERIAL         0.1    0.4999' "$I" "$A" "LOAD      $(printf '%10s' $FN)" "$(S 1.0)" "$R" "$G"
case_ e0einf-1e-3 ok 'MATERIAL       1e-3      0.49' "$I" "$A" "LOAD      $(printf '%10s' $FN)" "$(S 1.0)" "$R" "$G"
case_ elastic ok 'MATERIAL         1.0      0.49' "$I" "$A" "LOAD      $(printf '%10s' $FN)" "$(S 1.0)" "$R" "$G"
FN=0.1
case_ compressive ok "$M" "$I" "$A" "LOAD      $(printf '%10s' $FN)" "$(S 1.0)" "$R" 'MESH             0.5     400.0     150.0'
FN=-0.0155
case_ near-pulloff any "$M" "$I" "$A" "LOAD      $(printf '%10s' $FN)" "$G"
FN=-0.0002
case_ mu-0.05 ok "$M" "$I" 'ADHESION        0.05      10.0' "LOAD      $(printf '%10s' $FN)" "$(S 1.0)" "$R" "$G"
FN=0.05
case_ mu-10 any "$M" "$I" 'ADHESION        10.0       2.0' "LOAD      $(printf '%10s' $FN)" 'MESH            0.25     800.0     120.0'
FN=-0.0047
case_ coarse-h2 any "$M" "$I" "$A" "LOAD      $(printf '%10s' $FN)" "$(S 1.0)" "$R" 'MESH             2.0     250.0      80.0'
case_ fine-h1_32 ok "$M" "$I" "$A" "LOAD      $(printf '%10s' $FN)" 'MESH         0.03125     250.0      80.0'
# The extremes in memory (G never formed: SOLVER PRODUCT AUTO compresses
# it on fine zones of 6144 nodes or more): the estimate that --echo prints
# and model_check holds to the ceiling (RECIP_MEM_MAX=16G here), for
# scenes too long for this test (make
# bench runs them, doc/performance.md), against the same scenes with G
# dense (PRODUCT FFT), refused where they do not fit.  Numbers only: no
# run.  The sliding scenes on elements of half the static cohesive zone
# (MESH H/EPS 0.0585 at mu_T 10, 0.123 at 6.08: the finest the accuracy
# target picks for them, at low speed), so that their fine zones are
# large.  Bounds: mu_T = 10 (cutoff 4, F_hat 0.02, V_hat 1.25, stroke 60) at
# most 1/3 of its dense estimate; mu_T = 20 static within 4 GiB (the band
# of K1 alone is 2.1 GiB there; measured: 2.63 against 24 dense, refused,
# the window's factor being the HODLR one), and sliding at V_hat 1.25 on
# the automatic mesh (h 0.0656 eps) within 4 GiB (measured 0.99); a
# stroke of 4000 eps at mu_T = 6.08 within 2 GiB (1.88 against 25.7
# dense, refused).
est() {   # est NAME CARDS...: "compressed|dense GiB" from --echo
    _n=$1; shift
    { for c in "$@"; do printf '%s\n' "$c"; done; echo END; } >"$tmp/$_n.deck"
    RECIP_MEM_MAX=16G "$bin" --echo "$tmp/$_n.deck" 2>/dev/null |
        awk '/^\$   SOLVER    G / { g = $4 }
             /^\$   MEMORY    about / { v = $4; u = $5; v *= u == "GiB" ? 1 : u == "MiB" ? 1 / 1024 : u == "TiB" ? 1024 : 0 }
             END { printf "%s %.3g\n", g, v }'
}
# refused NAME: --echo says it does not fit (so that a scene that fits is
# never run here), and the run exits 2 before it starts, naming the need
refused() {
    RECIP_MEM_MAX=16G "$bin" --echo "$tmp/$1.deck" 2>/dev/null | grep -q 'DOES NOT FIT' || {
        echo "the estimate fits: not run" >"$tmp/$1.err"; return 1; }
    RECIP_MEM_MAX=16G "$bin" -q -o "$tmp/$1.out" "$tmp/$1.deck" 2>"$tmp/$1.err"
    [ $? = 2 ] && grep -q 'would be needed' "$tmp/$1.err"
}
P() { printf 'SOLVER       SURFACE     1E-10      1E-8        50         8    0.0001%10s' "$1"; }
A10='ADHESION        10.0       4.0'
A20='ADHESION        20.0'
A6='ADHESION        6.08       4.0'
S10='SLIDING         1.25      60.0        10'
S4k='SLIDING         1.25    4000.0         1'
H10='MESH          0.0585'
R10='RUNIN          284.0'   # 4 a, the run-in of doc/performance.md's measurements
H6='MESH           0.123'
c10=$(est mu10 "$M" "$I" "$A10" 'LOAD            0.02' "$S10" "$H10" "$R10"); d10=$(est mu10d "$M" "$I" "$A10" 'LOAD            0.02' "$S10" "$H10" "$R10" "$(P FFT)")
c20=$(est mu20 "$M" "$I" "$A20" 'LOAD            0.01'); d20=$(est mu20d "$M" "$I" "$A20" 'LOAD            0.01' "$(P FFT)")
c20s=$(est mu20s "$M" "$I" "$A20" 'LOAD            0.01' 'SLIDING         1.25      60.0         1')
c4k=$(est s4k "$M" "$I" "$A6" 'LOAD           0.012' "$S4k" "$H6"); d4k=$(est s4kd "$M" "$I" "$A6" 'LOAD           0.012' "$S4k" "$H6" "$(P FFT)")
awk -v c="$c10" -v d="$d10" 'BEGIN { split(c, a, " "); split(d, b, " "); exit !(a[1] == "compressed" && b[1] == "dense" && a[2] > 0 && a[2] <= b[2] / 3) }' &&
    ok "mu_T 10, stroke 60: G $c10 GiB against $d10 GiB (at most a third)" || fail "mu_T 10, stroke 60: G $c10 GiB against $d10 GiB"
awk -v c="$c20" 'BEGIN { split(c, a, " "); exit !(a[1] == "compressed" && a[2] > 0 && a[2] <= 4) }' && refused mu20d &&
    ok "mu_T 20 static: G $c20 GiB (at most 4); G dense ($d20 GiB) refused" || fail "mu_T 20 static: G $c20 GiB, dense $d20 GiB: $(head -c 200 "$tmp/mu20d.err")"
awk -v c="$c20s" 'BEGIN { split(c, a, " "); exit !(a[1] == "compressed" && a[2] > 0 && a[2] <= 4) }' &&
    ok "mu_T 20 sliding, V_hat 1.25, the automatic mesh: G $c20s GiB (at most 4)" || fail "mu_T 20 sliding: G $c20s GiB"
awk -v c="$c4k" 'BEGIN { split(c, a, " "); exit !(a[1] == "compressed" && a[2] > 0 && a[2] <= 2) }' && refused s4kd &&
    ok "stroke 4000 eps at mu_T 6.08: G $c4k GiB (at most 2); G dense ($d4k GiB) refused" || fail "stroke 4000 eps: G $c4k GiB, dense $d4k GiB: $(head -c 200 "$tmp/s4kd.err")"
exit $bad
