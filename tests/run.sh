#!/bin/sh
# run.sh BUILD [BIN] -- the whole test suite: unit tests, bad decks, analytic
# checks, regression tables, run with the binary BIN (default bin/recip;
# `make test SANITIZE=1` passes bin/recip-san).  Prints one line per part
# (PASS, FAIL or SKIP with its reason) and a closing
# "N passed, N failed, N skipped"; exits non-zero on any failure.
# A part that exits 77 could not run (a missing tool, say): it is counted as
# skipped, never as passed, and its log's last "SKIP" line gives the reason.
# RECIP_QUICK=1 skips the slow checks named in $slow (each named as SKIP):
# those that took 30 s or more under ASan (2 busy cores) when listed,
# check_slurm (daemons, not memory) and check_valgrind (skips under ASan).
# RECIP_PARTS="name ..." runs only the parts named (tests/kernels.sh, make
# check T=NAME).
# Sanitizer reports written to BUILD/sanitizer.* (the Makefile's log_path
# under SANITIZE=1) fail the suite even where a check ignored the crash.
# The suite has a cache of G and of loaded starts of its own, fresh at every
# run and removed after it (unless RECIP_GCACHE is set): what the user's
# cache holds, perhaps from another build or another BLAS kernel, must not
# decide a result.
build=${1:-build/opt}
bin=${2:-bin/recip}
# the build folder, where the checks find the programs the Makefile builds
# for them ($build/hunter, $build/gstruct)
RECIP_BUILD=$build; export RECIP_BUILD
slow="check_accuracy check_adapt check_claims check_cycle check_elastic check_extremes check_hunter check_loadpath check_paths check_restart check_slurm check_valgrind"
rm -f "$build"/sanitizer.*
if [ -z "${RECIP_GCACHE:-}" ]; then
    gc=$(mktemp -d "${TMPDIR:-/tmp}/recip-test-cache.XXXXXX") || exit 2
    trap 'rm -rf "$gc"' EXIT
    trap 'exit 130' INT TERM
    RECIP_GCACHE=$gc/cache; export RECIP_GCACHE
fi
pass=0
fail=0
skip=0
failed=""
skipped=""
wanted() {  # wanted NAME: in RECIP_PARTS, or no RECIP_PARTS
    [ -z "${RECIP_PARTS:-}" ] && return 0
    case " $RECIP_PARTS " in *" $1 "*) return 0 ;; esac
    return 1
}
part() {   # part NAME CMD...: run a part, log into BUILD/test-NAME.log
    name=$1; shift
    wanted "$name" || return 0
    log="$build/test-$name.log"
    "$@" >"$log" 2>&1
    rc=$?
    if [ "$rc" -eq 0 ]; then
        pass=$((pass + 1)); echo "PASS $name"
    elif [ "$rc" -eq 77 ]; then
        skip=$((skip + 1)); skipped="$skipped $name"
        why=$(grep '^SKIP' "$log" | tail -n 1 | sed 's/^SKIP *//')
        echo "SKIP $name (${why:-no reason given})"
    else
        fail=$((fail + 1)); failed="$failed $name"; echo "FAIL $name (see $log)"
        tail -n 20 "$log" | sed 's/^/    /'
    fi
}
for t in "$build"/test_*; do
    [ -x "$t" ] || continue
    part "$(basename "$t")" "$t"
done
for s in tests/check_*.sh; do
    [ -f "$s" ] || continue
    n=$(basename "$s" .sh)
    wanted "$n" || continue
    case "${RECIP_QUICK:-0}: $slow " in
        "1:"*" $n "*) skip=$((skip + 1)); skipped="$skipped $n"; echo "SKIP $n (RECIP_QUICK=1: a slow check)"; continue ;;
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
[ -n "$failed" ] && echo "failed:$failed"
[ -n "$skipped" ] && echo "skipped:$skipped"
echo "$pass passed, $fail failed, $skip skipped"
[ "$fail" -eq 0 ]
