#!/usr/bin/env bash
# Runs one libFuzzer target for a bounded time and fails on any finding.
#   tests/fuzz/run_fuzz.sh BINARY SEED_CORPUS_DIR SECONDS WORK_DIR
# New inputs go to WORK_DIR/corpus (the checked-in seeds stay as they are),
# a crashing input to WORK_DIR/crash-* (replay: BINARY WORK_DIR/crash-...).
# Prints libFuzzer's final line (executions, cov:, ft:, exec/s) and its
# final stats. Exit 0: no finding; else libFuzzer's non-zero exit.
set -uo pipefail
if [ $# -ne 4 ]; then
    echo "usage: $0 BINARY SEED_CORPUS_DIR SECONDS WORK_DIR" >&2
    exit 2
fi
bin=$1 seeds=$2 seconds=$3 work=$4
name=$(basename "$bin")
mkdir -p "$work/corpus"
log="$work/fuzz.log"
# Third-party leaks with their reasons: tests/fuzz/lsan.supp.
export LSAN_OPTIONS="suppressions=$(cd "$(dirname "$0")" && pwd)/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
# -close_fd_mask=1: the target's stdout is noise at a few thousand runs/s.
"$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 -close_fd_mask=1 \
    -artifact_prefix="$work/" "$work/corpus" "$seeds" >"$log" 2>&1
rc=$?
done_line=$(grep -E '^#[0-9]+[[:space:]]+DONE' "$log" | tail -1)
[ -n "$done_line" ] || done_line=$(grep -E '^#[0-9]+' "$log" | tail -1)
echo "$name: ${done_line:-no progress line}"
grep -E '^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)' "$log" | sed "s/^/$name: /"
echo "$name: corpus $(ls "$work/corpus" | wc -l) inputs ($work/corpus)"
if [ "$rc" -ne 0 ]; then
    echo "$name: FINDING (exit $rc); log $log; the input: $(ls "$work"/crash-* "$work"/timeout-* "$work"/oom-* 2>/dev/null | head -1)"
    grep -E 'ERROR|SUMMARY|fuzz_[a-z]+:' "$log" | head -20
fi
exit "$rc"
