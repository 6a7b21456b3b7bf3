#!/bin/sh
# bench.sh [SCENES] -- the speed/accuracy benchmark (make bench).
#
# For each scene and each knob (element size, travel per step, LJ cutoff,
# mesh grading, depth, Newton tolerance, solver path) one run; its CPU
# time (user+sys, robust to a shared machine) and the relative error of
# W_hat, L0 and the peak pressure against the scene's fine reference.
# Writes output/bench/bench.dat (one row per run) and output/bench/pareto.png
# (error of W_hat against CPU time), and prints the table.
#   SCENES: 5a (the Fig. 5a scene, mu_T = 1) and/or 6 (mu_T = 6.08); both by default;
#   x: the extremes of G's storage (doc/performance.md, "G compressed"): the
#   mu_T = 10 sliding scene with G dense (PRODUCT FFT) and compressed (AUTO),
#   a stroke of 4000 eps at mu_T = 6.08 (one cycle), mu_T = 20 static and
#   sliding at V_hat 1.25 on the automatic mesh, and the setup of the
#   compressed G at five fine-zone sizes (tools/gsetup.c); CPU and peak
#   memory into output/bench/extremes.dat (long: about 1.5 hours on one core)
#   BENCH_REUSE=1: keep the runs already in output/bench whose deck is the
#   same (only the table and the plot are made again)
set -u
bin=${BIN:-bin/recip}
out=output/bench
scenes=${*:-5a 6 x}
mkdir -p "$out"
# every run pays for its own columns of G (no cache across runs): the
# cost of a single run; a sweep sharing a mesh pays them once
RECIP_GCACHE=off; export RECIP_GCACHE
tab="$out/bench.dat"
: >"$tab.tmp"

# The knob tables of doc/performance.md are measured with the history's
# linear interpolant and without the error estimate's runs: each knob's own
# effect and cost.
bench_accuracy() {
    printf '%-10s%10s%10s%10s%10s\n' ACCURACY 1E-2 LINEAR '' OFF
}

# deck NAME H DSTEP CUTOFF GROWTH DEPTH EPSREL PATH [ETA]: the scene with
# these knobs (H 0: the automatic size; DSTEP 0: one element)
deck5a() {
    printf 'TITLE     bench %s\n' "$1"
    printf 'MATERIAL         0.1      0.49\nINDENTER       100.0\n'
    printf 'ADHESION         1.0%10s\n' "$4"
    printf 'LOAD         -0.0047\n'
    printf 'SLIDING         1.25      60.0         5%10s\n' "$3"
    printf 'MESH      %10s         0%10s%10s\n' "$2" "$6" "$5"
    printf 'SOLVER    %10s     1e-12%10s%10s%10s%10s\n' "$8" "$7" '' '' "${9:-}"
    bench_accuracy
    printf 'END\n'
}
deck6() {
    printf 'TITLE     bench %s\n' "$1"
    printf 'MATERIAL         0.1      0.49\nINDENTER       100.0\n'
    printf 'ADHESION        6.08%10s\n' "$4"
    printf 'LOAD           0.012\n'
    printf 'SLIDING         1.25     120.0         2%10s\n' "$3"
    # H 0: half the static cohesive zone, the size the table was measured on
    printf 'MESH      %10s         0%10s%10s\n' "$([ "$2" = 0 ] && echo 0.1233 || echo "$2")" "$6" "$5"
    printf 'SOLVER    %10s     1e-12%10s%10s%10s%10s\n' "$8" "$7" '' '' "${9:-}"
    bench_accuracy
    printf 'END\n'
}

# run SCENE KNOB VALUE H DSTEP CUTOFF GROWTH DEPTH EPSREL PATH [ETA]
run() {
    sc=$1; knob=$2; val=$3; shift 3
    name="$sc-$knob-$val"
    "deck$sc" "$name" "$@" >"$out/$name.deck.new"
    if [ "${BENCH_REUSE:-0}" = 1 ] && cmp -s "$out/$name.deck.new" "$out/$name.deck" &&
       [ -f "$out/$name/summary.dat" ] && [ -s "$out/$name.time" ]; then
        rm -f "$out/$name.deck.new"          # BENCH_REUSE=1: that run is there
    else
        mv "$out/$name.deck.new" "$out/$name.deck"
        /usr/bin/time -f '%U %S' -o "$out/$name.time" "$bin" -q -o "$out/$name" "$out/$name.deck" \
            2>"$out/$name.err" || { echo "bench: $name failed: $(tail -1 "$out/$name.err")" >&2; return; }
    fi
    cpu=$(awk '{print $1 + $2}' "$out/$name.time")
    awk -v sc="$sc" -v knob="$knob" -v val="$val" -v cpu="$cpu" '
        $1 == "W_hat" { w = $2 } $1 == "L0_eps" { l = $2 } $1 == "pmax_E0s" { p = $2 }
        $1 == "steps" { n = $2 } $1 == "unknowns" { u = $2 } $1 == "h_eps" { h = $2 }
        END { printf "%-3s %-8s %-8s %10.3f %16.9e %16.9e %16.9e %7d %8d %8.5f\n", sc, knob, val, cpu, w, l, p, n, u, h }' \
        "$out/$name/summary.dat" >>"$tab.tmp"
}

