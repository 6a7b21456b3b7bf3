#!/bin/sh
# codestats.sh -- the code's shape against the bar of doc/architecture.md
# ("The bar"): run from the top of the repository,
#
#   tools/codestats.sh        the numbers, one line per bar; exit 1 if one fails
#   tools/codestats.sh -v     and the ten longest functions, the ten with
#                             most parameters
#
# The bars:
#   - no file in src/ over 1000 lines;
#   - no function over 110 lines (from the first line of its signature to
#     its closing brace) and none with more than 8 parameters;
#   - newton*.c, surf.c, steady.c, gtoe.c and sol.c do not see deck_t,
#     even through their includes (`cc -E -Isrc`, the preprocessed text);
#   - visco_t is opaque: its struct is defined in visco.c alone, so that
#     no other file can read its fields (the compiler refuses);
#   - no commit hash in doc/ outside doc/history.md (a word of 7 to 40
#     hex digits with a letter and a digit, a number's mantissa before its
#     exponent, such as the 4733357e of 4.4733357e-4, aside);
#   - the includes follow the layering: doc/architecture.md's module table
#     lists every file of src/ once, and a file includes only files of its
#     own module or of a module above it in the table.
# Needs sh, awk, grep, sed and a C compiler ($CC, default cc).
verbose=0
[ "${1:-}" = -v ] && verbose=1
CC=${CC:-cc}
[ -d src ] && [ -f doc/architecture.md ] || { echo "codestats: run from the top of the repository" >&2; exit 2; }
tmp=$(mktemp -d) || exit 2
trap 'rm -rf "$tmp"' EXIT
fail=0
say() {   # say OK|FAIL TEXT
    printf '%-4s %s\n' "$1" "$2"
    [ "$1" = ok ] || fail=1
}

# ---------------------------------------------------------- file lengths
wc -l src/*.c src/*.h | awk '$2 != "total"' | sort -n >"$tmp/files"
nf=$(wc -l <"$tmp/files")
set -- $(tail -n 1 "$tmp/files")
long=$(awk '$1 > 1000' "$tmp/files" | wc -l)
[ "$long" -eq 0 ] && r=ok || r=FAIL
say $r "files: $nf in src/, the longest $2 with $1 lines (bar 1000; $long over it)"

# ---------------------------------------------------- functions: length and parameters
# Each definition found by scanning the text outside comments, strings,
# character constants and preprocessor lines: a { at brace depth 0 whose
# preamble (the text since the last ; or } at depth 0) ends in ")" opens a
# function.  One line per function: FILE:LINE NAME LINES PARAMETERS.
for f in src/*.c src/*.h; do
    awk -v file="$f" '
    function flush_pre() { pre = ""; pre_line = 0 }
    {
        line = $0
        if (!incomment && contline) { contline = (line ~ /\\$/); next }
        if (!incomment && depth == 0 && line ~ /^[ \t]*#/) { contline = (line ~ /\\$/); next }
        n = length(line); i = 1; out = ""
        while (i <= n) {
            c = substr(line, i, 1); c2 = substr(line, i, 2)
            if (incomment) {
                if (c2 == "*/") { incomment = 0; i += 2 } else i++
                continue
            }
            if (c2 == "/*") { incomment = 1; i += 2; out = out " "; continue }
            if (c2 == "//") break
            if (c == "\"" || c == "\047") {
                q = c; i++
                while (i <= n && substr(line, i, 1) != q) { if (substr(line, i, 1) == "\\") i++; i++ }
                i++; out = out "0"; continue
            }
            if (depth == 0) {
                if (c == "{") {
                    p = pre
                    sub(/[ \t]+$/, "", p)
                    if (p ~ /\)$/ && p !~ /=[^()]*$/) {
                        infunc = 1; fstart = pre_line; fsig = p
                    } else infunc = 0
                    depth = 1; i++; continue
                }
                if (c == ";" || c == "}") { flush_pre(); i++; continue }
                if (c !~ /[ \t]/ && pre_line == 0) pre_line = NR
                pre = pre c
                i++; continue
            }
            if (c == "{") depth++
            else if (c == "}") {
                depth--
                if (depth == 0) {
                    if (infunc) report(fsig, fstart, NR)
                    infunc = 0; flush_pre()
                }
            }
            i++
        }
        if (depth == 0 && pre != "") pre = pre " "
    }
    function report(sig, l0, l1,   k, d, np, open, nm, plist, ch) {
        # the parameter list: from the ( matching the last )
        d = 0
        for (k = length(sig); k > 0; k--) {
            ch = substr(sig, k, 1)
            if (ch == ")") d++
            else if (ch == "(") { d--; if (d == 0) { open = k; break } }
        }
        plist = substr(sig, open + 1, length(sig) - open - 1)
        nm = substr(sig, 1, open - 1); sub(/[ \t]+$/, "", nm)
        sub(/.*[^A-Za-z0-9_]/, "", nm)
        gsub(/^[ \t]+|[ \t]+$/, "", plist)
        if (plist == "" || plist == "void") np = 0
        else {
            np = 1; d = 0
            for (k = 1; k <= length(plist); k++) {
                ch = substr(plist, k, 1)
                if (ch == "(" || ch == "[") d++
                else if (ch == ")" || ch == "]") d--
                else if (ch == "," && d == 0) np++
            }
        }
        printf "%s:%d %s %d %d\n", file, l0, nm, l1 - l0 + 1, np
    }' "$f"
