#!/bin/sh
# kernels.sh BUILD [BIN] -- the numerical checks again under other OpenBLAS
# kernels.  OpenBLAS picks its kernels per CPU, so the last bits of every
# BLAS call differ from machine to machine; no result and no test may
# depend on them.  OPENBLAS_CORETYPE forces a kernel set: Haswell (AVX2)
# and Prescott (SSE3) run on any x86-64 CPU, SkylakeX (AVX-512) only where
# the CPU has avx512f (elsewhere it would die of an illegal instruction, so
# it is named as SKIP).  Each kernel runs the parts in $parts through
# tests/run.sh, every one within the tolerance it states; before that, a
# tiny run's run.info must show that the kernel really was switched.
# RECIP_KERNELS="Haswell ..." overrides the list.
build=${1:-build/opt}
bin=${2:-bin/recip}
parts="test_fe test_peel test_units check_hertz check_hunter check_adhesion check_paths check_pulloff check_claims check_energy check_adapt check_accuracy check_steady regress"
kernels=${RECIP_KERNELS:-"Haswell Prescott SkylakeX"}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
printf '%-10s%10s%10s\n%-10s%10s\n%-10s%10s\n%-10s%10s%10s%10s\nEND\n' \
    MATERIAL 1.0 0.49 INDENTER 100.0 LOAD 0.012 MESH 2.0 0 100 >"$tmp/k.deck"
pass=0
fail=0
skip=0
for k in $kernels; do
    if [ "$k" = SkylakeX ] && ! grep -qw avx512f /proc/cpuinfo 2>/dev/null; then
        echo "SKIP kernel $k (this CPU has no AVX-512)"; skip=$((skip + 1)); continue
    fi
    if ! OPENBLAS_CORETYPE=$k "$bin" -q -o "$tmp/$k" "$tmp/k.deck" >/dev/null 2>&1 ||
       ! grep '^blas' "$tmp/$k/run.info" | grep -qi " $k "; then
        echo "FAIL kernel $k: OPENBLAS_CORETYPE=$k did not select it ($(grep '^blas' "$tmp/$k/run.info" 2>/dev/null))"
        fail=$((fail + 1)); continue
    fi
    echo "== kernel $k"
    OPENBLAS_CORETYPE=$k RECIP_PARTS="$parts" sh tests/run.sh "$build" "$bin" >"$tmp/$k.log" 2>&1
    rc=$?
    sed 's/^/   /' "$tmp/$k.log"
    set -- $(tail -n 1 "$tmp/$k.log")
    pass=$((pass + ${1:-0})); fail=$((fail + ${3:-0})); skip=$((skip + ${5:-0}))
    [ "$rc" -eq 0 ] || [ "${3:-0}" -gt 0 ] || fail=$((fail + 1))
done
echo "kernels: $pass passed, $fail failed, $skip skipped"
[ "$fail" -eq 0 ]
