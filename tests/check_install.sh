#!/bin/sh
# check_install.sh BIN -- `make install PREFIX=...` gives a recip that
# stands alone: everything below runs from a folder outside the source
# tree, with a bare environment (env -i) whose PATH starts at PREFIX/bin.
#  1. the installed files: bin/recip and its helpers recip-prony,
#     recip-sweep, recip-slurm, recip-plot; share/recip/ (sweep.mk, recip.sbatch, the
#     plot scripts, the example decks); share/doc/recip/ (README, tutorial,
#     deck, output, interface, theory, batch, and the tutorial's figures);
#     the man page, with no @PLACEHOLDER@ left, the version of `git
#     describe` and the commit's date on its .TH line, the installed docs'
#     folder named; groff renders it, as plain text, with its DECK FORMAT
#     and CARDS sections.  No installed script names the source tree.
#  2. the installed recip: --version, --help, --list of fig6a.deck (44),
#     and a run of the installed default.deck (W_hat > 0, periodic 1);
#     the installed recip-prony fits a one-arm table into MATERIAL and
#     PRONY cards.
#  3. a tiny sweep (3 static tasks) through recip-sweep -j 2, through
#     make -f PREFIX/share/recip/sweep.mk -j 2, and through recip-slurm
#     under a stand-in sbatch (it runs each job at once): the three
#     sweep.dat give the rows of a serial run byte for byte, and the jobs
#     ran the installed recip.sbatch with the installed recip.  Without
#     sbatch recip-slurm says so, exit 2.
#  4. recip-plot draws the sliding run's and the sweep's folders into
#     non-empty PNGs (without gnuplot: exit 77 at the end, when the rest
#     passed).
#  5. DESTDIR staging: make install DESTDIR=D PREFIX=/opt/recip puts the
#     tree under D/opt/recip, its man page naming /opt/recip.
#  6. `make version` in a clone: the commit's `git describe` when clean,
#     plus a hash of src/ once src/ is changed (another for each change),
#     the clean one again when the change is undone.
# The binary installed is BIN (make install BIN=BIN -o BIN: not rebuilt).
# About 2 s of CPU.
. tests/lib.sh
src=$(pwd)
p=$tmp/p
v0=$(make -s --no-print-directory version)
make -s --no-print-directory install PREFIX="$p" BIN="$bin" -o "$bin" >"$tmp/install.log" 2>&1 \
    || { echo "FAIL make install PREFIX=$p:"; tail -n 5 "$tmp/install.log"; exit 1; }
v1=$(make -s --no-print-directory version)
date=$(git log -1 --format=%cd --date=short 2>/dev/null || echo unknown)

# 1. the files
for f in bin/recip bin/recip-prony bin/recip-sweep bin/recip-slurm bin/recip-plot; do
    [ -f "$p/$f" ] && [ -x "$p/$f" ] && ok "installed $f" || fail "missing or not executable: $f"
done
for f in share/man/man1/recip.1 share/recip/input/default.deck share/recip/input/fig6a.deck \
         share/recip/sweep.mk share/recip/recip.sbatch share/recip/plot/common.gp \
         share/recip/plot/static.gp share/recip/plot/approach.gp share/recip/plot/sliding.gp \
         share/recip/plot/sweep.gp share/recip/plot/lastcycle.awk; do
    [ -s "$p/$f" ] && ok "installed $f" || fail "missing $f"
