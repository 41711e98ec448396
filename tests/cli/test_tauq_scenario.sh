#!/usr/bin/env bash
# Tests of `tauq scenario check` (host/cli/scenario_command.cpp) through the
# built binary: every example in host/scenarios/ validates with one summary
# line each; invalid files give FILE:LINE:COL: field '...' on stderr, nothing
# on stdout, exit 2, and nothing written. One line per check, then
# "N passed, M failed"; exits non-zero if any check failed.
#   tests/cli/test_tauq_scenario.sh            (uses build/host/bin/tauq)
#   TAUQ=/path/to/tauq tests/cli/test_tauq_scenario.sh
set -euo pipefail

NAME=test_tauq_scenario
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"

# tauq runs in $work, which no check may change.
work=$tmp/work
mkdir -p "$work"

# expect_error NAME EXACT_FIRST_STDERR_LINE ARGS...: exit 2, empty stdout,
# the first stderr line exactly as given, and the work directory unchanged.
expect_error() {
    local name=$1 want=$2
    shift 2
    local before
    before=$(ls -la "$work" | md5sum)
    run "$@"
    local problem="" first
    first=$(head -1 "$tmp/err")
    [ "$rc" -eq 2 ] || problem+="exit status $rc, expected 2; "
    [ ! -s "$tmp/out" ] || problem+="stdout not empty; "
    [ "$first" = "$want" ] || problem+="stderr line 1 is not the expected message; "
    [ "$(ls -la "$work" | md5sum)" = "$before" ] || problem+="files written; "
    if [ -z "$problem" ]; then
        pass "$name: $first"
    else
        fail "$name: $problem" "$(printf 'expected: %s\nstderr:\n%s\nstdout:\n%s' "$want" "$(cat "$tmp/err")" "$(head -5 "$tmp/out")")"
    fi
}

# --- every example validates --------------------------------------------------
examples=("$root"/host/scenarios/*.yaml)
run scenario check "${examples[@]}"
lines=$(wc -l <"$tmp/out")
if [ "$rc" -eq 0 ] && [ ! -s "$tmp/err" ] && [ "$lines" -eq "${#examples[@]}" ]; then
    pass "scenario check host/scenarios/*.yaml: ${#examples[@]} files, one summary line each"
else
    fail "scenario check host/scenarios/*.yaml: exit $rc, $lines lines for ${#examples[@]} files" "$(cat "$tmp/err")"
fi

want="$root/host/scenarios/rrr3_js_full.yaml: rrr3_js_full: robot rrr3 (3 DOF), controller computed_torque/full, reference step (q), 3 s at 1000 Hz = 3000 ticks, fixed"
run scenario check "$root/host/scenarios/rrr3_js_full.yaml"
if [ "$rc" -eq 0 ] && [ "$(cat "$tmp/out")" = "$want" ]; then
    pass "summary line: robot, DOF, controller, reference, duration, ticks"
else
    fail "summary line" "$(printf 'expected: %s\ngot: %s\n%s' "$want" "$(cat "$tmp/out")" "$(cat "$tmp/err")")"
fi

for f in iiwa14_os_circle_trap omni3_traj_pid_ff planar2_task_nullspace; do
    run scenario check "$root/host/scenarios/$f.yaml"
    if [ "$rc" -eq 0 ] && grep -q "^$root/host/scenarios/$f.yaml: $f: " "$tmp/out"; then
        pass "$f: $(cut -d: -f3- "$tmp/out")"
    else
        fail "$f" "$(cat "$tmp/out" "$tmp/err")"
    fi
done

# --- errors -------------------------------------------------------------------
base='robot: rrr3
duration_s: 1
initial:
  q: [0, 0, 0]
controller: {kind: pd, kp: 1, kd: 1}
reference: {kind: step, q: [0, 0, 0]}'
printf '%s\n' "$base" >"$tmp/good.yaml"
printf '%s\nwobble: 3\n' "$base" >"$tmp/unknown.yaml"
printf '%s\n' "${base/q: \[0, 0, 0\]
controller/q: [0, 0, 9]
controller}" >"$tmp/limits.yaml"
printf '%s\n' "${base/duration_s: 1/duration_s: -1}" >"$tmp/negative.yaml"
printf '%s\n' "${base/kind: pd/kind: fuzzy}" >"$tmp/kind.yaml"
printf '%s\nexpect:\n  joy_factor: {max: 1}\n' "$base" >"$tmp/metric.yaml"

expect_error "unknown field" \
    "$tmp/unknown.yaml:7:1: field 'wobble': unknown field for a scenario (fields: commands, controller, description, disturbances, duration_s, expect, faults, initial, name, plant, rate_hz, reference, robot, scalar, sensors, supervisor)" \
    scenario check "$tmp/unknown.yaml"
expect_error "position outside the joint limits" \
    "$tmp/limits.yaml:4:13: field 'initial.q[2]': joint 3 (rrr3_joint_3) = 9 rad is outside its limits [-6.28319, 6.28319] rad" \
    scenario check "$tmp/limits.yaml"
expect_error "negative duration" "$tmp/negative.yaml:2:13: field 'duration_s': must be positive, got -1" \
    scenario check "$tmp/negative.yaml"
expect_error "unknown controller kind" \
    "$tmp/kind.yaml:5:20: field 'controller.kind': unknown value 'fuzzy' (one of: pid, p, pd, pd_gravity, computed_torque, clik, js_id_ik, os_id, impedance, task_jt, task_pinv, task_dpinv, task_nullspace)" \
    scenario check "$tmp/kind.yaml"
expect_error "unknown metric" \
    "$tmp/metric.yaml:8:3: field 'expect.joy_factor': unknown metric (metrics: rms_joint_error_rad, max_joint_error_rad, overshoot_pct, peak_torque_nm, peak_ref_jerk, stopping_distance, settling_time_s, rms_ee_error_m, max_ee_error_m, final_ee_error_m, peak_ee_speed_mps, time_to_within_1mm_s, time_to_within_3mm_s, torque_saturation_ticks, fault_detection_ticks, real_time_factor, wall_time_s, final_state, faults)" \
    scenario check "$tmp/metric.yaml"
expect_error "missing file" "$tmp/none.yaml: cannot open the scenario file" scenario check "$tmp/none.yaml"

# A good file and a bad one: the bad one is reported, the summary is not printed.
run scenario check "$tmp/good.yaml" "$tmp/negative.yaml"
if [ "$rc" -eq 2 ] && [ ! -s "$tmp/out" ] && grep -q "negative.yaml:2:13" "$tmp/err" &&
    grep -q "1 of 2 files invalid" "$tmp/err"; then
    pass "one good, one bad file: exit 2, no stdout, '1 of 2 files invalid'"
else
    fail "one good, one bad file: exit $rc" "$(cat "$tmp/out" "$tmp/err")"
fi

run scenario
if [ "$rc" -eq 2 ] && grep -qi "subcommand is required" "$tmp/err"; then
    pass "tauq scenario without check: exit 2"
else
    fail "tauq scenario without check: exit $rc" "$(cat "$tmp/err")"
fi
run scenario check --help
if [ "$rc" -eq 0 ] && grep -q "FILE" "$tmp/out"; then pass "scenario check --help"; else fail "scenario check --help: exit $rc"; fi

finish
