# Shared by the tests/cli/test_tauq_*.sh scripts: where tauq is, a scratch
# directory, and the check helpers (one line per check; the caller prints
# finish at the end: "N passed, M failed", non-zero if any failed). Source it
# after `set -euo pipefail` with NAME set to the script's name.
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
tauq=${TAUQ:-$root/build/host/bin/tauq}
py=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

if [ ! -x "$tauq" ]; then
    echo "$NAME: $tauq not built" >&2
    exit 1
fi

passed=0
failed=0
pass() {
    passed=$((passed + 1))
    printf 'ok      %s\n' "$1"
}
fail() {
    failed=$((failed + 1))
    printf 'FAILED  %s\n' "$1"
    if [ -n "${2:-}" ]; then printf '%s\n' "$2" | sed 's/^/    /'; fi
}

# run ARGS...: runs tauq in the neutral directory ${work:-$tmp}, sets rc,
# leaves stdout / stderr in $tmp/out / $tmp/err.
run() {
    set +e
    (cd "${work:-$tmp}" && "$tauq" "$@") >"$tmp/out" 2>"$tmp/err"
    rc=$?
    set -e
}

# expect_error NAME PATTERN ARGS...: exit 2, empty stdout, stderr matches
# the (grep -E, case-insensitive) PATTERN.
expect_error() {
    local name=$1 pattern=$2
    shift 2
    run "$@"
    local problem=""
    [ "$rc" -eq 2 ] || problem+="exit status $rc, expected 2; "
    [ ! -s "$tmp/out" ] || problem+="stdout not empty; "
    grep -Eqi -- "$pattern" "$tmp/err" || problem+="stderr does not match /$pattern/; "
    if [ -z "$problem" ]; then
        pass "$name: exit 2, no stdout, stderr: $(head -c 160 "$tmp/err" | tr '\n' ' ')"
    else
        fail "$name: $problem" "$(printf 'args: %s\nstdout:\n%s\nstderr:\n%s' "$*" "$(head -20 "$tmp/out")" "$(cat "$tmp/err")")"
    fi
}

# expect_ok NAME ARGS...: exit 0, nothing on stderr; stdout in $tmp/out.
expect_ok() {
    local name=$1
    shift
    run "$@"
    if [ "$rc" -eq 0 ] && [ ! -s "$tmp/err" ]; then
        return 0
    fi
    fail "$name: exit status $rc" "$(printf 'args: %s\nstderr:\n%s' "$*" "$(cat "$tmp/err")")"
    return 1
}

# expect_done NAME ARGS...: exit 0, whatever is on stderr (progress of the
# long-running commands); stdout in $tmp/out.
expect_done() {
    local name=$1
    shift
    run "$@"
    [ "$rc" -eq 0 ] && return 0
    fail "$name: exit status $rc" "$(printf 'args: %s\nstderr:\n%s' "$*" "$(cat "$tmp/err")")"
    return 1
}

# check_py NAME SCRIPT ARGS...: runs a Python check; its last output line
# goes into the report, a non-zero exit fails the check.
check_py() {
    local name=$1 script=$2
    shift 2
    local msg
    set +e
    msg=$("$py" - "$@" <<<"$script" 2>&1)
    local prc=$?
    set -e
    if [ "$prc" -eq 0 ]; then pass "$name: ${msg##*$'\n'}"; else fail "$name" "$msg"; fi
}

# check_suite NAME DIR OUT ARGS...: `tauq suite DIR -o OUT ARGS...`; passes
# on exit 0 with the suite's closing line, else fails with its failures.
check_suite() {
    local name=$1 dir=$2 out=$3
    shift 3
    run suite "$dir" -o "$out" "$@"
    if [ "$rc" -eq 0 ]; then
        pass "$name: $(tail -1 "$tmp/out")"
    else
        fail "$name: exit $rc: $(tail -1 "$tmp/out")" \
            "$(sed -n '/^## Failures/,$p' "$out/summary.md" 2>/dev/null | head -40; tail -5 "$tmp/err")"
    fi
}

# check_cmd NAME PROGRAM ARGS...: runs a checking program; passes on exit 0
# with its last output line, else fails with the lines that are not PASS or skip.
check_cmd() {
    local name=$1
    shift
    set +e
    "$@" >"$tmp/check.out" 2>&1
    local crc=$?
    set -e
    if [ "$crc" -eq 0 ]; then
        pass "$name: $(tail -1 "$tmp/check.out")"
    else
        fail "$name: exit $crc" "$(grep -v '^PASS\|^skip' "$tmp/check.out")"
    fi
}

# The closing line; exits non-zero if any check failed.
finish() {
    echo "$passed passed, $failed failed"
    [ "$failed" -eq 0 ]
}

# short_run SCENARIO SECONDS: host/scenarios/SCENARIO.yaml with duration_s
# overridden, run by `tauq sil` into $tmp/runs/SCENARIO. Exit 1 (an expect:
# bound of the full-length run failed on the short one) still leaves a whole
# log; anything worse, or no log, is a failed check and returns 1.
short_run() {
    local name=$1 seconds=$2
    mkdir -p "$tmp/scen" "$tmp/runs"
    sed "s/^duration_s: .*/duration_s: $seconds/" "$root/host/scenarios/$name.yaml" >"$tmp/scen/$name.yaml"
    set +e
    "$tauq" sil "$tmp/scen/$name.yaml" -o "$tmp/runs/$name" >"$tmp/sil.out" 2>&1
    local src=$?
    set -e
    if [ "$src" -gt 1 ] || [ ! -s "$tmp/runs/$name/log.csv" ]; then
        fail "sil $name ($seconds s): exit $src" "$(cat "$tmp/sil.out")"
        return 1
    fi
}
