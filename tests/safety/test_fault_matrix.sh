#!/usr/bin/env bash
# The fault matrix (docs/safety.md): every injected fault on rrr3, omni3 and
# iiwa14 in SIL must be detected with its code within the scenario's tick
# budget, end in FAULT with no torque beyond its limit. The scenario files must
# be the ones host/tools/gen_fault_scenarios.py writes.
#   TAUQ=build/host/bin/tauq tests/safety/test_fault_matrix.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
tauq=${TAUQ:-$root/build/host/bin/tauq}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
python3 "$root/host/tools/gen_fault_scenarios.py" --check
"$tauq" suite "$root/host/scenarios/faults" -o "$out"
python3 "$root/tests/safety/fault_matrix.py" --sil "$out"
