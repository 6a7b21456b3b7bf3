#!/bin/sh
# tools/figures/figures.sh -- the paper's figures (doc/figures.md); run by
# `make figures` from the top of the repository.
#
#   sh tools/figures/figures.sh [--draw-only | --run-only] [figN ...]
#
# 1. Every input/figN.deck (or the named ones; $DECKS for another folder
#    than input) runs as a sweep into
#    output/figN/.  A deck is skipped when `recip --collect` finds every
#    task finished and none stale (a task whose deck.echo, defaults filled
#    in, differs from the deck's: an edited deck reruns); with
#    RERUN_OLDER=1 a task older than bin/recip reruns too.  The tasks that
#    need it run through one make (output/figures/run.mk, calling
#    tools/sweep.mk per deck), $JOBS (default 2) at a time over all the
#    decks, the short-range (dear) decks first; then each deck's collect.
#    A task that is another deck's (its deck.echo the same but for the
#    title) runs once: the others get a copy of its folder, with their own
#    deck.echo and a comment in run.info saying where it came from.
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
DECKS=${DECKS:-input}
FIGDIR=$OUTROOT/figures
GP=tools/figures

draw_only=0
run_only=0
dear=""
seen=""
case ${1:-} in
--draw-only) draw_only=1; shift ;;
--run-only) run_only=1; shift ;;
esac
if [ $# -gt 0 ]; then
    decks=""; for f in "$@"; do decks="$decks $DECKS/${f%.deck}.deck"; done
else
    cheap=""; dear=""
    for d in "$DECKS"/fig*.deck; do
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
    # the status column by its name (columns are added after it)
    awk '/^# task / { for (i = 2; i <= NF; i++) if ($i == "status") c = i - 1 }
         !/^#/ && NF && c { print $1, $c }' "$2/sweep.dat" | while read -r t s; do
        dir=$(printf '%s/task-%04d' "$2" "$t")
        if [ "$s" != 0 ]; then echo "$t"
        elif [ "${RERUN_OLDER:-0}" = 1 ] && [ ! "$dir/status" -nt "$RECIP" ]; then echo "$t"; fi
    done
}

# the same task in other words: a task's deck.echo without its first line
# (which deck, which task) and its TITLE, as a checksum
task_key() {
    "$RECIP" --echo --task "$2" "$1" | sed '1d;/^TITLE/d' | cksum | tr ' ' :
}

# copy task $2 of deck $1 (finished) to task $4 of deck $3: the folder,
# then the copy's own deck.echo and a note in its run.info
copy_task() {
    src=$(printf '%s/%s/task-%04d' "$OUTROOT" "$(basename "$1" .deck)" "$2")
    dst=$(printf '%s/%s/task-%04d' "$OUTROOT" "$(basename "$3" .deck)" "$4")
    if [ "$(cat "$src/status" 2>/dev/null)" != 0 ]; then
        echo "figures: $dst: not copied, $src did not finish" >&2
        return 1
    fi
    rm -rf "$dst" && mkdir -p "$(dirname "$dst")" && cp -R "$src" "$dst" &&
        "$RECIP" --echo --task "$4" "$3" >"$dst/deck.echo" &&
        printf '# copied from %s by tools/figures/figures.sh: the same task but for its title\n' \
            "$src" >>"$dst/run.info"
}

