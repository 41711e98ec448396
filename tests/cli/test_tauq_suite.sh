#!/usr/bin/env bash
# Tests of `tauq suite` (host/cli/suite_command.cpp) through the built
# binary, with tests/cli/fake_tauq_sil.sh standing in for `tauq sil`
# (TAUQ_SIL_COMMAND, the suite's test hook): outcomes by exit status and
# expect: bounds, summary.md / summary.json, --scalar passed through, -j
# bounding the runs under way, the timeout, stale metrics ignored, progress
# lines, and the error paths (exit 2, nothing run). One line per check, then
# "N passed, M failed".
#   TAUQ=/path/to/tauq tests/cli/test_tauq_suite.sh
set -euo pipefail

NAME=test_tauq_suite
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"
export TAUQ_SIL_COMMAND=$root/tests/cli/fake_tauq_sil.sh

# scenario DIR NAME [BOUND]: a valid rrr3 scenario DIR/NAME.yaml bounding the RMS joint error.
scenario() {
    mkdir -p "$1"
    cat >"$1/$2.yaml" <<YAML
robot: rrr3
duration_s: 1
initial:
  q: [0, 0, 0]
controller:
  kind: pd
  kp: 1
  kd: 1
reference:
  kind: step
  q: [0, 0, 0.1]
expect:
  rms_joint_error_rad: {max: ${3:-0.01}}
YAML
}

# --- a mixed suite: pass, expectation failure, error, no metrics --------------
mixed=$tmp/mixed
for n in pass_a pass_b fail_c error_d nometrics_e; do scenario "$mixed" $n; done
mkdir -p "$tmp/out1/nometrics_e"
echo '{}' >"$tmp/out1/nometrics_e/metrics.json"  # stale: must not count for this run
run suite "$mixed" -o "$tmp/out1" -j 2
if [ "$rc" -eq 1 ] && grep -q "^5 scenarios: 2 passed, 1 failed, 2 errors; " "$tmp/out"; then
    pass "mixed suite: exit 1, $(cat "$tmp/out")"
else
    fail "mixed suite: exit $rc" "$(cat "$tmp/out" "$tmp/err")"
fi
lines=$(grep -cE '^\[[1-5]/5\] [a-z_]+ (ok|FAIL|error) [0-9.]+ s$' "$tmp/err" || true)
if [ "$lines" -eq 5 ] && [ "$(wc -l <"$tmp/err")" -eq 5 ]; then
    pass "progress without a terminal: one line per run, e.g. '$(head -1 "$tmp/err")'"
else
    fail "progress lines: $lines of 5" "$(cat "$tmp/err")"
fi
check_py "summary.md: one row per scenario, failures listed" '
import sys
md = open(sys.argv[1]).read()
rows = [l for l in md.splitlines() if l.startswith("| ") and not l.startswith("| scenario")]
assert len(rows) == 5, rows
want = {"pass_a": "pass", "pass_b": "pass", "fail_c": "FAIL", "error_d": "error", "nometrics_e": "error"}
for r in rows:
    cells = [c.strip() for c in r.strip("|").split("|")]
    assert cells[1:4] == ["rrr3", "pd", "fixed"], cells
    assert cells[-1] == want[cells[0]], cells
    if cells[0] == "pass_a":
        assert cells[4:9] == ["0.003", "–", "0.75", "12.5", "200"], cells
assert [r.split("|")[1].strip() for r in rows] == sorted(want), "not sorted"
assert "- FAIL rms_joint_error_rad q1 = 0.5 (max 0.01)" in md
assert "- error: exit status 2: fake sil: error_d: boom" in md
assert "but no " in md and "nometrics_e/metrics.json" in md
print("5 rows sorted, outcomes pass/pass/FAIL/error/error, failing bound and errors listed")' "$tmp/out1/summary.md"
check_py "summary.json: the same data" '
import json, sys
s = json.load(open(sys.argv[1]))
assert (s["passed"], s["failed"], s["errors"]) == (2, 1, 2), s
by = {r["name"]: r for r in s["scenarios"]}
assert by["pass_a"]["outcome"] == "pass" and by["pass_a"]["exit_status"] == 0
assert by["pass_a"]["rms_joint_error_rad"] == [0.001, 0.002, 0.003] and by["pass_a"]["max_ee_error_m"] is None
assert by["pass_a"]["peak_torque_nm"] == [12.5, 3, 1] and by["pass_a"]["real_time_factor"] == 200
assert by["fail_c"]["outcome"] == "fail" and by["fail_c"]["failures"] == ["FAIL rms_joint_error_rad q1 = 0.5 (max 0.01)"]
assert by["error_d"]["exit_status"] == 2 and "boom" in by["error_d"]["error"]
assert by["nometrics_e"]["outcome"] == "error" and by["nometrics_e"]["rms_joint_error_rad"] is None
print("counts 2/1/2, metrics, exit statuses and failures per scenario")' "$tmp/out1/summary.json"
if [ -z "$(find "$tmp/out1" -name '*.tmp')" ] && [ -f "$tmp/out1/pass_a/metrics.json" ] && [ -s "$tmp/out1/error_d/sil.out" ]; then
    pass "OUT/<name>/metrics.json and sil.out per run, no .tmp left"
else
    fail "output files" "$(find "$tmp/out1")"