done
docs=$p/share/doc/recip
for f in README.md doc/tutorial.md doc/deck.md doc/output.md doc/interface.md doc/theory.md doc/batch.md \
         doc/prony.md doc/limitations.md; do
    f=${f#doc/}
    [ -s "$docs/$f" ] && ok "installed share/doc/recip/$f" || fail "missing share/doc/recip/$f"
done
figs=$(sed -n 's/.*](\(fig\/[^)]*\.png\)).*/\1/p' "$docs/tutorial.md" 2>/dev/null)
nf=0; for f in $figs; do nf=$((nf + 1)); [ -s "$docs/$f" ] || fail "the installed tutorial shows $f, not installed"; done
[ "$nf" -ge 4 ] && ok "the installed tutorial's $nf figures are in share/doc/recip/fig/" \
    || fail "the installed tutorial shows $nf figures (expected 4)"
man1=$p/share/man/man1/recip.1
left=$(grep -o '@[A-Z]*@' "$man1" | sort -u | tr '\n' ' ')
[ -z "$left" ] && ok "recip.1: no placeholder left" || fail "recip.1: placeholders left: $left"
th=$(grep '^\.TH' "$man1")
case $th in
    *"\"$date\" \"recip $v0\""*|*"\"$date\" \"recip $v1\""*) ok "recip.1 carries the release: $th" ;;
    *) fail "recip.1's .TH is '$th', expected the date $date and the version $v1" ;;
esac
grep -Fq "$p/share/doc/recip" "$man1" && grep -Fq 'share/recip/input' "$man1" \
    && ok "recip.1 names the installed docs ($p/share/doc/recip) and example decks" \
    || fail "recip.1 does not name $p/share/doc/recip and share/recip/input"
# rendered one way everywhere (make deps installs groff-base), into plain
# text: grotty's bold, underline and overstrike escapes off (-P-cbou)
if groff -man -Tascii -P-cbou "$man1" >"$tmp/man.txt" 2>"$tmp/man.err"; then
    grep -q '^DECK FORMAT' "$tmp/man.txt" && grep -q '^CARDS' "$tmp/man.txt" && grep -q 'SWEEP' "$tmp/man.txt" \
        && grep -Fq "recip $v1" "$tmp/man.txt" && ! grep -q "$(printf '\b')" "$tmp/man.txt" \
        && ok "groff -man renders recip.1 ($(wc -l <"$tmp/man.txt") lines of plain text: DECK FORMAT, CARDS, the version)" \
        || fail "groff -man: recip.1 lacks DECK FORMAT, CARDS or the version: $(head -c 300 "$tmp/man.err")"
else
    fail "groff -man -Tascii cannot render recip.1 (make deps installs groff-base): $(head -c 300 "$tmp/man.err")"
