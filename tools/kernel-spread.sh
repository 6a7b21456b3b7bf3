#!/bin/sh
# kernel-spread.sh [BIN] [DECK...] -- how far results move from one OpenBLAS
# kernel set to another.  Runs each deck (default: the default job, an
# adhesive approach and the regression decks) with one BLAS thread under
# each kernel of $RECIP_KERNELS (default Zen Haswell Prescott Sandybridge;
# SkylakeX only on AVX-512 CPUs) and prints, per deck and table, the
# largest relative difference of any number against the first kernel
# (solver counters aside: they count the path, not the answer), and the
# summary keys that moved most.  Used for doc/verification.md.
bin=${1:-bin/recip}
[ $# -gt 0 ] && shift
decks=${*:-"input/default.deck $(ls tests/regress/*.deck)"}
kernels=${RECIP_KERNELS:-"Zen Haswell Prescott Sandybridge"}
grep -qw avx512f /proc/cpuinfo 2>/dev/null && kernels="$kernels SkylakeX"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
counters='^(newton_iters|dense_lu|gmres_solves|gmres_iters|G_columns|G_cached|steps|step_cuts|cpu_s|wall_s) '
for d in $decks; do
    n=$(basename "$d" .deck)
    for k in $kernels; do
        OPENBLAS_NUM_THREADS=1 OPENBLAS_CORETYPE=$k "$bin" -q -o "$tmp/$n.$k" "$d" >/dev/null 2>&1 ||
            echo "$n: exit $? under $k"
    done
    first=${kernels%% *}
    for f in "$tmp/$n.$first"/*.dat; do
        t=$(basename "$f")
        for k in $kernels; do
            [ "$k" = "$first" ] && continue
            [ -f "$tmp/$n.$k/$t" ] || { echo "$n/$t: missing under $k"; continue; }
            # largest |a-b|/max(|a|,|b|) over the numbers of the table
            # (pairs below 1e-12 of the table's largest value are noise
            # of a zero and are left out), and where
            paste -d '\n' "$f" "$tmp/$n.$k/$t" | awk -v t="$t" -v k="$k" -v n="$n" -v cnt="$counters" '
                /^#/ { getline; next }
                { a = $0; getline b; if (a ~ cnt) next
                  na = split(a, x); nb = split(b, y)
                  if (na != nb) { shape = 1; next }
                  for (i = 1; i <= na; i++) if (x[i] ~ /^[-+.0-9]/) {
                      m = x[i] < 0 ? -x[i] : x[i]; if (m > big) big = m
                      d = x[i] - y[i]; d = d < 0 ? -d : d
                      s = y[i] < 0 ? -y[i] : y[i]; s = s > m ? s : m
                      rows++; v[rows] = d; sc[rows] = s; what[rows] = (t == "summary.dat" ? x[1] : "col " i)
                  } }
                END { w = 0; wh = ""
                      for (r = 1; r <= rows; r++) if (sc[r] > 1e-12 * big && v[r] / sc[r] > w) { w = v[r] / sc[r]; wh = what[r] }
                      printf "%-14s %-16s %-12s max rel diff %.1e (%s)%s\n", n, t, k, w, wh, shape ? " ROWS DIFFER IN SHAPE" : "" }'
        done
    done
done
