#!/bin/sh
# check_gcache.sh BIN -- the columns of G are computed once per mesh and
# reused by later runs on the same mesh (the tasks of a sweep).
# The runs here make no error estimate (ACCURACY ESTIMATE OFF): its
# companions' meshes would have cache files of their own.  The run-in's
# travel is given, so that the track, and the load's position on it, is
# the same at every speed of the sweep below.
# Objective: a second run loads every column from the cache and computes
# none, with tables identical bit for bit; two runs writing the cache at
# once both finish and leave a valid file; a damaged cache file is ignored
# (the columns are computed again, the answer unchanged); another mesh
# gets its own file.
# A cache that cannot be written (RECIP_GCACHE under a file, a folder where
# the cache file goes) costs time, not the run: exit 0, the same tables,
# one warning naming the path and the reason (once for all the tasks of a
# sweep), no partial file left.
# And tools/gstruct.c reads the G a run left: symmetric, Toeplitz plus a
# remainder of low rank on a block, its FFT product agreeing.
# The loaded start of a sliding run (the force ramp on the relaxed
# substrate) is kept beside G (L-<key>.bin) and read by the runs after it
# that load the same way: the second run above reads it (all its tables
# and its summary identical but for G_columns and G_cached); the tasks of
# a sweep over V_HAT read it too (no new L file), and the second's tables
# equal those of a run without the cache; a damaged file is ignored.
# What the caches save in time is doc/batch.md's and doc/performance.md's
# to say; nothing here depends on the machine's speed.
. tests/lib.sh
export RECIP_GCACHE="$tmp/cache"
deck="$tmp/d.deck"
cat >"$deck" <<'DECK'
MATERIAL         0.1      0.49
INDENTER       100.0
ADHESION         1.0       5.0
LOAD         -0.0047
SLIDING          1.0      10.0         1       0.5
RUNIN           40.0
MESH             0.5     250.0      80.0
ACCURACY        0.01 QUADRATIC         0       OFF
END
DECK
key() { awk -v k="$1" '$1 == k { print $2 }' "$2/summary.dat"; }
same() { for t in history.dat cycles.dat profile.dat; do
             cmp -s "$1/$t" "$2/$t" || grep -v '^#' "$1/$t" | cmp -s - "$tmp/x.$t" 2>/dev/null || {
                 grep -v '^#' "$1/$t" >"$tmp/a"; grep -v '^#' "$2/$t" >"$tmp/b"
                 cmp -s "$tmp/a" "$tmp/b" || return 1; }
         done; }
"$bin" -q -o "$tmp/r1" "$deck" || { echo "FAIL first run"; exit 1; }
"$bin" -q -o "$tmp/r2" "$deck" || { echo "FAIL second run"; exit 1; }
c1=$(key G_columns "$tmp/r1"); l2=$(key G_cached "$tmp/r2"); c2=$(key G_columns "$tmp/r2")
if [ "$c1" -gt 0 ] && [ "$l2" = "$c1" ] && [ "$c2" = 0 ]; then
    echo "ok   second run: $l2 columns from the cache, 0 computed (first run computed $c1)"
