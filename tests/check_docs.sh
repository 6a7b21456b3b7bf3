#!/bin/sh
# check_docs.sh BIN -- the documentation is self-contained and covers what
# the binary really writes.
# Objective: (1) no tracked file (outside .git and .ci) cites the notes
# the project was built from, which a user of the repository does not
# have, and outside doc/ the contract is cited by its path doc/interface.md;
# (2) every summary.dat key that a LOAD run (no adhesion), an APPROACH run
# (adhesion) and a short sliding run write, and an APPROACH and a sliding
# run in physical units (their SI keys), is documented in doc/output.md
# and doc/interface.md, and every file they write in doc/output.md; both
# quote the solver counters that tests/regress.sh leaves out of a diff;
# (3) every option that --help prints, every exit status it names and
# every card of doc/deck.md is in doc/interface.md.  (4) -q and the docs
# agree: with -q a sliding run prints no progress, cycle or result line
# but its warnings, without -q the result line; --help, README.md,
# doc/interface.md and doc/recip.1 all say that -q silences the result
# line too.  About 1 s of CPU.
. tests/lib.sh
export RECIP_GCACHE="$tmp/gcache"    # leave the user's cache alone
out=doc/output.md
itf=doc/interface.md
for f in "$out" "$itf" doc/deck.md; do
    [ -f "$f" ] || { echo "FAIL $f missing"; exit 1; }
done

# (1) citations.  The patterns are written so that this file does not
# match them itself.
cite='\.\./shared|formulation\.md'
if command -v git >/dev/null 2>&1 && git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    git ls-files >"$tmp/files"
else
    find . -type f ! -path './.git/*' ! -path './build/*' ! -path './bin/*' \
        ! -path './output/*' | sed 's|^\./||' >"$tmp/files"
fi
grep -v '^\.ci/' "$tmp/files" | while read -r f; do
    [ -f "$f" ] && grep -I -n -E "$cite" "$f" /dev/null
done >"$tmp/cites"
if [ -s "$tmp/cites" ]; then
    fail "files cite notes outside the repository:"; sed 's/^/    /' "$tmp/cites"
else ok "no tracked file cites notes outside the repository ($(wc -l <"$tmp/files") files)"; fi
grep -v -e '^\.ci/' -e '^doc/' "$tmp/files" | while read -r f; do
    [ -f "$f" ] && grep -I -n -E '(^|[^/])interface\.md' "$f" /dev/null
done >"$tmp/bare"
if [ -s "$tmp/bare" ]; then
    fail "interface contract cited without its path doc/interface.md:"; sed 's/^/    /' "$tmp/bare"
else ok "outside doc/ the contract is cited as doc/interface.md"; fi

# (2) three tiny runs
{ card MATERIAL 1.0 0.49; card INDENTER 100; card LOAD 0.012; card MESH 1.0; echo END; } >"$tmp/load.deck"
{ card MATERIAL 0.1 0.49; card INDENTER 100; card ADHESION 1.0 5.0
  card APPROACH 0.5 -3 1.0 0.1; card MESH 0.5 300 60; echo END; } >"$tmp/approach.deck"
{ short_sliding; echo END; } >"$tmp/sliding.deck"
# the same two in physical units (doc/deck.md): their SI keys too
{ card SOLID 2.0E8 2.0E9 0.49 0.01; card CYLINDER 4.0E-8; card WORK 0.06 4.0E-10 2.0E-9
  card APPROACH 0.5 -3 '' 0.1; card MOTION 4.0E-8; card MESH 0.5 300 60; echo END; } >"$tmp/si_approach.deck"
{ card SOLID 2.0E8 2.0E9 0.49 0.01; card CYLINDER 4.0E-8; card WORK 0.06 4.0E-10 2.0E-9
  card FORCE -0.01; card SLIDING '' '' 1 0.5; card MOTION 4.0E-8 4.0E-9
  card MESH 0.5 600 60; echo END; } >"$tmp/si_sliding.deck"