fi
named=$(grep -lIF "$src" "$p"/bin/recip-* "$p"/share/recip/*.mk "$p"/share/recip/*.sbatch "$p"/share/recip/plot/* "$man1" 2>/dev/null)
[ -z "$named" ] && ok "no installed script or page names the source tree $src" || fail "installed files name $src: $named"

# 2. the installed recip, from a folder outside the source tree
w=$tmp/work
mkdir -p "$w" "$tmp/home"
inst() { (cd "$w" && env -i HOME="$tmp/home" PATH="$p/bin:/usr/bin:/bin" OPENBLAS_NUM_THREADS=1 "$@"); }
v=$(inst recip --version) && ok "recip --version: $v" || fail "--version"
inst recip --help | grep -q -- '--restart' && ok "recip --help lists the options" || fail "--help"
n=$(inst recip --list "$p/share/recip/input/fig6a.deck") && [ "$n" = 44 ] \
    && ok "installed fig6a.deck has 44 tasks" || fail "--list fig6a: $n"
if inst recip -q "$p/share/recip/input/default.deck" 2>"$tmp/default.err"; then
    W=$(key "$w/output/default" W_hat); per=$(key "$w/output/default" periodic)
    awk -v x="$W" -v q="$per" 'BEGIN { exit !(x > 0 && q == 1) }' \
        && ok "installed default.deck runs from $w: W_hat $W, periodic $per" \
        || fail "installed default.deck: W_hat $W, periodic $per"
else fail "installed default.deck: $(head -c 300 "$tmp/default.err")"; fi

awk 'BEGIN { for (i = 0; i <= 20; i++) { w = 0.01 * 10^(i / 5); d = 1 + w * w
     printf "%.17g %.17g %.17g\n", w, 1e6 + 9e6 * w * w / d, 9e6 * w / d } }' >"$w/sls.dat"
inst recip-prony --rad -n 1 sls.dat 2>"$tmp/prony.err" | grep -q '^MATERIAL          \.1       \.49$' \
    && ok "installed recip-prony: one arm fitted to an SLS table, MATERIAL .1 .49" \
    || fail "installed recip-prony: $(head -c 300 "$tmp/prony.err")"

# 3. a tiny sweep, three ways
{ card TITLE "check_install: a tiny sweep"; card MATERIAL 1.0 0.49; card INDENTER 100.0
  card LOAD 0.004; card MESH 1.0; card SWEEP FN_HAT LIST 0.004 0.008 0.012; echo END; } >"$w/tiny.deck"
rows() { awk '!/^#/ && NF' "$w/$1/sweep.dat" 2>/dev/null; }
inst recip -q -o serial tiny.deck 2>"$tmp/serial.err" || fail "serial run of tiny.deck: $(cat "$tmp/serial.err")"
ref=$(rows serial | cksum)
nref=$(awk '/^# task / { for (i = 2; i <= NF; i++) if ($i == "status") c = i - 1 }
            !/^#/ && NF && c && $c == 0' "$w/serial/sweep.dat" 2>/dev/null | wc -l)
[ "$nref" -eq 3 ] && ok "tiny.deck serially: 3 tasks finished" || fail "tiny.deck serially: $nref of 3 tasks finished"
if inst recip-sweep -j 2 -o viasweep tiny.deck >"$tmp/rs.log" 2>&1; then
    [ "$(rows viasweep | cksum)" = "$ref" ] && ok "recip-sweep -j 2: sweep.dat rows equal the serial run's" \
        || fail "recip-sweep -j 2: sweep.dat differs from the serial run's"
else fail "recip-sweep -j 2 -o viasweep tiny.deck: $(tail -n 3 "$tmp/rs.log")"; fi
if inst make -s -j 2 -f "$p/share/recip/sweep.mk" DECK=tiny.deck OUT=viamake >"$tmp/mk.log" 2>&1; then
    [ "$(rows viamake | cksum)" = "$ref" ] && ok "make -j 2 -f PREFIX/share/recip/sweep.mk: sweep.dat rows equal the serial run's" \
        || fail "make -f share/recip/sweep.mk: sweep.dat differs from the serial run's"
else fail "make -f $p/share/recip/sweep.mk: $(tail -n 3 "$tmp/mk.log")"; fi
# without sbatch: a PATH of the system's commands less sbatch (the machine
# may have SLURM installed, as CI does)
mkdir -p "$tmp/nosb"
for f in /usr/bin/* /bin/*; do
    b=${f##*/}; [ "$b" = sbatch ] || [ -e "$tmp/nosb/$b" ] || ln -s "$f" "$tmp/nosb/$b"
done
out=$(cd "$w" && env -i HOME="$tmp/home" PATH="$p/bin:$tmp/nosb" OPENBLAS_NUM_THREADS=1 recip-slurm tiny.deck 2>&1); rc=$?
[ $rc -eq 2 ] && printf '%s' "$out" | grep -q 'sbatch not found' \
    && ok "recip-slurm without sbatch: exit 2, '$out'" || fail "recip-slurm without sbatch: exit $rc, '$out'"
# a stand-in sbatch: runs each job at once (the array's tasks in turn)
fake_sbatch "$tmp/fakebin" 700
out=$(cd "$w" && env -i HOME="$tmp/home" PATH="$p/bin:$tmp/fakebin:/usr/bin:/bin" OPENBLAS_NUM_THREADS=1 \
    recip-slurm tiny.deck viaslurm 2>&1); rc=$?
if [ $rc -eq 0 ] && [ "$(rows viaslurm | cksum)" = "$ref" ]; then
    ok "recip-slurm (stand-in sbatch): sweep.dat rows equal the serial run's; $out"
