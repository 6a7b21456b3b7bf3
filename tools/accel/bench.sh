#!/bin/sh
# bench.sh [DIR] -- issue 15, deliverable 1: cycles and CPU to W_hat on the
# Fig. 6a scene, accelerated (the default CYCLE card: ANDERSON, DEPTH 5,
# TOL 1E-4; WTOL 1e-3) and plain (CYCLE OFF)
# (NCYCLES = the first cycle within 0.1% of the periodic value), G computed
# in every run.  The periodic values (W_ref) are the converged accelerated
# ones, cross-checked by brute force (doc/theory.md sec. 7).  PLAIN1E4=1
# adds the 2226 plain cycles at V_hat = 1e4 (about 6 min).
dir=${1:-output/accel-bench}
bin=${RECIP:-bin/recip}
here=$(dirname "$0")
mkdir -p "$dir"
export OPENBLAS_NUM_THREADS=1 RECIP_GCACHE=off
ref() { case $1 in 1.0) echo 2.281847928e-03;; 100.0) echo 3.722225e-05;; 1000.0) echo 3.7218257e-06;; 10000.0) echo 3.7212875e-07;; esac; }
row() { # row LABEL RUNDIR V
    awk -v ref="$(ref "$3")" -v lab="$1" -v v="$3" '
      FILENAME ~ /cycles/ && !/^#/ { e = ($2 - ref) / ref; ae = e < 0 ? -e : e; if (!f && ae <= 1e-3) f = $1; n = $1; W = $2; B = $4 }
      FILENAME ~ /run.info/ && $1 == "cpu_s" { cpu = $2 }
      END { printf "%-12s V_hat %-7s cycles %5d  first within 0.1%% %5s  cpu_s %7.2f  W_hat %.9e  err %+.2e  balance %+.2e\n",
                   lab, v, n, f ? f : "-", cpu, W, (W - ref) / ref, B }' "$2/cycles.dat" "$2/run.info"
}
for v in 1.0 100.0 1000.0 10000.0; do
    "$here/mkdeck.py" "$dir/aa-$v.deck" $v 40 1e-3
    "$bin" -q -o "$dir/aa-$v" "$dir/aa-$v.deck" 2>/dev/null
    row accelerated "$dir/aa-$v" $v
done
plain="1.0:1 100.0:22 1000.0:222"
[ "${PLAIN1E4:-0}" = 1 ] && plain="$plain 10000.0:2226"
for p in $plain; do
    v=${p%%:*}; n=${p#*:}
    "$here/mkdeck.py" "$dir/plain-$v.deck" $v $n 1e-12 OFF
    "$bin" -q -o "$dir/plain-$v" "$dir/plain-$v.deck" 2>/dev/null
    row plain "$dir/plain-$v" $v
done
