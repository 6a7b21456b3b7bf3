#!/bin/sh
# check_hertz.sh BIN -- Hertz line contact on the default mesh.
# Objective: non-adhesive static contact of a cylinder (R = 100 eps,
# nu = 0.49, relaxed modulus) reproduces the plane-strain Hertz solution
#   a = R sqrt(4 F_hat / pi)  (half-width),  p0 = E0* sqrt(F_hat / pi)
# within 1% at several loads and two radii (each ok line prints both
# errors; what is left, a few tenths of a percent, is mostly the finite
# depth, 20 a, and the grading 1.3: doc/verification.md sec. 2).
. tests/lib.sh
for f in 0.001 0.004 0.012 0.03; do
    for r in 100 500; do
        deck="$tmp/hertz.deck"
        {
            printf '%-10s%s\n' TITLE "Hertz check F_hat = $f, R/eps = $r"
            printf '%-10s%10s%10s\n' MATERIAL 1.0 0.49
            printf '%-10s%10s\n' INDENTER "$r"
            printf '%-10s%10s\n' LOAD "$f"
            printf 'END\n'
        } >"$deck"
        if ! "$bin" -q -o "$tmp/out" "$deck"; then echo "FAIL F=$f: run failed"; bad=1; continue; fi
        awk -v f="$f" -v r="$r" '
            $1 == "L_eps" { L = $2 } $1 == "pmax_E0s" { p = $2 }
            END {
                pi = atan2(0, -1); a = r * sqrt(4 * f / pi); p0 = sqrt(f / pi)
                ea = L / 2 / a - 1; ep = p / p0 - 1
                ok = (ea < 0.01 && ea > -0.01 && ep < 0.01 && ep > -0.01)
                printf "%s F_hat=%s R/eps=%s: a/eps %.5f (Hertz %.5f, err %+.2e), p0/E0* %.6f (Hertz %.6f, err %+.2e)\n",
                    ok ? "ok  " : "FAIL", f, r, L / 2, a, ea, p, p0, ep
                exit !ok
            }' "$tmp/out/summary.dat" || bad=1
    done
done
exit $bad
