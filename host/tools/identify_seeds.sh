#!/usr/bin/env bash
# `make identify-seeds` (docs/identification.md): the identification seed
# experiments of issue 24, end to end, into OUT (default out/identify):
#   1. pass 1, per robot (rrr3, omni3, iiwa14): the excitation run and a
#      held-out run (host/scenarios/identify/ROBOT_excite*.yaml: computed
#      torque on the robot file's model, no friction compensation) through
#      `tauq sil`; `tauq identify` on the excitation log, validated on the
#      held-out one, compared with the plant (--truth-scenario); noise-free,
#      then again with the q an encoder of 2^20 counts and 0.5 counts of
#      noise reports;
#   2. pass 2: the noisy pass-1 model (copied to ROBOT_identified_pass1.urdf;
#      its friction written into the marked `friction:` line of
#      ROBOT_excite*_pass2.yaml with the band below) as the controller's
#      model, compensating friction at the reference velocity, on excitations
#      that cross zero speed at the period boundaries; the plant keeps the
#      true arm; identified again (--band the same), noise-free and noisy;
#   3. pass 2's noise-free identified URDF copied to
#      host/scenarios/identify/ROBOT_identified.urdf (what the (b) scenarios
#      use as the firmware's model);
#   4. the control comparisons (a) no friction model, (b) identified,
#      (c) exact: iiwa14 on seed 000's circle (joint space, operational space),
#      omni3 on seed 002's waypoints and line; a table of the identifications
#      (validation over the moving and over all samples) and one of the
#      control metrics.
# Needs build/host/bin/tauq (make). A few minutes.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
tauq=${TAUQ:-$root/build/host/bin/tauq}
out=${OUT:-$root/out/identify}
dir=$root/host/scenarios/identify
mkdir -p "$out"

# rad/s: the Coulomb band of pass 2's compensation and identification: a joint
# inside it is compensated less than its Coulomb friction and sticks
# (docs/identification.md, "Pass 2").
band=0.0003
noisy=(--encoder-counts 1048576 --encoder-noise 0.5)
ids=()
# run_pass ROBOT PASS SUFFIX [tauq identify options]: the excitation and held-out runs of
# ROBOT_excite$SUFFIX.yaml and ROBOT_excite_check$SUFFIX.yaml, then `tauq identify` noise-free
# (into ROBOT_identified$SUFFIX) and noisy (ROBOT_identified${SUFFIX}_noisy).
run_pass() {
    local robot=$1 pass=$2 sfx=$3 run
    shift 3
    for run in excite excite_check; do
        echo "== $pass: tauq sil ${robot}_$run$sfx"
        "$tauq" sil "$dir/${robot}_$run$sfx.yaml" -o "$out/${robot}_$run$sfx"
    done
    local id=("$tauq" identify "$out/${robot}_excite$sfx/log.csv" --robot "$robot" "$@"
              --validate "$out/${robot}_excite_check$sfx/log.csv" --truth-scenario "$dir/${robot}_excite$sfx.yaml")
    echo "== $pass: tauq identify $robot (noise-free)"
    "${id[@]}" -o "$out/${robot}_identified$sfx"
    echo "== $pass: tauq identify $robot (2^20-count encoders, 0.5 counts of noise)"
    "${id[@]}" "${noisy[@]}" -o "$out/${robot}_identified${sfx}_noisy"
    ids+=("$out/${robot}_identified$sfx" "$out/${robot}_identified${sfx}_noisy")
}
for robot in rrr3 omni3 iiwa14; do
    run_pass "$robot" "pass 1" ""
    # Pass 2's controller model: the noisy pass-1 identification (inertials in the URDF; friction with offsets and band).
    cp "$out/${robot}_identified_noisy/identified.urdf" "$dir/${robot}_identified_pass1.urdf"
    /usr/bin/python3 - "$out/${robot}_identified_noisy/identified.json" "$band" \
        "$dir/${robot}_excite_pass2.yaml" "$dir/${robot}_excite_check_pass2.yaml" <<'EOF'
import json, re, sys
fr = json.load(open(sys.argv[1]))["friction"]
values = lambda k: "[" + ", ".join("%.9g" % j[k] for j in fr) + "]"
line = ("  friction: {viscous: %s, coulomb: %s, offset: %s, band: %s}  # pass 1's identified friction: "
        "make identify-seeds rewrites this line" % (values("viscous"), values("coulomb"), values("offset"), sys.argv[2]))
for path in sys.argv[3:]:
    text = open(path).read()
    new, count = re.subn(r"^  friction: \{.*# pass 1's identified friction.*$", lambda m: line, text, count=1, flags=re.M)
    if count != 1:
        sys.exit(path + ": no `friction:` line marked \"pass 1's identified friction\" to rewrite")
    open(path, "w").write(new)
EOF
    run_pass "$robot" "pass 2" _pass2 --band "$band"
    if [ "$robot" != rrr3 ]; then cp "$out/${robot}_identified_pass2/identified.urdf" "$dir/${robot}_identified.urdf"; fi
done
/usr/bin/python3 - "${ids[@]}" <<'EOF'
import json, os, sys
print("\n| identification | inertial base params (worst) | friction (worst) | validation, moving (worst joint) | all samples (worst joint) | all samples per joint (%) |")
print("|---|---|---|---|---|---|")
for d in sys.argv[1:]:
    j = json.load(open(os.path.join(d, "identified.json")))
    inertial = max(p["relative_error"] for p in j["base_parameters"] if not p["expression"].startswith(("fv_", "fc_", "fo_")))
    friction = max(abs(f[k] - f[k + "_true"]) / f[k + "_true"] for f in j["friction"] for k in ("viscous", "coulomb")
                   if f[k + "_true"] > 0)
    v = j["validation"]
    moving = [100 * e / t for e, t in zip(v["rms_error"], v["rms_torque"])]
    every = [100 * e / t for e, t in zip(v["rms_error_all_samples"], v["rms_torque_all_samples"])]
    print("| %s | %.2f %% | %.2f %% | %.2f %% (%d) | %.2f %% (%d) | %s |" % (
        os.path.basename(d), 100 * inertial, 100 * friction, max(moving), 1 + moving.index(max(moving)), max(every),
        1 + every.index(max(every)), ", ".join("%.2f" % e for e in every)))
EOF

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
