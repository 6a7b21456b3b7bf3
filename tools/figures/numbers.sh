#!/bin/sh
# tools/figures/numbers.sh -- the numbers doc/figures.md quotes, from the
# sweeps in output/figN/: per task the swept values, W_hat, W_hat_bulk, and
# after the last reversal (-x to +x) of the last cycle (reversal.awk): the
# lag (travel, eps, over which F_t keeps its pre-reversal sign), the largest
# and smallest L/L0 - 1 and the travel where they occur, the peak |F_t/F_n|
# over its end-of-leg value, F_t/F_n at the end of the leg.
#   sh tools/figures/numbers.sh [figN ...] > output/figures/numbers.txt
OUTROOT=${OUTROOT:-output}
[ $# -gt 0 ] || set -- $(for d in input/fig*.deck; do basename "$d" .deck; done)
for name in "$@"; do
    d=$OUTROOT/$name
    [ -f "$d/sweep.dat" ] || continue
    r=$(awk '$1 == "INDENTER" { print $2 }' "$d/deck.echo")
    echo "# $name: $(sed -n 's/^TITLE *//p' "$d/deck.echo")"
    hdr=$(awk '/^# task /{ h = "" } /^# task /{ for (i = 3; i <= NF; i++) { if ($i == "Fn_hat") break; h = h " " $i } print h; exit }' "$d/sweep.dat")
    echo "# task$hdr W_hat W_hat_bulk steady lag_eps dLmax at_eps dLmin at_eps Ftpeak/Ftend FtFn_end"
    awk '/^# task /{ for (i = 2; i <= NF; i++) { if ($i == "Fn_hat") nf = i - 1; if ($i == "W_hat") w = i - 1; if ($i == "W_hat_bulk") wb = i - 1 } }
         !/^#/ && NF { s = $1; for (i = 2; i <= nf - 1; i++) s = s " " $i; print $1, s, $w, $wb }' "$d/sweep.dat" |
    while read -r t rest; do
        td=$(printf '%s/task-%04d' "$d" "$t")
        st=$(awk '$1 == "steady" { print $2 }' "$td/summary.dat" 2>/dev/null)
        # a failed or unfinished task may hold an earlier run's history.dat
        if [ "$(cat "$td/status" 2>/dev/null)" = 0 ] && [ -f "$td/history.dat" ]; then rv=$(awk -v r="$r" -f tools/figures/reversal.awk "$td/history.dat"); else rv="nan nan nan nan nan nan nan"; fi
        echo "$rest ${st:-nan} $rv"
    done | awk '{ printf "%s", $1; for (i = 2; i <= NF; i++) printf " %.4g", $i; printf "\n" }'
    echo
done
