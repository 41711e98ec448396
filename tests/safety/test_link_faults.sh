#!/usr/bin/env bash
# Link faults in PIL (docs/safety.md): every scenario of host/scenarios/faults_link
# through the Cortex-M3 image in QEMU must meet its expect: bounds (20 SENSOR
# frames dropped, corrupted or late: comm_loss and a category-1 stop;
# duplicated: no fault) and the image's counters must account for every frame
# the host dropped, corrupted or duplicated; SIL, given the same link faults,
# must give the same tau_raw on every tick and the same link counters; a
# duplicated-frame run must be bit-identical to SIL without the fault; a 4-frame drop (inside the 5 ms comm timeout) is ridden
# through; and a core too slow for the rate (QEMU -icount shift=9, 2 M
# instructions/s of virtual time: rrr3's 4.2k-instruction tick takes
# 2.1 ms) latches the deadline fault.
#   TAUQ=build/host/bin/tauq tests/safety/test_link_faults.sh [--out DIR]
set -uo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
tauq=${TAUQ:-$root/build/host/bin/tauq}
out=""
[[ ${1:-} == --out ]] && out=$2
if [[ -z $out ]]; then
    out=$(mktemp -d)
    trap 'rm -rf "$out"' EXIT
fi
mkdir -p "$out" || exit 2
failed=0
check() {  # name, command...: runs it, prints ok/FAIL with its last line
    local name=$1; shift
    if "$@" >"$out/$name.txt" 2>&1; then
        echo "ok   $name: $(tail -n 1 "$out/$name.txt")"
    else
        echo "FAIL $name"; sed 's/^/    /' "$out/$name.txt"; failed=1
    fi
}
python3 "$root/host/tools/gen_fault_scenarios.py" --check || failed=1

# 1. The matrix: each run's expect: bounds (tauq pil exits 1 on a failed bound).
for f in "$root"/host/scenarios/faults_link/*.yaml; do
    name=$(basename "$f" .yaml)
    check "$name" "$tauq" pil "$f" -o "$out/$name"
done
check table python3 "$root/tests/safety/fault_matrix.py" --pil "$out"
# Nothing lost silently: the image's own counters (STATUS) against what the host did.
check counters python3 "$root/tests/safety/check_link_counts.py" "$out"

# 1b. SIL runs the same link faults through the same session: tau_raw on every
# tick (so each fault latches on the same tick) and the link counters as PIL's.
check sil.same_as_pil env TAUQ="$tauq" "$root/tests/target/pil_vs_sil.sh" --pil-from "$out" --out "$out/sil" \
    "$root"/host/scenarios/faults_link/*.yaml

# 2. Duplicates leave no trace: tau_raw as in SIL without the fault, every tick.
check duplicate.bitexact env TAUQ="$tauq" "$root/tests/target/pil_vs_sil.sh" --without-faults --out "$out/bitexact" \
    "$root/host/scenarios/faults_link/rrr3_frame_duplicate.yaml"

# 3. Ride-through: 4 frames lost (5 ticks between samples) is no fault.
sed -e 's/name: rrr3_frame_drop/name: rrr3_frame_drop_4/' -e 's/params: {frames: 20}/params: {frames: 4}/' \
    -e '/^expect:/,$d' "$root/host/scenarios/faults_link/rrr3_frame_drop.yaml" >"$out/rrr3_frame_drop_4.yaml"
printf 'expect:\n  faults: {none: true}\n  final_state: run\n' >>"$out/rrr3_frame_drop_4.yaml"
check ride_through "$tauq" pil "$out/rrr3_frame_drop_4.yaml" -o "$out/rrr3_frame_drop_4"

# 4. Deadline: rrr3's ~9.7k-instruction tick takes 1.24 ms at 128 ns per instruction.
deadline() {
    "$tauq" pil "$root/host/scenarios/rrr3_js_full.yaml" --duration 0.05 --icount-shift 9 -o "$out/deadline" || return 1
    python3 - "$out/deadline/metrics.json" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
print("latched:", m["faults"], "final state:", m["final_state"])
sys.exit(0 if "deadline" in m["faults"] and m["final_state"] in ("stopping", "fault") else 1)
PY
}
check deadline deadline
exit $failed