fi
if [ "$(sort -n "$tmp/out1/concurrency.log" | tail -1)" -le 2 ]; then
    pass "-j 2: at most $(sort -n "$tmp/out1/concurrency.log" | tail -1) runs under way at once"
else
    fail "-j 2: $(sort -n "$tmp/out1/concurrency.log" | tail -1) runs at once"
fi

# --- all pass, --scalar passed through, -j 1 ------------------------------------
good=$tmp/good
scenario "$good" alpha
scenario "$good" beta 0.5
run suite "$good" -o "$tmp/out2" --scalar double -j 1
if [ "$rc" -ne 0 ]; then
    fail "passing suite: exit $rc" "$(cat "$tmp/err")"
else
    if grep -q "^2 scenarios: 2 passed, 0 failed, 0 errors; " "$tmp/out" && grep -q -- "-o $tmp/out2/alpha --scalar double" "$tmp/out2/alpha/args.txt" &&
        grep -q "| alpha | rrr3 | pd | double |" "$tmp/out2/summary.md" && [ "$(sort -n "$tmp/out2/concurrency.log" | tail -1)" -eq 1 ]; then
        pass "passing suite: exit 0, --scalar double reaches sil and the table, -j 1 runs one at a time"
    else
        fail "passing suite output" "$(cat "$tmp/out" "$tmp/out2/alpha/args.txt" "$tmp/out2/concurrency.log")"
    fi
fi

# --- the seed suite: every host/scenarios file validates and gets a row ---------------
seeds=("$root"/host/scenarios/*.yaml)
run suite "$root/host/scenarios" -o "$tmp/seeds"
rows=$(grep '^| [a-z0-9_]* | ' "$tmp/seeds/summary.md" | grep -vc '^| scenario | ' || true)
if [ "$rc" -eq 0 ] && [ "$rows" -eq "${#seeds[@]}" ] && grep -q "| rrr3_js_full | rrr3 | computed_torque/full | fixed |" "$tmp/seeds/summary.md"; then
    pass "host/scenarios: ${#seeds[@]} scenarios validated and run (fake sil), ${rows} rows"
else
    fail "host/scenarios: exit $rc, $rows rows for ${#seeds[@]} files" "$(tail -5 "$tmp/err")"
fi

# --- timeout: the run is killed and counted as an error ---------------------------
scenario "$tmp/slow" hang_x
start=$(date +%s)
run suite "$tmp/slow" -o "$tmp/out3" --timeout 1
took=$(($(date +%s) - start))
if [ "$rc" -eq 1 ] && [ "$took" -lt 10 ] && grep -q "killed after the timeout" "$tmp/out3/summary.md"; then
    pass "--timeout 1: killed after ${took} s, counted as an error, exit 1"
else
    fail "--timeout: exit $rc after $took s" "$(cat "$tmp/err" "$tmp/out3/summary.md" 2>/dev/null)"
fi

# --- progress on a terminal: one line rewritten in place ---------------------------
if command -v script >/dev/null; then
    script -qec "$tauq suite $good -o $tmp/out4 -j 1" /dev/null >"$tmp/tty" 2>&1 || true
    if grep -q $'\r\033\[K\[2/2\] beta ok' "$tmp/tty"; then
        pass "progress on a terminal: '\\r\\033[K[2/2] beta ok ...'"
    else
        fail "terminal progress" "$(cat -v "$tmp/tty")"
    fi
fi

# --- errors: exit 2, nothing run ------------------------------------------------------
bad=$tmp/bad
scenario "$bad" fine
printf 'robot: rrr3\nduration_s: -1\n' >"$bad/broken.yaml"
expect_error "an invalid scenario" "^tauq suite: error: 1 of 2 scenario files invalid \(broken.yaml\); nothing run$" \
    suite "$bad" -o "$tmp/out5"
if [ "$(head -1 "$tmp/err")" = "$bad/broken.yaml:2:13: field 'duration_s': must be positive, got -1" ] && [ ! -e "$tmp/out5" ]; then
    pass "an invalid scenario: its located error first, nothing run, OUT not created"
else
    fail "invalid scenario report" "$(cat "$tmp/err"; find "$tmp/out5" 2>/dev/null)"
fi
expect_error "DIR missing" "'$tmp/nowhere' is not a directory" suite "$tmp/nowhere" -o "$tmp/out6"
mkdir -p "$tmp/empty"
expect_error "DIR without scenarios" "no \*.yaml scenario files in" suite "$tmp/empty" -o "$tmp/out6"
expect_error "no -o" "--out is required" suite "$good"
expect_error "bad --scalar" "--scalar: 'half' is not one of" suite "$good" -o "$tmp/out6" --scalar half
expect_error "-j 0" "-j: expected at least 1" suite "$good" -o "$tmp/out6" -j 0
expect_error "--timeout 0" "--timeout: expected a positive" suite "$good" -o "$tmp/out6" --timeout 0
TAUQ_SIL_COMMAND=$tmp/no_such_sil run suite "$good" -o "$tmp/out7"
if [ "$rc" -eq 1 ] && grep -q "error: cannot run $tmp/no_such_sil" "$tmp/out7/summary.md"; then
    pass "a sil that cannot start: each run an error, exit 1"
else
    fail "missing sil: exit $rc" "$(cat "$tmp/err" "$tmp/out7/summary.md" 2>/dev/null)"
fi

finish
