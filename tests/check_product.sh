#!/bin/sh
# check_product.sh BIN -- the window's products with G by FFT (SOLVER
# PRODUCT FFT, the default: G as Toeplitz plus low rank, doc/theory.md
# sec. 8) give the answer of dgemv on G itself (PRODUCT DENSE).
# Objective: on a short-range sliding scene (mu_T = 6.08, cutoff 4,
# h = eps/4: 2435 fine-zone nodes, windows of about 500 that the
# segments of 1218 hold), one cycle from steady sliding: W_hat, L0 and
# pmax of the two agree within 1e-8 (relative: the products are accurate
# to 1e-10 of max|G| |x|, Newton's tolerance EPSREL is 1e-8), and they
# are not identical bit for bit (identical would mean that no product
# went through the FFT, so this check tested nothing).  Each ok line
# prints the relative difference; about 6 s of CPU.
# And G compressed (PRODUCT COMPRESS, G never formed: gtoe's form built by
# banded solves): under RUNIN STEADY it keeps G dense, the FFT run's
# tables bit for bit; on the default job's scene (mu_T = 1, a run-in from
# the loaded start; 684 fine-zone nodes) its W_hat, L0 and pmax equal the
# FFT run's (G dense) within 1e-8, and its history differs in the last
# digits (else the form did not serve).  Not on the scene above with a
# run-in: its force ramp on the relaxed substrate at h = eps/4 is
# path-dependent (DENSE and FFT land 1e-3 apart in delta).
# And the window's HODLR factor (G compressed, windows of 1024 nodes or
# more; RECIP_HODLR_MIN=64 here, so that this scene's windows of a few
# hundred nodes take it): W_hat, L0 and pmax equal the FFT run's within
# 1e-8 (measured 0 to 2.3e-10), and its history differs from the
# compressed run's with the LU (else the HODLR factor did not serve).
. tests/lib.sh
export RECIP_GCACHE="$tmp/cache"
scene() {
    card MATERIAL 0.1 0.49
    card INDENTER 100.0
    card ADHESION 6.08 4.0
    card LOAD 0.012
    card SLIDING 1.25 40.0 1 0.25
    card RUNIN "" STEADY
    card MESH 0.25
    card SOLVER SURFACE "" "" "" "" "" "$1"
    echo END
}
# the default job's scene (doc/scenes.md), one cycle
scene1() {
    card MATERIAL 0.1 0.49
    card INDENTER 100.0
    card ADHESION 1.0
    card LOAD -0.0047
    card SLIDING 1.25 60.0 1
    card SOLVER SURFACE "" "" "" "" "" "$1"
    echo END
}
# close NAME1 NAME2 WHAT1 WHAT2: W_hat, L0 and pmax of two runs within 1e-8
close() {
    for k in W_hat L0_eps pmax_E0s; do
        a=$(key "$tmp/$1" $k); b=$(key "$tmp/$2" $k)
        r=$(awk -v a="$a" -v b="$b" 'BEGIN { d = a - b; if (d < 0) d = -d; s = b < 0 ? -b : b;
              print (d <= 1e-8 * s) ? "ok " d / s : "bad " d / s }')
        case "$r" in
            ok*) ok "$k $3 $a, $4 $b: relative difference ${r#ok } <= 1e-8" ;;
            *) fail "$k $3 $a, $4 $b: relative difference ${r#bad } > 1e-8" ;;
        esac
    done
}
scene FFT >"$tmp/fft.deck"
scene DENSE >"$tmp/dense.deck"
one fft
one dense
for r in fft dense; do
    [ "$(cat "$tmp/$r.rc")" = 0 ] || { echo "FAIL PRODUCT run $r: exit $(cat "$tmp/$r.rc"): $(head -c 300 "$tmp/$r.err")"; exit 1; }
done
close fft dense "by FFT" "by dgemv"
if cmp -s "$tmp/fft/cycles.dat" "$tmp/dense/cycles.dat"; then
    fail "cycles.dat identical bit for bit: no product went through the FFT"
else ok "cycles.dat differs in the last digits: the FFT served"; fi
scene COMPRESS >"$tmp/cst.deck"
scene1 FFT >"$tmp/ffull.deck"
scene1 COMPRESS >"$tmp/cfull.deck"
scene1 COMPRESS >"$tmp/hfull.deck"
one cst
one ffull
one cfull
(export RECIP_HODLR_MIN=64; one hfull)
for r in cst ffull cfull hfull; do
    [ "$(cat "$tmp/$r.rc")" = 0 ] || { echo "FAIL PRODUCT run $r: exit $(cat "$tmp/$r.rc"): $(head -c 300 "$tmp/$r.err")"; exit 1; }
done
same=1
for f in cycles.dat history.dat profile.dat; do
    grep -v '^#' "$tmp/fft/$f" >"$tmp/a"; grep -v '^#' "$tmp/cst/$f" >"$tmp/b"; cmp -s "$tmp/a" "$tmp/b" || same=0
done
[ $same = 1 ] && ok "PRODUCT COMPRESS under RUNIN STEADY: G dense, the FFT run's tables bit for bit" ||
    fail "PRODUCT COMPRESS under RUNIN STEADY: tables differ from the FFT run's (G should stay dense)"
close cfull ffull "with G compressed" "with G dense"
grep -v '^#' "$tmp/ffull/history.dat" >"$tmp/a"; grep -v '^#' "$tmp/cfull/history.dat" >"$tmp/b"
if cmp -s "$tmp/a" "$tmp/b"; then
    fail "G compressed: history.dat identical bit for bit: the form did not serve"
else ok "G compressed: $(key "$tmp/cfull" G_columns) banded solves for the form, history.dat differs in the last digits"; fi
close hfull ffull "with the HODLR factor" "with G dense"
grep -v '^#' "$tmp/hfull/history.dat" >"$tmp/b"
grep -v '^#' "$tmp/cfull/history.dat" >"$tmp/a"
if cmp -s "$tmp/a" "$tmp/b"; then
    fail "HODLR factor: history.dat identical bit for bit to the LU's: it did not serve"
else ok "HODLR factor: $(key "$tmp/hfull" dense_lu) factors, history.dat differs in the last digits from the LU's"; fi
exit $bad