if [ $draw_only = 0 ]; then
    # one make for all the decks' tasks, sharing $JOBS job slots (a deck
    # with one task left does not hold the other core idle), the dear
    # decks first (the longest tasks start first)
    mk=$FIGDIR/run.mk
    all=""; order=""; collect=""
    for deck in $decks; do
        case " $dear " in *" $deck "*) order="$order $deck" ;; esac
    done
    for deck in $decks; do
        case " $order " in *" $deck "*) ;; *) order="$order $deck" ;; esac
    done
    # every task of every figure deck by its key (a finished task of a
    # deck not named here can serve too): "key deck task state", state
    # done, run (to run) or none (not finished, its deck not named), the
    # named decks' in run order first
    keys=$FIGDIR/keys.txt
    : >"$keys"
    for deck in $order $(ls "$DECKS"/fig*.deck); do
        case " $seen " in *" $deck "*) continue ;; esac
        seen="$seen $deck"
        n=$("$RECIP" --list "$deck") || { status=1; continue; }
        out=$OUTROOT/$(basename "$deck" .deck)
        tasks=" $(todo "$deck" "$out" | tr '\n' ' ') "
        case " $order " in *" $deck "*) todo_state=run ;; *) todo_state=none ;; esac
        t=0
        while [ $t -lt "$n" ]; do
            case $tasks in *" $t "*) state=$todo_state ;; *) state=done ;; esac
            echo "$(task_key "$deck" $t) $deck $t $state" >>"$keys"
            t=$((t + 1))
        done
    done
    # per key: its source, a finished task if there is one, else the
    # first to run; the others to run are copies of it
    awk '$4 == "none" { next }
         { k = $1 }
         !(k in src) || (!done[k] && $4 == "done") { src[k] = $2 " " $3; done[k] = $4 == "done" }
         $4 == "run" { todo[++n] = $0 }
         END { for (i = 1; i <= n; i++) { split(todo[i], f, " ");
                   if (src[f[1]] == f[2] " " f[3]) print "run", f[2], f[3];
                   else print "copy", src[f[1]], f[2], f[3] } }' "$keys" >"$FIGDIR/plan.txt"
    : >"$mk.tmp"
    for deck in $order; do
        name=$(basename "$deck" .deck); out=$OUTROOT/$name
        n=$("$RECIP" --list "$deck") || continue
        tasks=$(awk -v d="$deck" '$1 == "run" && $2 == d { print $3 }' "$FIGDIR/plan.txt")
        ncopy=$(awk -v d="$deck" '$1 == "copy" && $4 == d' "$FIGDIR/plan.txt" | wc -l)
        if [ -z "$tasks" ] && [ "$ncopy" = 0 ]; then
            echo "figures: $name: $n tasks up to date" >&2
            continue
        fi
        collect="$collect $name"
        echo "figures: $name: $(echo $tasks | wc -w) of $n tasks to run, $ncopy to copy" \
             "from another deck's" >&2
        [ -n "$tasks" ] || continue
        targets=$(for t in $tasks; do printf 'task-%04d ' "$t"; done)
        all="$all $name"
        printf '%s:\n\t+@$(MAKE) --no-print-directory -f tools/sweep.mk RECIP="%s" DECK="%s" OUT="%s" NTASKS=%s %s\n' \
            "$name" "$RECIP" "$deck" "$out" "$n" "$targets" >>"$mk.tmp"
    done
    t0=$(date +%s)
    if [ -n "$all" ]; then
        { printf '.PHONY: all%s\nall:%s\n' "$all" "$all"; cat "$mk.tmp"; } >"$mk"
        echo "figures: running the tasks of$all, $JOBS at a time" >&2
        "$MAKE" --no-print-directory -j "$JOBS" -f "$mk" all
    fi
    awk '$1 == "copy" { print $2, $3, $4, $5 }' "$FIGDIR/plan.txt" |
        { rc=0; while read -r sd st dd dt; do copy_task "$sd" "$st" "$dd" "$dt" || rc=1; done
          exit $rc; } || status=1
    t1=$(date +%s)
    for name in $collect; do
        "$RECIP" -q --collect -o "$OUTROOT/$name" "$DECKS/$name.deck" || status=1
    done
    if [ -n "$collect" ]; then
        line="$collect: $((t1 - t0)) s, $JOBS at a time"
        echo "figures:$line" >&2
        echo "${line# } $(date '+%F %T')" >>"$FIGDIR/times.txt"
    fi
    rm -f "$mk.tmp"
fi

[ $run_only = 0 ] || exit $status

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
