#!/usr/bin/env bash
# Tests of `tauq sil` (host/cli/sil_command.cpp, host/runner/) through the
# built binary: seed 001's joint-space step (full computed torque) meets its
# expectations from the scenario file in fixed point and in double, the two
# scalars agree on the metrics, a run is deterministic (the same log bit for
# bit), outputs are complete files, and bad input exits 2 naming the
# problem with nothing written.
#   TAUQ=/path/to/tauq tests/cli/test_tauq_sil.sh
set -euo pipefail

NAME=test_tauq_sil
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"

scen=$root/host/scenarios

for scalar in fixed double; do
    if expect_ok "rrr3_js_full $scalar" sil "$scen/rrr3_js_full.yaml" -o "$tmp/full_$scalar" --scalar $scalar; then
        if grep -q "expect: [0-9]* passed, 0 failed" "$tmp/out" && [ -s "$tmp/full_$scalar/log.csv" ] &&
            [ -s "$tmp/full_$scalar/metrics.json" ] && ! ls "$tmp/full_$scalar"/*.tmp >/dev/null 2>&1; then
            pass "rrr3_js_full $scalar: $(head -c 200 "$tmp/out")"
        else
            fail "rrr3_js_full $scalar: summary or files" "$(cat "$tmp/out")"
        fi
    fi
done

check_py "fixed vs double metrics (rrr3_js_full)" '
import json, sys
f = json.load(open(sys.argv[1])); d = json.load(open(sys.argv[2]))
assert f["scalar"] == "fixed" and d["scalar"] == "double"
worst = 0.0
for key in ("rms_joint_error_rad", "max_joint_error_rad", "peak_torque_nm"):
    for a, b in zip(f[key], d[key]):
        worst = max(worst, abs(a - b) / max(abs(b), 1e-9))
assert abs(f["settling_time_s"] - d["settling_time_s"]) <= 0.002, (f["settling_time_s"], d["settling_time_s"])
assert worst < 1e-3, worst
print("relative difference of rms/max joint error and peak torque %.1e (bound 1e-3); settling %.3f vs %.3f s"
      % (worst, f["settling_time_s"], d["settling_time_s"]))' "$tmp/full_fixed/metrics.json" "$tmp/full_double/metrics.json"

if expect_ok "repeat" sil "$scen/rrr3_js_full.yaml" -o "$tmp/full_again"; then
    if cmp -s "$tmp/full_fixed/log.csv" "$tmp/full_again/log.csv"; then
        pass "deterministic: a second fixed-point run writes the same log.csv bit for bit"
    else
        fail "deterministic: the logs of two identical runs differ"
    fi
fi

check_py "log.csv columns and tau_raw" '
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
cols = ["t"] + [p + str(i) for p in ("q", "qd", "q_des", "qd_des", "tau", "tau_raw") for i in (1, 2, 3)] + \
       ["x", "y", "z", "x_des", "y_des", "z_des", "e_norm", "state", "fault"]
assert list(rows[0].keys()) == cols, list(rows[0].keys())
assert len(rows) == 3000, len(rows)
for r in rows[:50]:
    for i in (1, 2, 3):
        b = float(r["tau%d" % i])  # printed with 9 significant digits
        assert abs(int(r["tau_raw%d" % i]) / 65536.0 - b) <= 1e-8 * max(1.0, abs(b))
assert rows[-1]["state"] == "run" and all(r["fault"] == "0" for r in rows)
print("%d rows, %d columns; tau = tau_raw / 65536" % (len(rows), len(cols)))' "$tmp/full_fixed/log.csv"

# --substeps: the plant's steps per tick for one run, recorded in metrics.json.
# Fewer are a first-order (ODE semi-implicit Euler) approximation of more:
# 1 and 4 substeps must both stay near 16, 4 nearer than 1.
for n in 1 16; do
    if expect_ok "--substeps $n" sil "$scen/rrr3_js_full.yaml" -o "$tmp/sub_$n" --substeps $n; then
        if grep -q "plant: $n substep(s) per tick (--substeps; the scenario's: 4)" "$tmp/out"; then
            pass "--substeps $n: the run says so: $(grep -m1 'plant:' "$tmp/out")"
        else
            fail "--substeps $n: no note of it in the summary" "$(cat "$tmp/out")"
        fi
    fi
done
check_py "--substeps: recorded and convergent (rrr3_js_full)" '
import csv, json, sys
m = {n: json.load(open(sys.argv[i])) for n, i in ((1, 1), (4, 2), (16, 3))}
assert [m[n]["plant_substeps"] for n in (1, 4, 16)] == [1, 4, 16], [m[n]["plant_substeps"] for n in (1, 4, 16)]
logs = {n: list(csv.DictReader(open(sys.argv[i]))) for n, i in ((1, 4), (4, 5), (16, 6))}
cols = ["q1", "q2", "q3"]
dev = {n: max(abs(float(a[c]) - float(b[c])) for a, b in zip(logs[n], logs[16]) for c in cols) for n in (1, 4)}
assert dev[4] < dev[1] < 0.2, dev
settle = {n: m[n]["settling_time_s"] for n in (1, 4, 16)}
assert abs(settle[4] - settle[16]) < abs(settle[1] - settle[16]) < 0.05, settle
print("max |q - q(16 substeps)|: 1 substep %.4f rad, 4: %.4f rad; settling 1/4/16: %.4f/%.4f/%.4f s"
      % (dev[1], dev[4], settle[1], settle[4], settle[16]))' "$tmp/sub_1/metrics.json" "$tmp/full_fixed/metrics.json" \
    "$tmp/sub_16/metrics.json" "$tmp/sub_1/log.csv" "$tmp/full_fixed/log.csv" "$tmp/sub_16/log.csv"

for s in rrr3_js_gravity rrr3_js_decentral omni3_js_id omni3_js_id_load planar2_pdg_setpoint rrr3_js_move_scurve \
    rrr3_os_a rrr3_os_vlimit omni3_impedance_over omni3_os_traj_id iiwa14_os_circle_trap iiwa14_clik_line_trap; do
    if expect_ok "$s" sil "$scen/$s.yaml" -o "$tmp/$s"; then
        if grep -q "expect: [0-9]* passed, 0 failed" "$tmp/out"; then
            pass "$s: $(head -c 160 "$tmp/out")"
        else
            fail "$s: an expectation failed" "$(cat "$tmp/out")"
        fi
    fi
done

# --- errors ------------------------------------------------------------------
mkdir -p "$tmp/w"
# Link faults run in SIL too (the session of tauq pil): 20 SENSOR frames dropped latch
# comm_loss, and link.json holds what the host dropped and what the firmware counted.
if expect_ok "frame_drop in SIL" sil "$scen/faults_link/rrr3_frame_drop.yaml" -o "$tmp/drop"; then
    check_py "frame_drop: link.json counts" '
import json, sys
l = json.load(open(sys.argv[1])); m = json.load(open(sys.argv[2]))
assert l["injected"]["dropped"] == 20, l
assert l["firmware"]["seq_lost"] == 20 and l["firmware"]["seq_gaps"] == 1, l
assert "comm_loss" in m["faults"], m["faults"]
print("dropped 20, the firmware lost 20 in 1 gap, comm_loss latched")' "$tmp/drop/link.json" "$tmp/drop/metrics.json"
fi
# The reference plant (plant.engine / --plant): seed 001's step meets its expectations on it too.
if expect_ok "--plant reference" sil "$scen/rrr3_js_full.yaml" -o "$tmp/ref" --plant reference; then
    if grep -q "expect: [0-9]* passed, 0 failed" "$tmp/out" && grep -q "plant: reference" "$tmp/out"; then
        pass "--plant reference: $(tail -n 1 "$tmp/out" | head -c 160)"
    else
        fail "--plant reference: summary" "$(cat "$tmp/out")"
    fi
fi
expect_error "bad --plant" "--plant: 'bullet' is not one of ode, reference" sil "$scen/rrr3_js_full.yaml" -o "$tmp/w/plant" --plant bullet
expect_error "missing file" "cannot open" sil "$tmp/none.yaml" -o "$tmp/w/none"
printf 'robot: iiwa14\nduration_s: 1\ninitial: {q: [0, 0.6, 0, -1.2, 0, 0.9, 0]}\ncontroller: {kind: impedance, wn: 10, zeta: 1}\nreference: {kind: step, ee: [0.5, 0, 0.6]}\n' >"$tmp/imp7.yaml"
expect_error "controller not for this arm" "impedance runs on 3-joint arms" sil "$tmp/imp7.yaml" -o "$tmp/w/imp7"
expect_error "bad scalar" "--scalar" sil "$scen/rrr3_js_full.yaml" -o "$tmp/w/bad" --scalar half
expect_error "--substeps 0" "substeps.*1.*1000" sil "$scen/rrr3_js_full.yaml" -o "$tmp/w/sub0" --substeps 0
expect_error "--substeps 1001" "substeps.*1.*1000" sil "$scen/rrr3_js_full.yaml" -o "$tmp/w/sub1001" --substeps 1001
printf 'robot: rrr3\nduration_s: 1\ninitial: {q: [0, 0, 0]}\ncontroller: {kind: pd, kp: 10, kd: 1}\nreference: {kind: step, q: [0, 0, 9]}\n' >"$tmp/limits.yaml"
expect_error "step outside the joint limits" "limits|outside" sil "$tmp/limits.yaml" -o "$tmp/w/limits"
if [ -z "$(ls -A "$tmp/w")" ]; then
    pass "failed runs wrote nothing"
else
    fail "failed runs left files" "$(ls -R "$tmp/w")"
fi

finish