else echo "FAIL cache reuse: first computed $c1, second loaded $l2 and computed $c2"; bad=1; fi
same "$tmp/r1" "$tmp/r2" && echo "ok   tables identical with and without the cache" || { echo "FAIL tables differ"; bad=1; }
# G's structure (tools/gstruct.c, doc/performance.md): symmetric, its
# middle column even, and on a block a Toeplitz matrix plus a remainder of
# low rank.  On this mesh (435 fine-zone nodes, the middle 217), as
# tools/gstruct.c prints them: the asymmetry G - G^T within 1e-12, the
# middle column's g(k) - g(-k) within 1e-10, the remainder's first
# singular value s[0] above 1e-3 and its ninth s[8] below 1e-7 (of G's
# largest entry), and the FFT product equal to G x less the remainder's
# part to 1e-10; the ok line prints the values.
# (built by the Makefile into the build folder: make test, make check
# T=check_gcache; RECIP_BUILD from tests/run.sh, else build/opt)
gstruct=${RECIP_BUILD:-build/opt}/gstruct
if [ -x "$gstruct" ]; then
    OPENBLAS_NUM_THREADS=1 "$gstruct" "$(ls "$RECIP_GCACHE"/G-*.bin | head -1)" >"$tmp/gs.out" 2>&1
    r=$(awk '/G - G\^T/ { a = $NF } /g\(k\) - g\(-k\)/ { b = $NF } $1 == "s[0]" { s0 = $2 }
             $1 == "s[8]" { s8 = $2 } /by an FFT/ { d = $NF; sub(/\)$/, "", d) }
             END { ok = a != "" && b != "" && s8 != "" && d != "" && a + 0 <= 1e-12 && b + 0 <= 1e-10 &&
                        s0 + 0 > 1e-3 && s8 + 0 <= 1e-7 && d + 0 <= 1e-10
                   printf "%s asymmetry %s, mirror %s, s[0] %s, s[8] %s, FFT %s", ok ? "ok" : "bad", a, b, s0, s8, d }' \
         "$tmp/gs.out")
    case "$r" in
        ok*) ok "G is symmetric, Toeplitz plus low rank on a block (tools/gstruct.c):${r#ok}" ;;
        *) fail "tools/gstruct.c on this mesh's G:${r#bad}; $(head -c 300 "$tmp/gs.out")" ;;
    esac
else fail "no $gstruct (make $gstruct builds it from tools/gstruct.c)"; fi
sums() { grep -v -e '^G_columns' -e '^G_cached' -e '^#' "$1/summary.dat"; }
if [ "$(ls "$RECIP_GCACHE" | grep -c '^L-')" = 1 ] && sums "$tmp/r1" >"$tmp/s1" && sums "$tmp/r2" >"$tmp/s2" &&
   cmp -s "$tmp/s1" "$tmp/s2"; then
    ok "the loaded start: one L file; the second run read it, summary identical but for G_columns and G_cached ($(wc -l <"$tmp/s1") keys)"
else fail "the loaded start: $(ls "$RECIP_GCACHE" | grep -c '^L-') L files; summaries: $(diff "$tmp/s1" "$tmp/s2" | head -4)"; fi
{ grep -v '^END' "$deck"; echo 'SWEEP     V_HAT     LIST             0.5       2.0'; echo END; } >"$tmp/v.deck"
n0=$(ls "$RECIP_GCACHE" | grep -c '^L-')
"$bin" -q -o "$tmp/v" "$tmp/v.deck" 2>"$tmp/v.err"; rc=$?
n1=$(ls "$RECIP_GCACHE" | grep -c '^L-')
sed 's/^SWEEP.*/SLIDING          2.0      10.0         1       0.5/; /^SLIDING          1.0/d' "$tmp/v.deck" >"$tmp/v2.deck"
RECIP_GCACHE=off "$bin" -q -o "$tmp/v2" "$tmp/v2.deck"; rc2=$?
if [ $rc = 0 ] && [ $rc2 = 0 ] && [ "$n0" = 1 ] && [ "$n1" = 1 ] && same "$tmp/v/task-0001" "$tmp/v2"; then
    ok "a sweep over V_HAT: its two tasks read the loaded start the run at V_hat 1 left (still one L file), the second's tables as without the cache"
else fail "a sweep over V_HAT: exits $rc $rc2, L files $n0 then $n1, tables $(same "$tmp/v/task-0001" "$tmp/v2" && echo same || echo differ)"; fi
f=$(ls "$RECIP_GCACHE"/L-*.bin | head -1)
head -c 3000 "$f" >"$tmp/cut" && mv "$tmp/cut" "$f"
for l in "$RECIP_GCACHE"/L-*.bin; do [ "$l" = "$f" ] || rm "$l"; done
"$bin" -q -o "$tmp/l1" "$deck" 2>"$tmp/l1.err"; rc=$?
sz=$(wc -c <"$f")
[ $rc = 0 ] && same "$tmp/r1" "$tmp/l1" && ! grep -q 'loaded start' "$tmp/l1.err" && [ "$sz" -gt 3000 ] &&
    ok "a damaged loaded start ignored: loaded again (the file whole again, $sz bytes), same tables" ||
    fail "a damaged loaded start: exit $rc, file $sz bytes, $(grep 'loaded start' "$tmp/l1.err")"
