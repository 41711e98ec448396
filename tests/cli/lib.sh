# Shared by the tests/cli/test_tauq_*.sh scripts (sourced after `root` is
# set): $tauq (from $TAUQ, default build/host/bin/tauq; must exist), a
# temporary directory $tmp removed on exit, run (tauq from the neutral
# directory ${work:-$tmp}), and pass / fail counters printed by finish as
# "N passed, M failed".
tauq=${TAUQ:-$root/build/host/bin/tauq}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

if [ ! -x "$tauq" ]; then
    echo "$(basename "$0" .sh): $tauq not built" >&2
    exit 1
fi

# run ARGS...: runs tauq in ${work:-$tmp}, sets rc, leaves stdout / stderr
# in $tmp/out / $tmp/err.
run() {
    set +e
    (cd "${work:-$tmp}" && "$tauq" "$@") >"$tmp/out" 2>"$tmp/err"
    rc=$?
    set -e
}

passed=0
failed=0
pass() {
    passed=$((passed + 1))
    printf 'ok      %s\n' "$1"
}
# fail NAME [DETAILS]: DETAILS indented below the line.
fail() {
    failed=$((failed + 1))
    printf 'FAILED  %s\n' "$1"
    if [ -n "${2:-}" ]; then printf '%s\n' "$2" | sed 's/^/    /'; fi
}
# The closing line; exits non-zero if any check failed.
finish() {
    echo "$passed passed, $failed failed"
    [ "$failed" -eq 0 ]
}
