# rigid.awk -- oracle: pull-off of a RIGID cylinder with the LJ law of
# doc/theory.md sec. 2 cut at the gap gc as recip does: times the smooth step
# S(g) = 1 - 3t^2 + 2t^3, t = (g - 0.8 gc)/(0.2 gc), between 0.8 gc and gc,
# zero beyond (doc/theory.md sec. 2; sharp = 1: the plain drop at gc).
# Centre gap s (eps): g(x) = s + x^2/(2R) = s (1 + t^2),
#   F(s) = (8/3) dgamma int_{g < gc} (g^-9 - g^-3) S(g) dx
#        = (8/3) dgamma sqrt(2 R s) 2 int_0^tc (s^-9 (1+t^2)^-9 - s^-3 (1+t^2)^-3) S dt,
# tc = sqrt(gc/s - 1).  Prints the pull-off min_s F / (dgamma sqrt(R/eps))
# (negative; -2.4661 for gc -> inf) and the s of the minimum.
# Usage: awk -v gc=30 [-v sharp=1] -f tools/verif/rigid.awk   (gc = 0: no cutoff)
function S(g,    t) {
    if (sharp || g <= 0.8 * gc) return 1
    t = (g - 0.8 * gc) / (0.2 * gc); return 1 - t * t * (3 - 2 * t)
}
function F(s,    n, k, t, tc, dt, w, u, sum) {
    tc = (gc > 0) ? sqrt(gc / s - 1) : 60; n = 40000; dt = tc / n; sum = 0
    for (k = 0; k <= n; k++) {
        t = k * dt; u = 1 / (1 + t * t); w = (k == 0 || k == n) ? 0.5 : 1
        sum += w * (u^9 * s^-9 - u^3 * s^-3) * (gc > 0 ? S(s * (1 + t * t)) : 1)
    }
    return 8 / 3 * sqrt(2 * s) * 2 * sum * dt
}
BEGIN {
    gr = (sqrt(5) - 1) / 2; lo = 1.0; hi = 1.2
    x1 = hi - gr * (hi - lo); x2 = lo + gr * (hi - lo); f1 = F(x1); f2 = F(x2)
    while (hi - lo > 1e-7) {
        if (f1 < f2) { hi = x2; x2 = x1; f2 = f1; x1 = hi - gr * (hi - lo); f1 = F(x1) }
        else { lo = x1; x1 = x2; f1 = f2; x2 = lo + gr * (hi - lo); f2 = F(x2) }
    }
    s = (lo + hi) / 2
    printf "%.7f %.6f\n", F(s), s
}