# documented KEY FILE: the key appears in FILE as `KEY`
documented() { grep -F -q "\`$1\`" "$2"; }
for run in load approach sliding si_approach si_sliding; do
    one $run
    if [ "$(cat "$tmp/$run.rc")" != 0 ] || [ ! -f "$tmp/$run/summary.dat" ]; then
        fail "$run run: exit status $(cat "$tmp/$run.rc"): $(head -3 "$tmp/$run.err")"; continue
    fi
    keys=$(awk '!/^#/ && NF { print $1 }' "$tmp/$run/summary.dat")
    n=0; miss=""
    for k in $keys; do
        n=$((n + 1))
        documented "$k" "$out" || miss="$miss $k ($out)"
        documented "$k" "$itf" || miss="$miss $k ($itf)"
    done
    if [ -n "$miss" ] || [ "$n" -eq 0 ]; then fail "$run run: summary keys not documented:$miss"
    else ok "$run run: its $n summary keys are in doc/output.md and doc/interface.md"; fi
    miss=""
    for f in $(ls "$tmp/$run"); do
        documented "$f" "$out" || miss="$miss $f"
    done
    if [ -n "$miss" ]; then fail "$run run: files not in doc/output.md:$miss"
    else ok "$run run: the files it writes ($(ls "$tmp/$run" | tr '\n' ' '| sed 's/ $//')) are in doc/output.md"; fi
    miss=""
    for k in $(awk '!/^#/ && NF { print $1 }' "$tmp/$run/run.info"); do
        documented "$k" "$out" || miss="$miss $k"
    done
    [ -z "$miss" ] || fail "$run run: run.info keys not in doc/output.md:$miss"
done

# the counters a diff must leave out: output.md quotes regress.sh's list
c=$(sed -n "s/^ *counters='\(.*\)'$/\1/p" tests/regress.sh | head -1)
if [ -n "$c" ] && grep -F -q "$c" "$out" && grep -F -q "$c" "$itf"; then
    ok "the solver counters of tests/regress.sh are quoted in $out and $itf"
else fail "the counters of tests/regress.sh ($c) are not quoted as they are in $out and $itf"; fi

# (3) the command line and the cards
"$bin" --help >"$tmp/help" || fail "--help: exit status $?"
opts=$(grep -oE '(^|[[:space:]])--?[a-z][a-z-]*' "$tmp/help" | tr -d ' \t' | sort -u)
n=0; miss=""
for o in $opts; do
    n=$((n + 1))
    grep -q -E "\`$o[\` ]" "$itf" || miss="$miss $o"
done
if [ -n "$miss" ] || [ "$n" -lt 5 ]; then fail "options of --help not in doc/interface.md:$miss ($n found)"
else ok "the $n options of --help are in doc/interface.md"; fi
st=$(sed -n 's/.*exit status: *//p' "$tmp/help" | grep -oE '(^|[ ,])[0-9]+ ' | tr -d ' ,')
miss=""
for s in $st; do grep -q -E "^\| $s \|" "$itf" || miss="$miss $s"; done
if [ -n "$miss" ] || [ -z "$st" ]; then fail "exit statuses of --help not in doc/interface.md's table:$miss"
else ok "exit statuses $(echo $st) are in doc/interface.md"; fi
cards=$(sed -n 's/^### \([A-Z][A-Z]*\).*/\1/p' doc/deck.md)
miss=""
for c in $cards; do grep -q -E "^\| \`$c\` \|" "$itf" || miss="$miss $c"; done
if [ -n "$miss" ] || [ -z "$cards" ]; then fail "cards of doc/deck.md not in doc/interface.md:$miss"
else ok "the $(echo $cards | wc -w) cards of doc/deck.md are in doc/interface.md"; fi
# (4) -q
"$bin" -q -o "$tmp/q1" "$tmp/sliding.deck" 2>"$tmp/q1.err"; r1=$?
"$bin" -o "$tmp/q2" "$tmp/sliding.deck" 2>"$tmp/q2.err"; r2=$?
if [ $r1 -eq 0 ] && [ $r2 -eq 0 ] && ! grep -Eq '^recip: (result|cycle|run-in|cycles|done):' "$tmp/q1.err" &&
   grep -q 'warning' "$tmp/q1.err" && grep -q '^recip: result:' "$tmp/q2.err"; then
    ok "(4) -q: no progress, cycle or result line, the warnings kept; without it the result line"
else fail "(4) -q: exits $r1 $r2; with -q: $(grep -c . "$tmp/q1.err") lines: $(grep -E 'result|cycle' "$tmp/q1.err" | head -2)"; fi
miss=""
grep -E '^ *-q ' "$tmp/help" | grep -q 'result' || miss="$miss --help"
grep -A1 -E 'progress line a second' README.md | tr '\n' ' ' | grep -q '`-q` silences both' || miss="$miss README.md"
grep -E '^\| `-q` \|' "$itf" | grep -q 'no result line' || miss="$miss $itf"
grep -A2 '^\.B \\-q$' doc/recip.1 | grep -q 'no result line' || miss="$miss doc/recip.1"
[ -z "$miss" ] && ok "(4) --help, README.md, $itf and doc/recip.1 say that -q silences the result line" ||
    fail "(4) -q's documentation does not say it silences the result line:$miss"
exit $bad
