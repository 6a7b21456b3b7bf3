# lib.sh -- helpers shared by the verification studies (sourced, POSIX sh).
# (shell functions share the caller's variables: the helpers use _names)
#   card KEY [FIELD...]   one deck card: KEY in columns 1-10, each field
#                         right-justified in its 10 columns ("" = blank)
#   key DIR NAME          a value of DIR/summary.dat
#   runrecip DECK DIR     run $BIN quietly into DIR; sets $rc (exit status),
#                         $secs (wall seconds) and $cpu (user + system
#                         seconds, all threads); stderr in DIR.err
#   runcached DECK DIR    runrecip, but when RECIP_CACHE names a folder, a
#                         finished run of the same deck (the echo without
#                         TITLE) by the same recip version is reused from
#                         there, and new successful runs are stored there
#   fitslope              stdin "x y" lines -> least-squares slope of
#                         log|y| on log x
card() {
    printf '%-10s' "$1"; shift
    for _cf in "$@"; do printf '%10s' "$_cf"; done
    printf '\n'
}
key() { if [ -f "$1/summary.dat" ]; then awk -v k="$2" '$1 == k { v = $2 } END { print (v == "" ? "nan" : v) }' "$1/summary.dat"; else echo nan; fi; }
runrecip() {
    if [ -x /usr/bin/time ]; then
        /usr/bin/time -f '%e %U %S' -o "$2.time" "$BIN" -q -o "$2" "$1" 2>"$2.err"; rc=$?
        secs=$(awk 'END { printf "%.1f", $1 }' "$2.time")
        cpu=$(awk 'END { printf "%.1f", $2 + $3 }' "$2.time")
    else
        _t0=$(date +%s.%N)
        "$BIN" -q -o "$2" "$1" 2>"$2.err"; rc=$?
        _t1=$(date +%s.%N)
        secs=$(awk -v a="$_t0" -v b="$_t1" 'BEGIN { printf "%.1f", b - a }'); cpu=nan
    fi
}
runcached() {
    if [ -z "${RECIP_CACHE:-}" ]; then runrecip "$1" "$2"; return; fi
    mkdir -p "$RECIP_CACHE"
    _ck=$({ "$BIN" --version; "$BIN" --echo "$1" | grep -v '^TITLE'; } | cksum | awk '{ print $1 "-" $2 }')
    if [ -f "$RECIP_CACHE/$_ck/summary.dat" ] && [ -f "$RECIP_CACHE/$_ck.time" ]; then
        rm -rf "$2"; cp -r "$RECIP_CACHE/$_ck" "$2"; : >"$2.err"; rc=0
        secs=$(awk 'END { printf "%.1f", $1 }' "$RECIP_CACHE/$_ck.time")
        cpu=$(awk 'END { if ($2 == "nan") print "nan"; else printf "%.1f", $2 + $3 }' "$RECIP_CACHE/$_ck.time")
        return
    fi
    runrecip "$1" "$2"
    if [ "$rc" -eq 0 ]; then
        rm -rf "$RECIP_CACHE/$_ck"; cp -r "$2" "$RECIP_CACHE/$_ck"
        if [ -f "$2.time" ]; then cp "$2.time" "$RECIP_CACHE/$_ck.time"; else echo "$secs 0 0" >"$RECIP_CACHE/$_ck.time"; fi
    fi
}
fitslope() {
    awk '{ x = log($1); y = log($2 < 0 ? -$2 : $2); n++; sx += x; sy += y; sxx += x * x; sxy += x * y }
         END { if (n < 2) { print "nan"; exit } printf "%.2f\n", (n * sxy - sx * sy) / (n * sxx - sx * sx) }'
}
# oracle NAME: the reference solver NAME (lj2d, md2d, hunter) built by the
# Makefile into build/opt and copied into $TMPV (a temp dir the caller owns)
oracle() { make -s "build/opt/$1" && cp "build/opt/$1" "$TMPV/$1"; }
build_md2d() { oracle md2d; }

# verif_setup: what every study needs: $TMPV (removed on exit),
# doc/data and doc/fig, $TMPV/lj2d and $TMPV/md2d built, R = 100.
verif_setup() {
    TMPV=$(mktemp -d); trap 'rm -rf "$TMPV"' EXIT
    mkdir -p doc/data doc/fig
    oracle lj2d || exit 1
    build_md2d || exit 1
    R=100
}
