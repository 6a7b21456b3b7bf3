#!/bin/sh
# regress-exact.sh -- the regression decks' tables, byte for byte: for the
# refactoring steps, which must leave every table as it was.
#
#   tools/regress-exact.sh record BIN DIR
#       runs every tests/regress/NAME.deck with the binary BIN into DIR/NAME/
#       (a SWEEP deck task by task with --task, then --collect), one BLAS
#       thread, no G cache; stderr goes to DIR/NAME.log.  Exit 1 if a run
#       fails.
#   tools/regress-exact.sh compare DIR1 DIR2
#       compares every file of two records but run.info (host, date, cost),
#       the checkpoints (binary, naming their build) and the logs, '#' lines
#       dropped (they carry the code version), and names each file that
#       differs or exists on one side only; a log that
#       differs is named as a note, not a failure (messages may be reworded).
#       Exit 0 when every file is identical, 1 otherwise.
#
# Run from the top of the repository, e.g. for a refactoring step:
#   git worktree add /tmp/before HEAD && make -C /tmp/before BUILD=build/opt
#   tools/regress-exact.sh record /tmp/before/bin/recip /tmp/exact-before
#   make BUILD=build/mine BIN=bin/recip-mine
#   tools/regress-exact.sh record bin/recip-mine /tmp/exact-after
#   tools/regress-exact.sh compare /tmp/exact-before /tmp/exact-after
# The decks are those of this tree (given to BIN as tests/regress/NAME.deck,
# so that the deck paths written into the tables are the same on both sides).
# Byte identity holds for one binary's arithmetic on one CPU: compare
# records made on the same machine with the same OpenBLAS kernel.
usage() { echo "usage: $0 record BIN DIR | compare DIR1 DIR2" >&2; exit 2; }
[ $# -eq 3 ] || usage
OPENBLAS_NUM_THREADS=1; export OPENBLAS_NUM_THREADS
RECIP_GCACHE=off; export RECIP_GCACHE

. tests/run_deck.sh

case $1 in
record)
    bin=$2 out=$3 bad=0
    [ -x "$bin" ] || { echo "$0: $bin is not an executable" >&2; exit 2; }
    [ -d tests/regress ] || { echo "$0: run from the top of the repository" >&2; exit 2; }
    [ -e "$out" ] && { echo "$0: $out exists; give a new folder" >&2; exit 2; }
    mkdir -p "$out" || exit 2
    for deck in tests/regress/*.deck; do
        name=$(basename "$deck" .deck)
        if run_deck "$bin" "$deck" "$out/$name" 2>"$out/$name.log"; then
            echo "recorded $name"
        else
            echo "FAIL $name: run failed (see $out/$name.log)"; bad=1
        fi
    done
    exit $bad ;;
compare)
    a=$2 b=$3 bad=0
    [ -d "$a" ] && [ -d "$b" ] || usage
    tmp=$(mktemp -d)
    trap 'rm -rf "$tmp"' EXIT
    # checkpoints are binary states that name their build (never equal)
    (cd "$a" && find . -type f ! -name run.info ! -name 'checkpoint*' | sort) >"$tmp/la"
    (cd "$b" && find . -type f ! -name run.info ! -name 'checkpoint*' | sort) >"$tmp/lb"
    comm -23 "$tmp/la" "$tmp/lb" | sed "s|^|FAIL only in $a: |"
    comm -13 "$tmp/la" "$tmp/lb" | sed "s|^|FAIL only in $b: |"
    [ -n "$(comm -3 "$tmp/la" "$tmp/lb")" ] && bad=1
    n=0
    for f in $(comm -12 "$tmp/la" "$tmp/lb"); do
        grep -v '^#' "$a/$f" >"$tmp/a"
        grep -v '^#' "$b/$f" >"$tmp/b"
        if cmp -s "$tmp/a" "$tmp/b"; then
            n=$((n + 1))
        else
            case $f in
            *.log) echo "note: $f differs" ;;
            *) echo "FAIL $f differs from $(cmp "$tmp/a" "$tmp/b" | sed "s/.*differ: //")"; bad=1 ;;
            esac
        fi
    done
    echo "$n files identical"
    exit $bad ;;
*) usage ;;
esac
