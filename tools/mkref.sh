#!/bin/sh
# mkref.sh NAME -- regenerate tests/regress/NAME/*.ref from the current
# build.  Only after checking the new tables against theory (doc/verification.md).
set -e
RECIP_GCACHE=off; export RECIP_GCACHE   # the refs count G columns computed, not read
name=$1
out=$(mktemp -d)
bin/recip -q -o "$out" "tests/regress/$name.deck"
while read -r file opts; do
    case "$file" in ''|'#'*) continue ;; esac
    cp "$out/$file" "tests/regress/$name/$file.ref"
done <"tests/regress/$name/tolerances"
rm -rf "$out"
