#!/bin/sh
# check_steady.sh BIN -- steady sliding found directly (RUNIN MODE STEADY,
# doc/theory.md sec. 7) against steady sliding reached by travel, and the
# periodic cycle from either start (doc/verification.md sec. 10).  Each
# ok line prints what it measured beside its bound.
#
# Scene: SLS E0/Einf 0.1, nu 0.49, R 100 eps, mu_T 1, F_hat -0.0047,
# stroke 60 eps, the automatic mesh (h eps/3) and step (one element).
#
# (a) V_hat 1 (relaxation length 10 eps): the automatic run-in reaches
#     steady sliding by travel (60 eps).  STEADY against it: L0 within 1e-4,
#     Ft_hat_steady within 1e-3, steady 1 in both.
# (b) V_hat 10 (relaxation length 100 eps): brute force RUNIN 800 FULL,
#     eight relaxation lengths (its own transient is about e^-8 = 3e-4).
#     STEADY against it: L0 within 1e-3, Ft_hat_steady within 2e-3.
#     STEADY takes no travel (runin_eps 0).
# (c) STEADY, then 300 eps of travel (RUNIN 300 STEADY): steady sliding
#     found directly is a fixed point of the time steps.  F_t' over the
#     travel stays within 0.3% of its first step's (what drift there is
#     comes from the finite substrate, whose compliance changes as the
#     cylinder moves across it).
# (d) The periodic cycle does not depend on its start: the scene of
#     check_cycle (a) (V_hat 100, stroke 20 eps, MESH 0.5 on 300 x 60 eps)
#     from STEADY against the automatic run-in: W_hat within 1e-3, both
#     periodic.
# (f) The energy books of a STEADY start agree with its history: the Fig.
#     6a scene at V_hat 1000 (mu_T 1, F_hat -0.0047, stroke 60 eps, ADAPT
#     BALANCE, whose step control reads the books), from STEADY against a
#     run-in of one stroke: no more steps, and no step below DSTEP/4 (books
#     at odds with the history, such as force-space twins swept instead of
#     made from u and w_k, show as steps cut far below DSTEP).
# (e) A restart after a STEADY start repeats the uninterrupted run: scene
#     (d) at 0.1 eps a step, SIGTERM raised at the end of time step 1000
#     (RECIP_TEST_RAISE; in cycle 3-4), then --restart: every table identical but for the
#     solver's counters.
. tests/lib.sh
OPENBLAS_NUM_THREADS=1; export OPENBLAS_NUM_THREADS

scene() {   # scene NAME V_HAT RUNIN-TRAVEL RUNIN-MODE
    { card TITLE "steady: $1"
      card MATERIAL 0.1 0.49
      card INDENTER 100.0
      card ADHESION 1.0
      card LOAD -0.0047
      card SLIDING "$2" 60.0 0
      card RUNIN "$3" "$4"
      echo END; } >"$tmp/$1.deck"
}
scene v1s 1.0 0 STEADY
scene v1a 1.0 0 AUTO
scene v10s 10.0 0 STEADY
scene v10f 10.0 800 FULL
scene v10t 10.0 300 STEADY
cyc() {     # cyc NAME RUNIN-CARD [DSTEP]
    { card TITLE "steady: cycles from $1"
      card MATERIAL 0.1 0.49
      card INDENTER 100.0
      card ADHESION 1.0 5.0
      card LOAD -0.0047
      card SLIDING 100.0 20.0 40 "${3:-0.5}" 1E-3
      echo "$2"
      card MESH 0.5 300.0 60.0
      echo END; } >"$tmp/$1.deck"
}
cyc cs "$(card RUNIN 0 STEADY)"
cyc ca "$(card RUNIN 20.0)"
cyc cf "$(card RUNIN 0 STEADY)" 0.1
fast() {    # fast NAME RUNIN-CARD
    { card TITLE "steady: books at V_hat 1000, $1"
      card MATERIAL 0.1 0.49
      card INDENTER 100.0
      card ADHESION 1.0
      card LOAD -0.0047
      card SLIDING 1000.0 60.0 20
      echo "$2"
      card ADAPT BALANCE
      echo END; } >"$tmp/$1.deck"
}
fast bs "$(card RUNIN 0 STEADY)"
fast ba "$(card RUNIN 60.0)"

