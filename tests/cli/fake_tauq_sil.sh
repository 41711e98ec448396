#!/usr/bin/env bash
# A stand-in for `tauq sil FILE -o DIR [--scalar S]` in the tests of
# `tauq suite` (selected with TAUQ_SIL_COMMAND): writes a canned
# DIR/metrics.json and exits with a status chosen by the scenario file's
# name: fail* -> large errors, exit 1; error* -> a message, exit 2;
# hang* -> sleeps 60 s; nometrics* -> exit 0, writes nothing; anything else
# -> small errors, exit 0. Records its arguments in DIR/args.txt and how many
# runs were under way when it started in DIR/../concurrency.log.
set -euo pipefail

file=$1
[ "$2" = "-o" ] || { echo "fake sil: expected -o, got $2" >&2; exit 2; }
dir=$3
shift 3
scalar=fixed
if [ "${1:-}" = "--scalar" ]; then scalar=$2; fi
name=$(basename "$file" .yaml)
mkdir -p "$dir"
echo "$file -o $dir $*" >"$dir/args.txt"

touch "$dir/running"
trap 'rm -f "$dir/running"' EXIT
shopt -s nullglob
markers=("$dir"/../*/running)
echo "${#markers[@]}" >>"$dir/../concurrency.log"
sleep 0.3

rms=0.001
case $name in
    error*) echo "fake sil: $name: boom" >&2; exit 2 ;;
    hang*) exec sleep 60 ;;
    nometrics*) exit 0 ;;
    fail*) rms=0.5 ;;
esac
cat >"$dir/metrics.json" <<JSON
{
  "scenario": "$name", "robot": "rrr3", "controller": "pd", "scalar": "$scalar",
  "duration_s": 1, "ticks": 1000,
  "rms_joint_error_rad": [$rms, 0.002, 0.003], "max_joint_error_rad": [0.01, 0.02, 0.03],
  "overshoot_pct": [0, 0, 0], "settling_time_s": 0.75,
  "rms_ee_error_m": null, "max_ee_error_m": null, "final_ee_error_m": null,
  "peak_ee_speed_mps": 1.5, "time_to_within_1mm_s": null, "time_to_within_3mm_s": null,
  "peak_torque_nm": [12.5, 3, 1], "torque_saturation_ticks": 0,
  "final_state": "run", "faults": [], "fault_detection_ticks": null, "stopping_distance": [],
  "wall_time_s": 0.005, "real_time_factor": 200
}
JSON
echo "$name: fake sil done"
[ "$rms" = 0.001 ] || exit 1