# concurrent writers
rm -rf "$RECIP_GCACHE"
"$bin" -q -o "$tmp/p1" "$deck" & a=$!
"$bin" -q -o "$tmp/p2" "$deck" & b=$!
wait $a; ra=$?; wait $b; rb=$?
"$bin" -q -o "$tmp/p3" "$deck"; rc=$?
if [ $ra -eq 0 ] && [ $rb -eq 0 ] && [ $rc -eq 0 ] && [ "$(key G_cached "$tmp/p3")" = "$c1" ] && same "$tmp/r1" "$tmp/p3"; then
    echo "ok   two concurrent writers: both finished, the cache they left serves a third run"
else echo "FAIL concurrent writers: $ra $rb $rc cached $(key G_cached "$tmp/p3")"; bad=1; fi
# a damaged file
f=$(ls "$RECIP_GCACHE"/G-*.bin)
head -c 5000 "$f" >"$tmp/cut" && mv "$tmp/cut" "$f"
"$bin" -q -o "$tmp/d1" "$deck" || { echo "FAIL run with a damaged cache"; bad=1; }
if [ "$(key G_cached "$tmp/d1")" = 0 ] && same "$tmp/r1" "$tmp/d1"; then
    echo "ok   damaged cache file ignored, columns computed again, same tables"
else echo "FAIL damaged cache: cached $(key G_cached "$tmp/d1")"; bad=1; fi
# another mesh, another file
sed 's/^MESH             0.5/MESH            0.45/' "$deck" >"$tmp/e.deck"
"$bin" -q -o "$tmp/e1" "$tmp/e.deck"
n=$(ls "$RECIP_GCACHE" | grep -c '^G-')
[ "$n" = 2 ] && [ "$(key G_cached "$tmp/e1")" = 0 ] && echo "ok   another mesh: its own cache file ($n files)" \
    || { echo "FAIL another mesh: $n files, cached $(key G_cached "$tmp/e1")"; bad=1; }
# a cache that cannot be written
: >"$tmp/afile"
RECIP_GCACHE="$tmp/afile/cache" "$bin" -q -o "$tmp/u1" "$deck" 2>"$tmp/u1.err"; rc=$?
if [ $rc -eq 0 ] && same "$tmp/r1" "$tmp/u1" && [ "$(grep -c 'warning: .*cannot write the cache of G' "$tmp/u1.err")" = 1 ] &&
   grep -Fq "$tmp/afile/cache: Not a directory" "$tmp/u1.err"; then
    ok "RECIP_GCACHE under a file: exit 0, same tables, one warning: $(grep 'cache of G' "$tmp/u1.err" | cut -c 1-120)"
else fail "RECIP_GCACHE under a file: exit $rc: $(cat "$tmp/u1.err")"; fi
RECIP_GCACHE="$tmp/c2" "$bin" -q -o "$tmp/u2" "$deck" 2>/dev/null
f=$(basename "$(ls "$tmp"/c2/G-*.bin)") && rm "$tmp/c2/$f" && mkdir "$tmp/c2/$f"
RECIP_GCACHE="$tmp/c2" "$bin" -q -o "$tmp/u2" "$deck" 2>"$tmp/u2.err"; rc=$?
left=$(ls -A "$tmp/c2" | grep -v "^$f\$" | grep -v '^L-.*\.bin$')
if [ $rc -eq 0 ] && same "$tmp/r1" "$tmp/u2" && grep -Fq "$tmp/c2/$f: Is a directory" "$tmp/u2.err" && [ -z "$left" ]; then
    ok "a folder where the cache file goes: exit 0, same tables, warned, no partial file"
else fail "a folder where the cache file goes: exit $rc, left '$left': $(cat "$tmp/u2.err")"; fi
printf '%s\n' 'MATERIAL         1.0      0.49' 'INDENTER       100.0' 'LOAD           0.012' \
    'SWEEP     FN_HAT    LIST           0.004     0.008     0.012' \
    'ACCURACY        0.01 QUADRATIC         0       OFF' END >"$tmp/sw.deck"
RECIP_GCACHE="$tmp/afile/cache" "$bin" -q -o "$tmp/u3" "$tmp/sw.deck" 2>"$tmp/u3.err"; rc=$?
n=$(grep -c 'warning: .*cannot write the cache of G' "$tmp/u3.err")
[ $rc -eq 0 ] && [ "$n" = 1 ] && ok "a sweep of 3 tasks, cache unwritable: exit 0, warned once" \
    || fail "a sweep of 3 tasks, cache unwritable: exit $rc, $n warnings"