one v10f &
lane=$!
for n in v1s v1a v10s v10t cs ca bs ba; do one $n; done
wait $lane
for n in v1s v1a v10s v10f v10t cs ca bs ba; do
    if [ "$(cat "$tmp/$n.rc")" != 0 ]; then
        fail "$n: recip exited with $(cat "$tmp/$n.rc")"; sed 's/^/    /' "$tmp/$n.err"
    fi
done

# compare LABEL DIRECT REF TOL_L0 TOL_FT
compare() {
    awk -v lab="$1" -v la="$(key "$tmp/$2" L0_eps)" -v lb="$(key "$tmp/$3" L0_eps)" \
        -v fa="$(key "$tmp/$2" Ft_hat_steady)" -v fb="$(key "$tmp/$3" Ft_hat_steady)" \
        -v sa="$(key "$tmp/$2" steady)" -v sb="$(key "$tmp/$3" steady)" \
        -v ra="$(key "$tmp/$2" runin_eps)" -v tl="$4" -v tf="$5" 'BEGIN {
        el = (la - lb) / lb; ef = (fa - fb) / fb
        ael = el < 0 ? -el : el; aef = ef < 0 ? -ef : ef
        ok = (ael <= tl && aef <= tf && sa == 1 && sb == 1 && ra == 0)
        printf "%s %s: STEADY L0 %.7g, Ft_hat_steady %.7g (no travel: runin_eps %g); by travel %.7g, %.7g: errors %+.1e (<= %g), %+.1e (<= %g); steady %d, %d\n",
            ok ? "ok  " : "FAIL", lab, la, fa, ra, lb, fb, el, tl, ef, tf, sa, sb
        exit !ok }' || bad=1
}
compare "(a) V_hat 1, against the automatic run-in" v1s v1a 1e-4 1e-3
compare "(b) V_hat 10, against RUNIN 800 FULL" v10s v10f 1e-3 2e-3

# ---------------------------------------------------------------- (c)
awk '!/^#/ && NF { if (n == 0) f0 = $7; f = $7; d = (f - f0) / f0; if (d < 0) d = -d
                   if (d > dmax) dmax = d; n++ }
    END { ok = (n >= 800 && dmax <= 3e-3)
          printf "%s (c) V_hat 10, STEADY then 300 eps of travel (%d steps): F_t'"'"' from %.7g to %.7g, largest drift %.1e (<= 3e-3)\n",
              ok ? "ok  " : "FAIL", n, f0, f, dmax
          exit !ok }' "$tmp/v10t/history.dat" || bad=1

# ---------------------------------------------------------------- (d)
awk -v ws="$(key "$tmp/cs" W_hat)" -v wa="$(key "$tmp/ca" W_hat)" \
    -v ns="$(key "$tmp/cs" cycles_run)" -v na="$(key "$tmp/ca" cycles_run)" \
    -v ps="$(key "$tmp/cs" periodic)" -v pa="$(key "$tmp/ca" periodic)" 'BEGIN {
    e = (ws - wa) / wa; ae = e < 0 ? -e : e
    ok = (ae <= 1e-3 && ps == 1 && pa == 1 && ns <= 20)
    printf "%s (d) V_hat 100, the periodic cycle from STEADY: W_hat %.7e in %d cycles, from the run-in %.7e in %d cycles: difference %+.1e (<= 1e-3), periodic %d, %d\n",
        ok ? "ok  " : "FAIL", ws, ns, wa, na, e, ps, pa
    exit !ok }' || bad=1

# ---------------------------------------------------------------- (f)
awk -v ns="$(key "$tmp/bs" steps)" -v na="$(key "$tmp/ba" steps)" \
    -v dm="$(key "$tmp/bs" dstep_min_eps)" -v dx="$(key "$tmp/bs" dstep_max_eps)" \
    -v ps="$(key "$tmp/bs" periodic)" 'BEGIN {
    ok = (ns <= na && dm >= dx / 4 && ps == 1)
    printf "%s (f) V_hat 1000, ADAPT BALANCE from STEADY: %d steps against %d from a run-in of one stroke, shortest step %.4g eps (>= DSTEP/4 = %.4g), periodic %d\n",
        ok ? "ok  " : "FAIL", ns, na, dm, dx / 4, ps
    exit !ok }' || bad=1

# ---------------------------------------------------------------- (e)
interrupt_same "$tmp/cf.deck" 1000 "(e)" &&
    ok "(e) SIGTERM in the cycles after a STEADY start + --restart: history, cycles, profile, summary identical"
exit $bad