# extreme NAME DECKTEXT: one run of the x scene, a row of extremes.dat
# (name, CPU s, peak MiB, fine-zone nodes, W_hat, L0, pmax, the G storage)
extreme() {
    printf '%s' "$2" >"$out/x-$1.deck"
    if ! { [ "${BENCH_REUSE:-0}" = 1 ] && [ -s "$out/x-$1.time" ] && [ -f "$out/x-$1/summary.dat" ]; }; then
        /usr/bin/time -f '%U %S %M' -o "$out/x-$1.time" "$bin" -q -o "$out/x-$1" "$out/x-$1.deck" \
            2>"$out/x-$1.err" || { echo "bench: x-$1 failed: $(tail -1 "$out/x-$1.err")" >&2; return; }
    fi
    g=$("$bin" --echo "$out/x-$1.deck" | awk '/^\$   SOLVER    G / { print $4 }')
    awk -v name="$1" -v g="$g" 'NR == 1 { cpu = $1 + $2; mem = $3 / 1024; next }
        $1 == "W_hat" { w = $2 } $1 == "L0_eps" { l = $2 } $1 == "pmax_E0s" { p = $2 } $1 == "unknowns" { u = $2 }
        END { printf "%-12s %10.1f %9.0f %9d %16.9e %16.9e %16.9e %s\n", name, cpu, mem, u, w, l, p, g }' \
        "$out/x-$1.time" "$out/x-$1/summary.dat" >>"$out/extremes.dat"
}

# the x scene: the extremes' decks (R 100, E0/Einf 0.1, nu 0.49, no error
# estimate, the rest default)
extremes() {
    P='SOLVER       SURFACE     1E-10      1E-8        50         8    0.0001       FFT'
    base='MATERIAL         0.1      0.49\nINDENTER       100.0\n'
    # elements of half the static cohesive zone, the mu_T 10 deck's run-in
    # 4 a: the fine zones doc/performance.md's extremes were measured on
    base="${base}ACCURACY        1E-2                           OFF\n"
    m10="${base}ADHESION        10.0       4.0\nLOAD            0.02\nSLIDING         1.25      60.0        10\nMESH          0.0585\nRUNIN          284.0\n"
    s4k="${base}ADHESION        6.08       4.0\nLOAD           0.012\nSLIDING         1.25    4000.0         1\nMESH           0.123\n"
    printf '# recip extremes.dat: name cpu_s peak_MiB unknowns W_hat L0_eps pmax_E0s G\n' >"$out/extremes.dat"
    extreme mu10-dense "$(printf "${m10}${P}\nEND\n")"
    extreme mu10 "$(printf "${m10}END\n")"
    extreme stroke4000 "$(printf "${s4k}END\n")"
    # mu_T 20 on the automatic mesh: static, and sliding at V_hat 1.25
    m20="${base}ADHESION        20.0\nLOAD            0.01\n"
    extreme mu20-static "$(printf "${m20}END\n")"
    extreme mu20-slide "$(printf "${m20}SLIDING         1.25      60.0         1\nEND\n")"
    # the setup at five fine-zone sizes: the form's banded solves and CPU
    objs=$(ls build/opt/[a-z]*.o | grep -v main.o)
    if cc -std=c99 -D_XOPEN_SOURCE=700 -O2 -Isrc -DRECIP_VERSION='"gsetup"' -o "$out/gsetup" tools/gsetup.c \
          $objs -llapack -lblas -lm 2>/dev/null; then
        for f in 250 500 1000 2000 4000; do
            printf "${base}ADHESION        6.08       4.0\nLOAD           0.012\nMESH               0         0         0       1.3%10s\nEND\n" \
                "$f" >"$out/x-setup-$f.deck"
            printf '# setup FINE/EPS %s: ' "$f" >>"$out/extremes.dat"
            OPENBLAS_NUM_THREADS=1 "$out/gsetup" "$out/x-setup-$f.deck" | tr '\n' ' ' >>"$out/extremes.dat"
            echo >>"$out/extremes.dat"
        done
    fi
    cat "$out/extremes.dat"
}

