#!/bin/sh
# check_repro.sh BIN -- reproducibility of a run, and its run.info.
# Objective: a short adhesive sliding deck (the sliding scene of
# check_paths.sh, SURFACE path, one cycle) run twice with
# OPENBLAS_NUM_THREADS=1 gives byte-identical tables (every file of the
# output folder but run.info; the "# recip VERSION" header lines would be
# set aside if they differed, but one binary writes one version), and run
# with OPENBLAS_NUM_THREADS=2 tables that agree to one unit in the last
# printed digit (%16.9e: 10 digits, a unit at most 1e-9 relative) of the
# value or of its column's largest (numdiff -r 1.1e-9, and -a 1.1e-9 times
# that largest |value| per column; summary.dat and deck.echo, whose
# columns mix quantities, -r 1.1e-9 -a 1e-300; # lines aside): two
# threads round the BLAS sums otherwise, and a value near a rounding
# boundary flips its last digit, a small one by more (a uy of 5e-4 moved
# by 1e-12 is 2e-9 of itself, 1e-12 of its column's largest |uy|).  These
# runs do not use the
# compliance cache (RECIP_GCACHE=off), whose state the summary's counters
# G_columns and G_cached report; two more runs with a cache of their own
# (the first fills it, the second reads it) give the same bytes but for
# those two counters.  Each folder's run.info names the version
# (= BIN --version), the BLAS, the BLAS threads (1 and 2 with OpenBLAS),
# the host, the date and, added at the end, cpu_s, wall_s and exit 0.
# The solver's counters (dense_lu, gmres_*) of the 2-thread run are not
# compared.
# A CHECK MESH companion's deck.echo, run again, gives its h_eps and W_hat
# to every digit (the element size echoed to 8 digits makes the mesh it
# came from).  About 4 s.
. tests/lib.sh
{ echo 'TITLE     reproducibility: a short adhesive sliding run'; short_sliding; echo END; } >"$tmp/sl.deck"
for run in a:1:off b:1:off c:2:off d:1:$tmp/gcache e:1:$tmp/gcache; do
    out=${run%%:*}; nt=${run#*:}; gc=${nt#*:}; nt=${nt%%:*}
    OPENBLAS_NUM_THREADS=$nt RECIP_GCACHE=$gc "$bin" -q -o "$tmp/$out" "$tmp/sl.deck" 2>"$tmp/$out.err" ||
        { fail "run $out (OPENBLAS_NUM_THREADS=$nt RECIP_GCACHE=$gc) exits $?: $(head -3 "$tmp/$out.err")"; exit 1; }
done
files=$(cd "$tmp/a" && ls | grep -v '^run\.info$')
[ -n "$files" ] || { fail "no tables in the output folder"; exit 1; }
# numdiff's per-column absolute tolerances for table FILE: a unit of the
# last digit (1.1e-9) of each column's largest |value|
colabs() {
    awk '!/^#/ { for (i = 1; i <= NF; i++) { v = $i + 0; if (v < 0) v = -v; if (v > m[i]) m[i] = v }
                 if (NF > n) n = NF }
         END { for (i = 1; i <= n; i++) printf " -a %.3e:%d", (m[i] > 0 ? 1.1e-9 * m[i] : 1e-300), i }' "$1"
}
# the header's version line is the only thing allowed to differ
nover() { sed 's/^# recip [^ ]* /# recip VERSION /' "$1"; }
for f in $files; do
    if cmp -s "$tmp/a/$f" "$tmp/b/$f"; then
        ok "$f: byte-identical on two runs with OPENBLAS_NUM_THREADS=1"
    elif nover "$tmp/a/$f" >"$tmp/x" && nover "$tmp/b/$f" >"$tmp/y" && cmp -s "$tmp/x" "$tmp/y"; then
        ok "$f: identical on two runs with OPENBLAS_NUM_THREADS=1 (but the header's version)"
    else
        fail "$f differs between two runs with OPENBLAS_NUM_THREADS=1:"
        diff "$tmp/a/$f" "$tmp/b/$f" | head -6 | sed 's/^/    /'
    fi
    # the solver's counters may differ: two threads round the dgemv sums
    # otherwise, and a GMRES test can flip by an iteration (every table
    # value staying within a unit of its last printed digit)
    grep -Ev '^(#|dense_lu|gmres_solves|gmres_iters) ' "$tmp/a/$f" | grep -v '^#' >"$tmp/x"
    grep -Ev '^(#|dense_lu|gmres_solves|gmres_iters) ' "$tmp/c/$f" 2>/dev/null | grep -v '^#' >"$tmp/y"
    case $f in
        summary.dat|deck.echo) abs="-a 1e-300" ;;
        *) abs=$(colabs "$tmp/x") ;;
    esac
    # shellcheck disable=SC2086
    if [ ! -f "$tmp/c/$f" ]; then
        fail "$f: missing with OPENBLAS_NUM_THREADS=2"
    elif numdiff -q -r 1.1e-9 $abs "$tmp/x" "$tmp/y" >/dev/null 2>&1; then
        if cmp -s "$tmp/a/$f" "$tmp/c/$f"; then how="byte-identical"; else how="within a unit of the last digit"; fi
        ok "$f: OPENBLAS_NUM_THREADS=2 agrees with 1 ($how)"
    else
        fail "$f: OPENBLAS_NUM_THREADS=2 differs from 1 by more than a unit of the last digit (1.1e-9 of the value or of its column's largest):"
        numdiff -S -r 1.1e-9 $abs "$tmp/x" "$tmp/y" 2>&1 | tail -4 | sed 's/^/    /'
    fi
