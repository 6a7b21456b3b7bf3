#!/bin/sh
# check_result.sh BIN -- the result line at the end of every run.
# Objective: without -q, a LOAD run ends its stderr with L, delta and pmax,
# an APPROACH run with the pull-off force and the jumps, a sliding run
# with W_hat and its bulk twin, L0, the cycles run and whether the cycle is
# periodic; each number equal to its summary.dat key to the 6 digits
# printed (relative 5e-6); `--collect` with the table written and its rows
# (the rows of sweep.dat).  With -q there is no result line.  About 1 s.
. tests/lib.sh
card MATERIAL 1.0 0.49 >"$tmp/load.deck"
{ card INDENTER 100.0; card LOAD 0.012; card MESH 1.0 0 100; echo END; } >>"$tmp/load.deck"
{ card MATERIAL 1.0 0.49; card INDENTER 100.0; card ADHESION 1.0 5.0; card APPROACH 0.5 -6.0 1.0 0.25
  card MESH 0.5 300.0 60.0; echo END; } >"$tmp/app.deck"
{ short_sliding; echo END; } >"$tmp/slide.deck"
for n in load app slide; do "$bin" -o "$tmp/$n" "$tmp/$n.deck" 2>"$tmp/$n.err" || fail "$n: exit $?"; done
# same LINE-FIELD KEY DIR: a number of the result line against summary.dat
same() {
    v=$(grep '^recip: result:' "$tmp/$3.err" | sed -n "s|.*$1\([-+.0-9eE][-+.0-9eE]*\).*|\1|p" | head -n 1)
    k=$(key "$tmp/$3" "$2")
    if awk -v a="$v" -v b="$k" 'BEGIN { d = a - b; s = b < 0 ? -b : b; exit !(a != "" && (d < 0 ? -d : d) <= 5e-6 * s + 1e-300) }'; then
        ok "$3: result line '$1$v' (summary $2 $k)"
    else
        fail "$3: result line '$1$v' against summary $2 $k:"; grep 'result' "$tmp/$3.err" | sed 's/^/    /'
    fi
}
same 'L/eps = ' L_eps load; same 'delta/eps = ' delta_eps load; same 'pmax/E0\* = ' pmax_E0s load
same 'pull-off F_hat = ' pulloff_Fn_hat app; same 'jump-in at delta/eps = ' jump_in_delta app
same 'jump-out at delta/eps = ' jump_out_delta app
same 'W_hat = ' W_hat slide; same '(bulk ' W_hat_bulk slide; same 'L0/eps = ' L0_eps slide
c=$(key "$tmp/slide" cycles_run); p=$(key "$tmp/slide" periodic)
want="$c cycle"; [ "$p" = 1 ] && per=periodic || per="NOT periodic"
if grep '^recip: result:' "$tmp/slide.err" | grep -q "$want.* run, $per"; then ok "slide: result line says $want(s) run, $per"
else fail "slide: result line lacks '$want... run, $per':"; grep result "$tmp/slide.err" | sed 's/^/    /'; fi
for n in load app slide; do
    [ "$(grep -c '^recip: result:' "$tmp/$n.err")" = 1 ] || fail "$n: expected one result line"
    "$bin" -q -o "$tmp/q$n" "$tmp/$n.deck" 2>"$tmp/q$n.err"
    if grep -q 'result' "$tmp/q$n.err"; then fail "$n: -q still prints the result line"; else ok "$n: -q prints no result line"; fi
done
# a 2-task sweep: --task each, then --collect
{ card MATERIAL 1.0 0.49; card INDENTER 100.0; card LOAD 0.004; card MESH 1.0 0 100
  card SWEEP FN_HAT LIST 0.004 0.008; echo END; } >"$tmp/sw.deck"
for k in 0 1; do "$bin" -q --task $k -o "$tmp/sw" "$tmp/sw.deck" 2>/dev/null; done
"$bin" --collect -o "$tmp/sw" "$tmp/sw.deck" 2>"$tmp/sw.err"
rows=$(awk '!/^#/ && NF' "$tmp/sw/sweep.dat" 2>/dev/null | wc -l)
if grep -q "^recip: result: $tmp/sw/sweep.dat written, $rows rows (one a task: 2 finished, 0 not)" "$tmp/sw.err" && [ "$rows" = 2 ]; then
    ok "collect: result line names sweep.dat and its $rows rows"
else
    fail "collect: result line (sweep.dat has $rows rows):"; sed 's/^/    /' "$tmp/sw.err"
fi
exit $bad
