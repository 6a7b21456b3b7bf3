#!/bin/sh
# check_valgrind.sh BIN -- memcheck on small runs.
# Objective: valgrind's memcheck finds no invalid access, no use of an
# uninitialised value and no definitely or indirectly lost block
# (--error-exitcode=1 --leak-check=full
# --errors-for-leak-kinds=definite,indirect) in: a static non-adhesive LOAD,
# a short adhesive APPROACH (7 steps each way), a short adhesive SLIDING run
# (MESH 0.5, stroke 5 eps, one cycle) and a malformed deck (exit 2).
# Suppressions: tests/valgrind.supp, library frames only (it says why).
# Skips (exit 77, with the reason) when BIN is built with AddressSanitizer
# (make test SANITIZE=1: ASan and valgrind do not mix), and without
# valgrind (`make deps` installs it; under CI=true its absence fails).
# About 35 s of CPU (valgrind slows OpenBLAS's kernels down ~100x).
# Run on OpenBLAS's Haswell kernels (or Prescott without AVX2): valgrind
# cannot execute AVX-512 code.
. tests/lib.sh
if ! command -v valgrind >/dev/null 2>&1; then
    need "valgrind not installed (apt-get install valgrind)"
fi
if ldd "$bin" 2>/dev/null | grep -q libasan || nm "$bin" 2>/dev/null | grep -q __asan_init; then
    skip "$bin is built with AddressSanitizer; memcheck needs the plain build (bin/recip)"
fi
supp=$(dirname "$0")/valgrind.supp
# memcheck is about memory, not kernels, and valgrind cannot execute
# AVX-512 code: OpenBLAS's Haswell kernels (AVX2), or Prescott (SSE3) on a
# CPU without AVX2, whatever OPENBLAS_CORETYPE says outside (the kernels'
# numbers are make test-kernels' business)
if grep -qw avx2 /proc/cpuinfo 2>/dev/null; then OPENBLAS_CORETYPE=Haswell; else OPENBLAS_CORETYPE=Prescott; fi
export OPENBLAS_CORETYPE
# the large arrays from calloc, where memcheck watches them (big.h)
RECIP_TEST_CALLOC=1
export RECIP_TEST_CALLOC
echo "memcheck under OpenBLAS's $OPENBLAS_CORETYPE kernels"
vg() {   # vg NAME EXPECTED-STATUS: memcheck BIN on TMP/NAME.deck
    valgrind -q --error-exitcode=1 --leak-check=full --errors-for-leak-kinds=definite,indirect \
        --suppressions="$supp" --log-file="$tmp/$1.vg" \
        "$bin" -q -o "$tmp/$1" "$tmp/$1.deck" >"$tmp/$1.out" 2>"$tmp/$1.err"
    rc=$?
    if [ "$rc" -eq "$2" ] && [ ! -s "$tmp/$1.vg" ]; then
        echo "ok   $1: memcheck clean (exit $rc)"
    else
        echo "FAIL $1: exit $rc (expected $2; 1: memcheck errors)"
        sed 's/^/    /' "$tmp/$1.vg" | head -40
        head -5 "$tmp/$1.err" | sed 's/^/    /'
        bad=1
    fi
}
cat >"$tmp/load.deck" <<'D'
MATERIAL         1.0      0.49
INDENTER       100.0
LOAD           0.012
MESH             0.5     300.0     100.0
END
D
cat >"$tmp/approach.deck" <<'D'
MATERIAL         1.0      0.49
INDENTER       100.0
ADHESION         1.0
APPROACH         0.2      -1.5       1.0       0.5
MESH             0.5     200.0      50.0
END
D
cat >"$tmp/sliding.deck" <<'D'
MATERIAL         0.1      0.49
INDENTER       100.0
ADHESION         1.0       5.0
LOAD         -0.0047
SLIDING          1.0       5.0         1       0.5
RUNIN            5.0      FULL
MESH             0.5     300.0      60.0
END
D
cat >"$tmp/bad.deck" <<'D'
MATERIAL         2.0      0.49
INDENTR        100.0
LOAD           0.012
D
vg load 0
vg approach 0
vg sliding 0
vg bad 2
exit $bad
