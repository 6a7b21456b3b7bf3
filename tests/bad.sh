#!/bin/sh
# bad.sh BIN -- every malformed deck in tests/bad/ must be refused.
#
# For each tests/bad/NN-name.deck, run from the repository root
#     BIN -q -o TMP/out tests/bad/NN-name.deck
# and check that it exits with status 2, that its stderr matches the
# extended regex on the first line of tests/bad/NN-name.expect, that TMP/out
# was not created and that nothing appeared in output/ or in the current
# directory.  An optional second line "errors N" also asks for exactly N
# errors ("recip: N error(s) in ..."): a mistake reported once, not again
# in other words.
# Prints "ok NN-name" or "FAIL NN-name: reason" per deck, then
# "N passed, N failed"; exits non-zero if any deck failed.
set -u

if [ $# -ne 1 ]; then
    echo "usage: tests/bad.sh BIN" >&2
    exit 2
fi
bin=$1
case $bin in
    /*) ;;
    */*) bin=$(pwd)/$bin ;;        # relative to where we were called
esac
cd "$(dirname "$0")/.." || exit 2  # the .expect paths start at the root
if [ ! -x "$bin" ] && ! command -v "$bin" >/dev/null 2>&1; then
    echo "tests/bad.sh: $bin is not an executable" >&2
    exit 2
fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/bad.XXXXXX") || exit 2
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' INT TERM HUP

# A deck must never make the reader hang; give each run a time limit.
limit=""
command -v timeout >/dev/null 2>&1 && limit="timeout 30"

# What the run may not change: output/ and the current directory.
snapshot() {
    ls -A output 2>/dev/null
    echo "--"
    ls -A
}

pass=0
fail=0
for deck in tests/bad/*.deck; do
    [ -e "$deck" ] || continue
    name=$(basename "$deck" .deck)
    expect=tests/bad/$name.expect
    why=""
    if [ ! -f "$expect" ]; then
        why="no $expect"
    else
        re=$(head -n 1 "$expect")
        nerr=$(sed -n '2s/^errors \([0-9][0-9]*\)$/\1/p' "$expect")
        rm -rf "$tmp/out"
        snapshot >"$tmp/before"
        $limit "$bin" -q -o "$tmp/out" "$deck" >"$tmp/stdout" 2>"$tmp/stderr"
        rc=$?
        snapshot >"$tmp/after"
        if [ "$rc" -eq 124 ] && [ -n "$limit" ]; then
            why="timed out"
        elif [ "$rc" -gt 128 ]; then
            why="killed by signal $((rc - 128))"
        elif [ "$rc" -ne 2 ]; then
            why="exit status $rc, expected 2"
        elif ! grep -Eaq -e "$re" "$tmp/stderr"; then
            why="stderr does not match /$re/: $(head -n 3 "$tmp/stderr" | tr '\n' '|')"
        elif [ -n "$nerr" ] && ! grep -Eq "^recip: $nerr errors? in " "$tmp/stderr"; then
            why="expected $nerr error(s): $(grep -E '^recip: [0-9]+ errors? in' "$tmp/stderr")"
        elif [ -e "$tmp/out" ]; then
            why="the output folder was created"
        elif ! cmp -s "$tmp/before" "$tmp/after"; then
            why="files appeared: $(diff "$tmp/before" "$tmp/after" | grep '^>' | tr '\n' ' ')"
        fi
    fi
    if [ -z "$why" ]; then
        pass=$((pass + 1))
        echo "ok $name"
    else
        fail=$((fail + 1))
        echo "FAIL $name: $why"
    fi
done
if [ $((pass + fail)) -eq 0 ]; then
    echo "FAIL no decks in tests/bad/"
    fail=1
fi
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
