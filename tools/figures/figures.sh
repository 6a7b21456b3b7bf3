#!/bin/sh
# tools/figures/figures.sh -- the paper's figures (doc/figures.md); run by
# `make figures` from the top of the repository.
#
#   sh tools/figures/figures.sh [--draw-only] [figN ...]
#
# 1. Every input/figN.deck (or the named ones) runs as a sweep into
#    output/figN/.  A deck is skipped when `recip --collect` finds every
#    task finished and none stale (a task whose deck.echo, defaults filled
#    in, differs from the deck's: an edited deck reruns); with
#    RERUN_OLDER=1 a task older than bin/recip reruns too.  The tasks that
#    need it run through one make (output/figures/run.mk, calling
#    tools/sweep.mk per deck), $JOBS (default 2) at a time over all the
#    decks, the short-range (dear) decks first; then each deck's collect.
#    The wall time goes to stderr and to output/figures/times.txt.
# 2. tools/figures/figN.gp draw output/figures/figN.png (pngcairo when
#    gnuplot has it, else png): gnuplot -e "term='...'; out='...'; d='output'".
# Exit status: 1 when a sweep is incomplete (its figure is still drawn from
# the tasks that finished) or a plot failed.
set -u
RECIP=${RECIP:-bin/recip}
MAKE=${MAKE:-make}
JOBS=${JOBS:-2}
OUTROOT=${OUTROOT:-output}
FIGDIR=$OUTROOT/figures
GP=tools/figures

draw_only=0
dear=""
if [ "${1:-}" = --draw-only ]; then draw_only=1; shift; fi
if [ $# -gt 0 ]; then
    decks=""; for f in "$@"; do decks="$decks input/${f%.deck}.deck"; done
else
    cheap=""; dear=""
    for d in input/fig*.deck; do
        if grep -Eqi '^(ADHESION +6\.08|SWEEP +MU_T)' "$d"; then dear="$dear $d"; else cheap="$cheap $d"; fi
    done
    decks="$cheap $dear"
fi
mkdir -p "$FIGDIR"
status=0

# the tasks of DECK in OUT that must run: not finished or stale (or older
# than the binary, RERUN_OLDER=1), one number a line
todo() {
    "$RECIP" -q --collect -o "$2" "$1" >/dev/null 2>&1
    [ -f "$2/sweep.dat" ] || { n=$("$RECIP" --list "$1") && seq 0 $((n - 1)); return; }
    awk '!/^#/ && NF { print $1, $NF }' "$2/sweep.dat" | while read -r t s; do
        dir=$(printf '%s/task-%04d' "$2" "$t")
        if [ "$s" != 0 ]; then echo "$t"
        elif [ "${RERUN_OLDER:-0}" = 1 ] && [ ! "$dir/status" -nt "$RECIP" ]; then echo "$t"; fi
    done
}

if [ $draw_only = 0 ]; then
    # one make for all the decks' tasks, sharing $JOBS job slots (a deck
    # with one task left does not hold the other core idle), the dear
    # decks first (the longest tasks start first)
    mk=$FIGDIR/run.mk
    all=""; order=""
    for deck in $decks; do
        case " $dear " in *" $deck "*) order="$order $deck" ;; esac
    done
    for deck in $decks; do
        case " $order " in *" $deck "*) ;; *) order="$order $deck" ;; esac
    done
    : >"$mk.tmp"
    for deck in $order; do
        name=$(basename "$deck" .deck); out=$OUTROOT/$name
        n=$("$RECIP" --list "$deck") || { status=1; continue; }
        tasks=$(todo "$deck" "$out")
        if [ -z "$tasks" ]; then
            echo "figures: $name: $n tasks up to date" >&2
            continue
        fi
        targets=$(for t in $tasks; do printf 'task-%04d ' "$t"; done)
        echo "figures: $name: $(echo $tasks | wc -w) of $n tasks to run" >&2
        all="$all $name"
        printf '%s:\n\t+@$(MAKE) --no-print-directory -f tools/sweep.mk RECIP="%s" DECK="%s" OUT="%s" NTASKS=%s %s\n' \
            "$name" "$RECIP" "$deck" "$out" "$n" "$targets" >>"$mk.tmp"
    done
    if [ -n "$all" ]; then
        { printf '.PHONY: all%s\nall:%s\n' "$all" "$all"; cat "$mk.tmp"; } >"$mk"
        t0=$(date +%s)
        echo "figures: running the tasks of$all, $JOBS at a time" >&2
        "$MAKE" --no-print-directory -j "$JOBS" -f "$mk" all
        t1=$(date +%s)
        for name in $all; do
            "$RECIP" -q --collect -o "$OUTROOT/$name" "input/$name.deck" || status=1
        done
        line="$all: $((t1 - t0)) s, $JOBS at a time"
        echo "figures:$line" >&2
        echo "${line# } $(date '+%F %T')" >>"$FIGDIR/times.txt"
    fi
    rm -f "$mk.tmp"
fi

# the terminal: pngcairo if this gnuplot has it
if gnuplot -e 'set terminal' 2>&1 | grep -q pngcairo; then
    term="pngcairo size 1400,900 enhanced font ',11'"
else
    term="png size 1400,900 enhanced"
fi
for deck in $decks; do
    name=$(basename "$deck" .deck)
    case $name in fig4a|fig4b) gp=$GP/fig4.gp ;; fig6a|fig6b) gp=$GP/fig6.gp ;; *) gp=$GP/$name.gp ;; esac
    [ -f "$gp" ] || { echo "figures: no $gp" >&2; status=1; continue; }
    [ -d "$OUTROOT/$name" ] || { echo "figures: no $OUTROOT/$name, not drawn" >&2; status=1; continue; }
    if gnuplot -e "term=\"$term\"; out=\"$FIGDIR/$name.png\"; d=\"$OUTROOT/$name\"; name=\"$name\"" "$gp"; then
        echo "figures: $FIGDIR/$name.png" >&2
    else
        echo "figures: $gp failed" >&2; status=1
    fi
done
exit $status