for sc in $scenes; do
    if [ "$sc" = x ]; then extremes; continue; fi
    if [ "$sc" = 5a ]; then
        # reference: h = eps/8, a step of one element, cutoff 20, grading 1.15, tight Newton
        run 5a ref 0       0.125 0     20  1.15 0   1e-10 SURFACE 1e-11
        for h in 1.0 0.5 auto 0.25 0.125; do
            hh=$h; [ "$h" = auto ] && hh=0
            run 5a h "$h" "$hh" 0 10 1.3 0 1e-8 SURFACE
        done
        # the rest at the automatic size (eps/3 here)
        for k in 2 4; do run 5a dstep "${k}h" 0 "$(awk "BEGIN { print $k / 3 }")" 10 1.3 0 1e-8 SURFACE; done
        for c in 3 5 20; do run 5a cutoff "$c" 0 0 "$c" 1.3 0 1e-8 SURFACE; done
        for g in 1.15 1.5; do run 5a growth "$g" 0 0 10 "$g" 0 1e-8 SURFACE; done
        for dp in 150 600; do run 5a depth "$dp" 0 0 10 1.3 "$dp" 1e-8 SURFACE; done
        for e in 1e-5 1e-6; do run 5a epsrel "$e" 0 0 10 1.3 0 "$e" SURFACE; done
        for e in 1e-2 1e-6 1e-11; do run 5a eta "$e" 0 0 10 1.3 0 1e-8 SURFACE "$e"; done
        run 5a path FULL 0 0 10 1.3 0 1e-8 FULL
        run 5a path SURFACE 0 0 10 1.3 0 1e-8 SURFACE
    fi
    if [ "$sc" = 6 ]; then
        # reference: h = eps/16 (a quarter of the cohesive zone), a step of
        # two elements, tight Newton; the figure decks' cutoff 4
        run 6 ref 0 0.0625 0.125 4 1.3 0 1e-10 SURFACE 1e-11
        for h in 0.25 auto; do
            hh=$h; [ "$h" = auto ] && hh=0
            run 6 h "$h" "$hh" 0.25 4 1.3 0 1e-8 SURFACE
        done
        for ds in 0.125 0.5; do run 6 dstep "$ds" 0 "$ds" 4 1.3 0 1e-8 SURFACE; done
        for c in 3 6; do run 6 cutoff "$c" 0 0.25 "$c" 1.3 0 1e-8 SURFACE; done
        run 6 growth 1.5 0 0.25 4 1.5 0 1e-8 SURFACE
        run 6 eta 1e-2 0 0.25 4 1.3 0 1e-8 SURFACE 1e-2
    fi
done

# relative errors against each scene's reference
{
    printf '# recip bench.dat: speed and accuracy per knob (CPU time user+sys, s; errors relative to the scene'"'"'s ref row)\n'
    printf '# scene knob value cpu_s W_hat L0_eps pmax_E0s steps unknowns h_eps err_W err_L0 err_pmax\n'
    awk 'NR == FNR { if ($2 == "ref") { w[$1] = $5; l[$1] = $6; p[$1] = $7 } next }
         { printf "%s %16.9e %16.9e %16.9e\n", $0, ($5 - w[$1]) / w[$1], ($6 - l[$1]) / l[$1], ($7 - p[$1]) / p[$1] }' \
        "$tab.tmp" "$tab.tmp"
} >"$tab"
rm -f "$tab.tmp"
cat "$tab"
# time per step of the two paths, each over the whole default job (setup
# included: K1's factor, and for SURFACE the columns of G)
awk '$2 == "path" { t[$3] = $4 / $8 } END { if (t["SURFACE"] > 0)
    printf "SURFACE is %.0fx faster than FULL per time step (the Fig. 5a job, default mesh, setup included)\n", t["FULL"] / t["SURFACE"] }' "$tab"
if command -v gnuplot >/dev/null; then
    grep -v '^#' "$tab" | awk '$2 != "path" && $2 != "ref" { printf "%s %s=%s %g %s\n", $4, $2, $3, ($11 < 0 ? -$11 : $11) + 1e-7, $1 }' >"$out/pareto.dat"
    gnuplot <<EOF
set terminal pngcairo size 800,560 noenhanced
set output '$out/pareto.png'
set logscale xy
set xlabel 'CPU time (s), one core'
set ylabel '|relative error of W_hat| against the scene reference'
set grid
set key top right
set yrange [1e-6:0.3]
plot '< grep " 5a$" $out/pareto.dat' using 1:3 with points pt 7 title 'Fig. 5a scene (mu_T = 1)', \\
     '' using 1:3:2 with labels offset 0,0.8 font ',8' notitle, \\
     '< grep " 6$" $out/pareto.dat' using 1:3 with points pt 5 title 'mu_T = 6.08 scene', \\
     '' using 1:3:2 with labels offset 0,-0.8 font ',8' notitle, \\
     0.01 title '1%' lw 2
EOF
fi

# the banded factorization of K1 against the BLAS rate (doc/performance.md;
# tools/blasrate.c, built by `make bench` as build/opt/blasrate)
blasrate=${BLASRATE:-build/opt/blasrate}
if [ -x "$blasrate" ]; then
    OPENBLAS_NUM_THREADS=1 "$blasrate" input/default.deck 2>/dev/null
else echo "bench: no $blasrate (make bench builds it)" >&2; fi
