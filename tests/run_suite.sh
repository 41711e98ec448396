#!/usr/bin/env bash
# Runs every test of `make test` and prints one summary line "N passed, M failed".
# Arguments are entries "KIND:NAME:COMMAND":
#   cmocka:NAME:BINARY   a CMocka suite; each test case counts (TAP output)
#   check:NAME:COMMAND   any command; counts as one test, passes on exit 0
# Entries run TEST_JOBS at a time (default: the number of cores); each line is
# printed, with its wall time, when the entry ends; the summary comes last.
set -uo pipefail
log_dir=${TEST_LOG_DIR:-build/test-logs}
jobs=${TEST_JOBS:-$(nproc 2>/dev/null || echo 2)}
mkdir -p "$log_dir"
rm -f "$log_dir"/*.result

# Runs one entry; writes NAME.log and NAME.result ("passed failed seconds").
run_entry() {
    local kind=$1 name=$2 cmd=$3 log="$log_dir/$2.log" start=$SECONDS rc ok bad
    case "$kind" in
    cmocka)
        CMOCKA_MESSAGE_OUTPUT=TAP $cmd >"$log" 2>&1
        rc=$?
        ok=$(grep -c '^ok ' "$log")
        bad=$(grep -c '^not ok ' "$log")
        if [ "$rc" -ne 0 ] && [ "$bad" -eq 0 ]; then bad=1; fi  # crashed or aborted
        printf '%-34s %3d passed, %d failed  (%ds)\n' "$name" "$ok" "$bad" $((SECONDS - start))
        ;;
    check)
        bash -c "$cmd" >"$log" 2>&1
        rc=$?
        if [ "$rc" -eq 0 ]; then ok=1 bad=0; else ok=0 bad=1; fi
        if [ "$bad" -eq 0 ]; then
            printf '%-34s ok  (%ds)\n' "$name" $((SECONDS - start))
        else
            printf '%-34s FAILED (exit %d)\n' "$name" "$rc"
        fi
        ;;
    esac
    [ "$bad" -eq 0 ] || sed 's/^/    /' "$log" | tail -40
    echo "$ok $bad" >"$log_dir/$name.result"
}

names=()
for entry in "$@"; do
    kind=${entry%%:*}
    rest=${entry#*:}
    name=${rest%%:*}
    cmd=${rest#*:}
    case "$kind" in
    cmocka | check) ;;
    *)
        echo "run_suite: bad entry '$entry'" >&2
        exit 2
        ;;
    esac
    while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n; done
    # Each entry's lines are printed at once (one write), so parallel entries do not interleave.
    (out=$(run_entry "$kind" "$name" "$cmd"); printf '%s\n' "$out") &
    names+=("$name")
done
wait

passed=0
failed=0
failures=()
for name in "${names[@]}"; do
    if [ -f "$log_dir/$name.result" ]; then
        read -r ok bad <"$log_dir/$name.result"
    else
        ok=0 bad=1  # the runner itself died
    fi
    passed=$((passed + ok))
    failed=$((failed + bad))
    [ "$bad" -eq 0 ] || failures+=("$name")
done
[ ${#failures[@]} -eq 0 ] || echo "failed: ${failures[*]} (logs in $log_dir/)"
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
