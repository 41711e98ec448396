#!/usr/bin/env bash
# `make identify-seeds` (docs/identification.md): the identification seed
# experiments of issue 24, end to end, into OUT (default out/identify):
#   1. per robot (rrr3, omni3, iiwa14): the excitation run and a held-out
#      run (host/scenarios/identify/ROBOT_excite*.yaml) through `tauq sil`;
#   2. `tauq identify` on the excitation log, validated on the held-out one,
#      compared with the plant (--truth-scenario); noise-free, then again
#      with the q an encoder of 2^20 counts and 0.5 counts of noise reports;
#   3. the identified URDF copied to host/scenarios/identify/ROBOT_identified.urdf
#      (what the (b) scenarios use as the firmware's model);
#   4. the control comparisons (a) no friction model, (b) identified,
#      (c) exact: iiwa14 on seed 000's circle (joint space, operational space),
#      omni3 on seed 002's waypoints and line; a table of their metrics.
# Needs build/host/bin/tauq (make). A few minutes.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
tauq=${TAUQ:-$root/build/host/bin/tauq}
out=${OUT:-$root/out/identify}
dir=$root/host/scenarios/identify
mkdir -p "$out"

for robot in rrr3 omni3 iiwa14; do
    for run in excite excite_check; do
        echo "== tauq sil ${robot}_$run"
        "$tauq" sil "$dir/${robot}_$run.yaml" -o "$out/${robot}_$run"
    done
    echo "== tauq identify $robot (noise-free)"
    "$tauq" identify "$out/${robot}_excite/log.csv" --robot "$robot" --validate "$out/${robot}_excite_check/log.csv" \
        --truth-scenario "$dir/${robot}_excite.yaml" -o "$out/${robot}_identified"
    echo "== tauq identify $robot (2^20-count encoders, 0.5 counts of noise)"
    "$tauq" identify "$out/${robot}_excite/log.csv" --robot "$robot" --validate "$out/${robot}_excite_check/log.csv" \
        --truth-scenario "$dir/${robot}_excite.yaml" --encoder-counts 1048576 --encoder-noise 0.5 \
        -o "$out/${robot}_identified_noisy"
    if [ "$robot" != rrr3 ]; then cp "$out/${robot}_identified/identified.urdf" "$dir/${robot}_identified.urdf"; fi
done

runs=()
for s in iiwa14_js_circle_id iiwa14_os_circle_id omni3_js_id omni3_os_id; do
    for v in a b c; do
        echo "== tauq sil ${s}_$v"
        "$tauq" sil "$dir/${s}_$v.yaml" -o "$out/${s}_$v" || true  # no expect: bounds; the table compares
        runs+=("$out/${s}_$v")
    done
done
/usr/bin/python3 - "${runs[@]}" <<'EOF'
import json, os, sys
print("\n| run | rms joint error (rad) | max joint error (rad) | rms EE error (mm) | max EE error (mm) | peak torque (N m) |")
print("|---|---|---|---|---|---|")
for d in sys.argv[1:]:
    m = json.load(open(os.path.join(d, "metrics.json")))
    def v(k, scale=1.0):
        x = m.get(k)
        if isinstance(x, list):
            x = max(x) if x else None
        return "-" if x is None else "%.4g" % (x * scale)
    print("| %s | %s | %s | %s | %s | %s |" % (os.path.basename(d), v("rms_joint_error_rad"), v("max_joint_error_rad"),
          v("rms_ee_error_m", 1e3), v("max_ee_error_m", 1e3), v("peak_torque_nm")))
EOF