else fail "recip-slurm: exit $rc, '$out', $(rows viaslurm | wc -l) rows"; fi
subs=$(cat "$tmp/fakebin/sbatch.log" 2>/dev/null)
printf '%s\n' "$subs" | awk -v s="$p/share/recip/recip.sbatch" -v b="$p/bin/recip" '
    { n++; if ($1 != s || $NF != b) bad = 1 } END { exit !(n == 2 && !bad) }' \
    && ok "the jobs ran $p/share/recip/recip.sbatch with $p/bin/recip" \
    || fail "the jobs submitted were: $subs"

# 4. recip-plot
noplot=""
if command -v gnuplot >/dev/null 2>&1; then
    pl() { (cd "$w" && env -i HOME="$tmp/home" PATH="$p/bin:/usr/bin:/bin" recip-plot "$@"); }
    if pl output/default viasweep >"$tmp/plot.log" 2>&1 && [ -s "$w/output/default/sliding.png" ] \
        && [ -s "$w/viasweep/sweep.png" ]; then
        ok "recip-plot: output/default/sliding.png, viasweep/sweep.png"
    else fail "recip-plot: $(cat "$tmp/plot.log")"; fi
else noplot="no gnuplot to try recip-plot with (Debian: gnuplot-nox)"; fi

# 5. DESTDIR staging
if make -s --no-print-directory install DESTDIR="$tmp/stage" PREFIX=/opt/recip BIN="$bin" -o "$bin" >"$tmp/stage.log" 2>&1 \
    && [ -x "$tmp/stage/opt/recip/bin/recip-sweep" ] && [ -s "$tmp/stage/opt/recip/share/doc/recip/tutorial.md" ] \
    && grep -Fq /opt/recip/share/doc/recip "$tmp/stage/opt/recip/share/man/man1/recip.1"; then
    ok "make install DESTDIR=... PREFIX=/opt/recip stages the tree, the man page naming /opt/recip"
else fail "DESTDIR staging: $(tail -n 3 "$tmp/stage.log")"; fi

# 6. the version names the sources: a clean clone's is the commit's `git
# describe`; a changed tree's adds a hash of src/, a new one for each
# change, the clean one back when the change is undone (the caches and the
# checkpoints are keyed by the version: two builds of different sources
# must not share one)
if command -v git >/dev/null 2>&1 && git rev-parse --git-dir >/dev/null 2>&1; then
    c=$tmp/clone
    git clone -q "$src" "$c" 2>"$tmp/clone.log" || fail "git clone of $src: $(cat "$tmp/clone.log")"
    # the clone at this tree's Makefile, committed: a clean tree to start from
    cp Makefile "$c/Makefile"
    git -C "$c" -c user.name=check -c user.email=check@localhost commit -qam "this Makefile" \
        >/dev/null 2>&1 || true
    ver() { make -s --no-print-directory -C "$c" version; }
    d0=$(git -C "$c" describe --always); a=$(ver)
    printf '\n/* a change */\n' >>"$c/src/lj.c"; b=$(ver)
    printf '/* another */\n' >>"$c/src/lj.c"; e=$(ver)
    git -C "$c" checkout -q -- src/lj.c; z=$(ver)
    printf '%s\n' "$b" | grep -Eq "^$d0-dirty-[0-9a-f]{8}\$" && [ "$a" = "$d0" ] && [ "$e" != "$b" ] \
        && [ "${e%-*}" = "$d0-dirty" ] && [ "$z" = "$d0" ] \
        && ok "make version: $a clean, $b and $e after two changes to src/, $z undone" \
        || fail "make version: clean '$a' (describe $d0), changed '$b', '$e', undone '$z'"
else printf '%s\n' "$v1" | grep -Eq '^unknown-[0-9a-f]{8}$' \
        && ok "make version outside git: $v1 (unknown and a hash of src/)" \
        || fail "make version outside git: '$v1', expected unknown-<8 hex digits>"; fi

if [ -n "$noplot" ] && [ $bad = 0 ]; then
    [ "${CI:-}" = true ] && { echo "FAIL CI=true and $noplot"; exit 1; }
    skip "$noplot (every other part passed)"
fi
exit $bad