# The compressed G (SOLVER PRODUCT COMPRESS: gtoe's form built by banded
# solves, never G itself): the cache holds the form (Gc-KEY.bin, smaller
# than the columns' file), a second run reads it and solves nothing, with
# the same tables; a damaged form is ignored (built again, same tables);
# and the form's tables equal the dense G's to 1e-8 of each column's
# largest value (doc/performance.md).  Measured when written on this mesh
# (435 nodes): 731 solves, a file of 0.96 MB against 1.5 MB, the tables
# equal to their printed digits.
export RECIP_GCACHE="$tmp/cc"
sed 's/^END/SOLVER       SURFACE     1E-10      1E-8        50         8    0.0001  COMPRESS\nEND/' "$deck" >"$tmp/c.deck"
"$bin" -q -o "$tmp/c1" "$tmp/c.deck" 2>/dev/null && "$bin" -q -o "$tmp/c2r" "$tmp/c.deck" 2>/dev/null ||
    fail "the compressed G's runs failed"
gc=$(ls "$RECIP_GCACHE" | grep -c '^Gc-'); g1=$(key G_columns "$tmp/c1"); l2=$(key G_cached "$tmp/c2r"); g2=$(key G_columns "$tmp/c2r")
csz=$(wc -c <"$(ls "$RECIP_GCACHE"/Gc-*.bin | head -1)")
if [ "$gc" = 1 ] && [ "$g1" -gt 0 ] && [ "$l2" = "$g1" ] && [ "$g2" = 0 ] && same "$tmp/c1" "$tmp/c2r"; then
    ok "compressed G: one Gc file ($csz bytes), $g1 banded solves, the second run read it and solved none, same tables"
else fail "compressed G's cache: $gc Gc files, first solved $g1, second read $l2 and solved $g2"; fi
f=$(ls "$RECIP_GCACHE"/Gc-*.bin | head -1)
head -c 20000 "$f" >"$tmp/cut" && mv "$tmp/cut" "$f"
"$bin" -q -o "$tmp/c3" "$tmp/c.deck" 2>/dev/null && [ "$(key G_cached "$tmp/c3")" = 0 ] && same "$tmp/c1" "$tmp/c3" &&
    ok "a damaged compressed form ignored: built again, same tables" ||
    fail "a damaged compressed form: cached $(key G_cached "$tmp/c3")"
rd=$(for t in history.dat cycles.dat; do
         awk 'FNR == NR { if ($1 !~ /^#/) for (i = 1; i <= NF; i++) { a[FNR, i] = $i; if ($i + 0 > m[i] || -$i > m[i]) m[i] = $i < 0 ? -$i : $i }; next }
              $1 !~ /^#/ { for (i = 1; i <= NF; i++) if (m[i] > 0) { n++; d = ($i - a[FNR, i]) / m[i]; d = d < 0 ? -d : d; if (d > w) w = d } }
              END { printf "%.3g\n", (n > 0 ? w + 0 : 1) }' "$tmp/r1/$t" "$tmp/c1/$t"
     done | sort -g | tail -1)
rs=$(awk 'FNR == NR { v[$1] = $2; next }
          $1 ~ /^(W_hat|W_hat_bulk|L_eps|L0_eps|delta_eps|Fn_hat|pmax_E0s|Ft_hat_steady)$/ {
              d = ($2 - v[$1]) / (v[$1] < 0 ? -v[$1] : v[$1]); d = d < 0 ? -d : d; if (d > w) w = d; n++ }
          END { printf "%.3g\n", (n >= 6 ? w + 0 : 1) }' "$tmp/r1/summary.dat" "$tmp/c1/summary.dat")
awk -v r="$rd" -v s="$rs" 'BEGIN { exit !(r <= 1e-8 && s <= 1e-8) }' &&
    ok "compressed G against dense: tables within $rd of each column's largest value, the summary's results within $rs (at most 1e-8)" ||
    fail "compressed G against dense: tables differ by $rd of a column's largest value, the summary by $rs (more than 1e-8)"
exit $bad
