#!/bin/sh
# regress.sh BIN -- run every tests/regress/NAME.deck and compare its tables
# with tests/regress/NAME/*.ref by numdiff, with the tolerances stated per
# table in tests/regress/NAME/tolerances ("FILE numdiff-options  # why").
# Header lines (#) carry the code version and are not compared, nor are
# the solver's counters in summary.dat (iterations, factorizations...):
# they measure the path taken, not the answer (nor are the iteration
# columns of approach.dat and history.dat: their tolerances say -X).
# A deck with SWEEP cards runs task by task (--task), then --collect; its
# FILEs are paths in the sweep's folder (sweep.dat, task-0001/cycles.dat).
# One BLAS thread unless told (the .ref were made so); no G cache, so the
# tables come from this binary and this CPU's BLAS alone.
bin=${1:-bin/recip}
OPENBLAS_NUM_THREADS=${OPENBLAS_NUM_THREADS:-1}; export OPENBLAS_NUM_THREADS
RECIP_GCACHE=off; export RECIP_GCACHE
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bad=0
. tests/run_deck.sh
for deck in tests/regress/*.deck; do
    name=$(basename "$deck" .deck)
    ref="tests/regress/$name"
    if ! run_deck "$bin" "$deck" "$tmp/$name"; then
        echo "FAIL $name: run failed"; bad=1; continue
    fi
    while read -r file opts; do
        case "$file" in ''|'#'*) continue ;; esac
        opts=${opts%%#*}; opts=$(echo $opts)
        counters='^(newton_iters|dense_lu|gmres_solves|gmres_iters|G_columns|G_cached|steps|step_cuts) '
        grep -v '^#' "$ref/$file.ref" | grep -Ev "$counters" >"$tmp/a"
        [ -f "$tmp/$name/$file" ] || { echo "FAIL $name/$file: missing"; bad=1; continue; }
        grep -v '^#' "$tmp/$name/$file" | grep -Ev "$counters" >"$tmp/b"
        # shellcheck disable=SC2086
        if numdiff -q $opts "$tmp/a" "$tmp/b" >/dev/null; then
            echo "ok   $name/$file ($opts)"
        else
            echo "FAIL $name/$file ($opts):"; numdiff -S $opts "$tmp/a" "$tmp/b" | tail -5; bad=1
        fi
    done <"$ref/tolerances"
done
exit $bad
