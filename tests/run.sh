#!/bin/sh
# run.sh BUILD [BIN] -- the whole test suite: unit tests, bad decks, analytic
# checks, regression tables, run with the binary BIN (default bin/recip;
# `make test SANITIZE=1` passes bin/recip-san).  Prints one line per part
# and a closing "N passed, N failed"; exits non-zero on any failure.
# RECIP_QUICK=1 skips the slow checks named in $slow (each named as SKIP):
# those that took 30 s or more under ASan (2 busy cores) when listed,
# check_slurm (daemons, not memory) and check_valgrind (skips under ASan).
# Sanitizer reports written to BUILD/sanitizer.* (the Makefile's log_path
# under SANITIZE=1) fail the suite even where a check ignored the crash.
build=${1:-build/opt}
bin=${2:-bin/recip}
slow="check_claims check_elastic check_extremes check_hunter check_loadpath check_paths check_restart check_slurm check_valgrind"
rm -f "$build"/sanitizer.*
pass=0
fail=0
failed=""
part() {   # part NAME CMD...: run a part, log into build/test-NAME.log
    name=$1; shift
    log="$build/test-$name.log"
    if "$@" >"$log" 2>&1; then
        pass=$((pass + 1)); echo "PASS $name"
    else
        fail=$((fail + 1)); failed="$failed $name"; echo "FAIL $name (see $log)"
        tail -n 20 "$log" | sed 's/^/    /'
    fi
}
for t in "$build"/test_*; do
    [ -x "$t" ] || continue
    part "$(basename "$t")" "$t"
done
skipped=""
for s in tests/check_*.sh; do
    [ -f "$s" ] || continue
    n=$(basename "$s" .sh)
    case "${RECIP_QUICK:-0}: $slow " in
        "1:"*" $n "*) skipped="$skipped $n"; echo "SKIP $n (RECIP_QUICK=1)"; continue ;;
    esac
    part "$n" sh "$s" "$bin"
done
[ -f tests/bad.sh ] && part bad-decks sh tests/bad.sh "$bin"
part regress sh tests/regress.sh "$bin"
for r in "$build"/sanitizer.*; do
    [ -f "$r" ] || continue
    fail=$((fail + 1)); echo "FAIL sanitizer report $r"
    head -n 30 "$r" | sed 's/^/    /'
done
[ -n "$skipped" ] && echo "skipped (RECIP_QUICK=1):$skipped"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
