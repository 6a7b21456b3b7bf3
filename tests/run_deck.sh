# tests/run_deck.sh -- sourced by tests/regress.sh and tools/regress-exact.sh
# (from the top of the repository).
#   run_deck BIN DECK DIR   one run of DECK into DIR, or, for a sweep deck,
#                           each task in turn (--task) then --collect;
#                           quiet; the exit status of the first failure
run_deck() {
    if grep -qi '^sweep ' "$2"; then
        _n=$("$1" --list "$2") && _k=0 || return 1
        while [ "$_k" -lt "$_n" ]; do
            "$1" -q -o "$3" --task "$_k" "$2" || return 1
            _k=$((_k + 1))
        done
        "$1" -q -o "$3" --collect "$2"
    else
        "$1" -q -o "$3" "$2"
    fi
}
