#!/usr/bin/env bash
# Runs every test of `make test` and prints one summary line "N passed, M failed".
# Arguments are entries "KIND:NAME:COMMAND":
#   cmocka:NAME:BINARY   a CMocka suite; each test case counts (TAP output)
#   check:NAME:COMMAND   any command; counts as one test, passes on exit 0
set -uo pipefail
passed=0
failed=0
failures=()
log_dir=${TEST_LOG_DIR:-build/test-logs}
mkdir -p "$log_dir"

for entry in "$@"; do
    kind=${entry%%:*}
    rest=${entry#*:}
    name=${rest%%:*}
    cmd=${rest#*:}
    log="$log_dir/$name.log"
    case "$kind" in
    cmocka)
        CMOCKA_MESSAGE_OUTPUT=TAP $cmd >"$log" 2>&1
        rc=$?
        ok=$(grep -c '^ok ' "$log")
        bad=$(grep -c '^not ok ' "$log")
        if [ "$rc" -ne 0 ] && [ "$bad" -eq 0 ]; then bad=1; fi  # crashed or aborted
        passed=$((passed + ok))
        failed=$((failed + bad))
        printf '%-34s %3d passed, %d failed\n' "$name" "$ok" "$bad"
        if [ "$bad" -ne 0 ]; then failures+=("$name"); sed 's/^/    /' "$log" | tail -40; fi
        ;;
    check)
        bash -c "$cmd" >"$log" 2>&1
        rc=$?
        if [ "$rc" -eq 0 ]; then
            passed=$((passed + 1))
            printf '%-34s ok\n' "$name"
        else
            failed=$((failed + 1))
            failures+=("$name")
            printf '%-34s FAILED (exit %d)\n' "$name" "$rc"
            sed 's/^/    /' "$log" | tail -40
        fi
        ;;
    *)
        echo "run_suite: bad entry '$entry'" >&2
        exit 2
        ;;
    esac
done

[ ${#failures[@]} -eq 0 ] || echo "failed: ${failures[*]} (logs in $log_dir/)"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