done >"$tmp/funcs"
nfun=$(wc -l <"$tmp/funcs")
med=$(awk '{ print $3 }' "$tmp/funcs" | sort -n | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }')
set -- $(sort -k3,3n "$tmp/funcs" | tail -n 1)
over=$(awk '$3 > 110' "$tmp/funcs" | wc -l)
[ "$over" -eq 0 ] && r=ok || r=FAIL
say $r "functions: $nfun, median $med lines, the longest $2 ($1) with $3 lines (bar 110; $over over it)"
set -- $(sort -k4,4n "$tmp/funcs" | tail -n 1)
many=$(awk '$4 > 8' "$tmp/funcs" | wc -l)
[ "$many" -eq 0 ] && r=ok || r=FAIL
say $r "parameters: at most $4, $2 ($1) (bar 8; $many over it)"
if [ "$verbose" = 1 ]; then
    echo "     the longest functions (lines, parameters):"
    sort -k3,3nr "$tmp/funcs" | head -n 10 | awk '{ printf "       %4d %2d  %s  %s\n", $3, $4, $2, $1 }'
    echo "     the most parameters (parameters, lines):"
    sort -k4,4nr -k3,3nr "$tmp/funcs" | head -n 10 | awk '{ printf "       %4d %4d  %s  %s\n", $4, $3, $2, $1 }'
fi
awk '$3 > 110 || $4 > 8 { printf "     over the bar: %s %s, %d lines, %d parameters\n", $2, $1, $3, $4 }' "$tmp/funcs"

# ------------------------------------------------ deck_t behind the includes
seen=""
dbad=0
for f in src/newton*.c src/surf.c src/steady.c src/gtoe.c src/sol.c; do
    n=$($CC -std=c99 -D_XOPEN_SOURCE=700 -E -Isrc "$f" 2>"$tmp/cpp.err" | grep -c deck_t)
    if [ -s "$tmp/cpp.err" ]; then
        echo "     cc -E $f: $(head -n 1 "$tmp/cpp.err")"; dbad=1; continue
    fi
    seen="$seen ${f#src/} $n,"
    [ "$n" -eq 0 ] || dbad=1
done
[ "$dbad" -eq 0 ] && r=ok || r=FAIL
say $r "deck_t: lines of cc -E -Isrc that name it:${seen%,} (bar 0)"

# ------------------------------------------------------- visco_t opaque
defs=$(grep -l '^struct visco *{' src/*.c src/*.h 2>/dev/null | tr '\n' ' ')
[ "$defs" = "src/visco.c " ] && r=ok || r=FAIL
say $r "visco_t: struct visco defined in ${defs:-no file}(bar: visco.c alone; no other file can read ->w, ->z, ->uold)"

# ----------------------------------------------- commit hashes in doc/
for f in doc/*; do
    [ -f "$f" ] && [ "$f" != doc/history.md ] || continue
    grep -oE '\b[0-9a-f]{7,40}\b' "$f" | grep '[a-f]' | grep '[0-9]' | grep -vE '^[0-9]+e$' | sed "s|^|$f: |"
done >"$tmp/hashes"
nh=$(wc -l <"$tmp/hashes")
[ "$nh" -eq 0 ] && r=ok || r=FAIL
say $r "commit hashes in doc/ outside history.md: $nh"
sed 's/^/     /' "$tmp/hashes"

# ------------------------------------------- layering: the module table
# doc/architecture.md, "## The modules": | `module` | `file` `file` ... | what |
awk '/^## The modules/ { on = 1; next } /^## / { on = 0 }
     on && /^\| `/ { n++; split($0, col, "|"); s = col[3]
         while (match(s, /`[^`]*`/)) { print n, substr(s, RSTART + 1, RLENGTH - 2); s = substr(s, RSTART + RLENGTH) } }' \
    doc/architecture.md >"$tmp/layer"
bad=0
for f in src/*.c src/*.h; do
    b=${f#src/}
    k=$(awk -v b="$b" '$2 == b' "$tmp/layer" | wc -l)
    if [ "$k" -ne 1 ]; then
        echo "     $b: in $k rows of the module table (doc/architecture.md)"; bad=1
    fi
done
awk '{ print $2 }' "$tmp/layer" | while read -r b; do
    [ -f "src/$b" ] || echo "     $b: in the module table, not in src/"
done >"$tmp/ghost"
[ -s "$tmp/ghost" ] && { cat "$tmp/ghost"; bad=1; }
ninc=0
for f in src/*.c src/*.h; do
    b=${f#src/}
    for h in $(sed -n 's/^#include "\([^"]*\)".*/\1/p' "$f"); do
        ninc=$((ninc + 1))
        awk -v f="$b" -v h="$h" '$2 == f { rf = $1 } $2 == h { rh = $1 }
            END { if (rf && rh && rh > rf) { printf "     %s includes %s, a module below it\n", f, h; exit 1 } }' \
            "$tmp/layer" || bad=1
    done
done
nmod=$(awk '{ print $1 }' "$tmp/layer" | sort -u | wc -l)
if [ "$bad" -eq 0 ]; then
    say ok "layering: $ninc includes of the $nmod modules of doc/architecture.md's table, none from a module below"
else
    say FAIL "layering: $ninc includes of the $nmod modules of doc/architecture.md's table: the table or the includes are wrong (above)"
fi

exit $fail