done

# with the compliance cache: filled (d), then read (e)
cache='^(G_columns|G_cached) '
for out in d e; do
    same=1
    for f in $files; do
        if [ "$f" = summary.dat ]; then
            grep -Ev "$cache" "$tmp/a/$f" >"$tmp/x"; grep -Ev "$cache" "$tmp/$out/$f" >"$tmp/y" 2>/dev/null
        else
            cp "$tmp/a/$f" "$tmp/x"; cp "$tmp/$out/$f" "$tmp/y" 2>/dev/null || : >"$tmp/y"
        fi
        cmp -s "$tmp/x" "$tmp/y" || { same=0; fail "$f with the cache ($out) differs from without:"; diff "$tmp/x" "$tmp/y" | head -4 | sed 's/^/    /'; }
    done
    [ $same = 1 ] && ok "run $out with the cache $( [ $out = d ] && echo filling || echo reading ) it: the same tables, byte for byte (but G_columns, G_cached)"
done
c1=$(sed -n 's/^G_cached  *//p' "$tmp/e/summary.dat")
[ -z "$c1" ] || [ "$c1" -gt 0 ] && ok "run e read ${c1:-(no G_cached key)} columns from the cache" \
    || fail "run e read no column from the cache (G_cached $c1)"

# run.info: key value lines
ver=$("$bin" --version | sed 's/^recip //')
for run in a:1 c:2; do
    out=${run%:*}; nt=${run#*:}; ri=$tmp/$out/run.info
    [ -f "$ri" ] || { fail "no run.info in the output folder"; continue; }
    key() { sed -n "s/^$1  *//p" "$ri"; }
    why=""
    [ "$(key version)" = "$ver" ] || why="$why version '$(key version)' (expected '$ver')"
    blas=$(key blas); thr=$(key blas_threads)
    [ -n "$blas" ] || why="$why no blas"
    case $blas in
        # OpenBLAS caps its threads at the CPUs this process may run on
        # (taskset, a cgroup): nproc of them
        OpenBLAS*) want=$nt; [ "$(nproc)" -lt "$nt" ] && want=$(nproc)
                   [ "$thr" = "$want" ] || why="$why blas_threads '$thr' (expected $want: $nt asked, $(nproc) CPUs)" ;;
        *) [ -n "$thr" ] || why="$why no blas_threads" ;;
    esac
    [ -n "$(key host)" ] || why="$why no host"
    key date | grep -Eq '^[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9:]{8}Z$' || why="$why date '$(key date)'"
    # the run's cost, added at its end: positive seconds, exit status 0
    awk -v c="$(key cpu_s)" -v w="$(key wall_s)" 'BEGIN { exit !(c + 0 > 0 && w + 0 > 0) }' \
        || why="$why cpu_s '$(key cpu_s)' wall_s '$(key wall_s)' (expected > 0)"
    [ "$(key exit)" = 0 ] || why="$why exit '$(key exit)' (expected 0)"
    if [ -z "$why" ]; then ok "run.info (OPENBLAS_NUM_THREADS=$nt): version $ver, blas '$blas', $thr thread(s), host $(key host), $(key date), $(key cpu_s) s CPU"
    else fail "run.info (OPENBLAS_NUM_THREADS=$nt):$why"; fi
done

# A folder's deck.echo runs it again: the CHECK MESH companion's, whose
# element size (twice h = 200/674 eps, 0.593471810089) is echoed to 8
# digits, .59347181, a hair below it (the fine zone's count 337.00000005
# must stay 337 elements)
{ echo 'TITLE     reproducibility: the companion from its deck.echo'; short_sliding | grep -v '^MESH'
  card CYCLE ANDERSON 5 1E-3 "" "" MESH; card MESH 0.2970 300 60 "" 100; echo END; } >"$tmp/cm.deck"
sv() { awk -v k="$1" '$1 == k { print $2 }' "$2/summary.dat" 2>/dev/null; }
RECIP_GCACHE=off "$bin" -q -o "$tmp/cm" "$tmp/cm.deck" 2>"$tmp/cm.err" &&
    RECIP_GCACHE=off "$bin" -q -o "$tmp/cm2" "$tmp/cm/check-mesh/deck.echo" 2>>"$tmp/cm.err" ||
    fail "the CHECK MESH run or its companion's echo: $(head -3 "$tmp/cm.err")"
h1=$(sv h_eps "$tmp/cm/check-mesh"); h2=$(sv h_eps "$tmp/cm2")
w1=$(sv W_hat "$tmp/cm/check-mesh"); w2=$(sv W_hat "$tmp/cm2")
if [ -n "$h1" ] && [ "$h1" = "$h2" ] && [ "$w1" = "$w2" ] &&
   grep -q '^MESH  *\.59347181 ' "$tmp/cm/check-mesh/deck.echo"; then
    ok "check-mesh/deck.echo (MESH .59347181) runs the companion again: h_eps $h2, W_hat $w2, as it was"
else fail "check-mesh/deck.echo run again: h_eps $h2, W_hat $w2; the companion's h_eps $h1, W_hat $w1"; fi
exit $bad
