#!/usr/bin/env bash
# Model mismatch through `tauq sil` (plant.robot, plant.perturb; host/scenario/
# plant_mismatch.hpp, host/runner/run_plant.cpp): rrr3 held at q = 0 by
# PD + the firmware's (nominal) gravity, kp = 10^4 N·m/rad, double. The
# plant's extra gravity torque Δg is what the PD must supply, so the arm
# settles at q = −Δg / kp (closed form at q = 0, links horizontal, m = 10 kg,
# L = 1 m, COM at L/2):
#   link 3 mass × 1.2:      Δg2 = 0.2·m·g·1.5 L, Δg3 = 0.2·m·g·0.5 L
#   link 3 COM + 0.1 m x:   Δg2 = Δg3 = m·g·0.1
#   plant.robot = an rrr3 URDF with link 3 at 12 kg: the same as mass × 1.2, bit for bit.
# The firmware sees q through 2^20-count encoders, so the arm comes to rest
# within one count (6.0 µrad) of the closed form; the tolerance is that.
#   TAUQ=/path/to/tauq tests/cli/test_tauq_mismatch.sh
set -euo pipefail

NAME=test_tauq_mismatch
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"

scenario() {  # FILE PLANT-SECTION
    cat >"$1" <<YAML
robot: rrr3
duration_s: 2
scalar: double
initial: {q: [0, 0, 0]}
controller: {kind: pd_gravity, kp: 10000, kd: 400}
reference: {kind: step, q: [0, 0, 0]}
sensors: {kind: ideal}
$2
YAML
}
awk '/<mass value="10"\/>/ && ++n == 3 { sub(/"10"/, "\"12\"") } { print }' "$root/plant/robots/rrr3.urdf" >"$tmp/rrr3_heavy.urdf"
grep -c 'mass value="12"' "$tmp/rrr3_heavy.urdf" | grep -qx 1 || { echo "test bug: the URDF edit"; exit 1; }

scenario "$tmp/mass.yaml" "plant: {perturb: {mass_scale: [1, 1, 1.2]}}"
scenario "$tmp/com.yaml" "plant: {perturb: {com_offset: [[0, 0, 0], [0, 0, 0], [0.1, 0, 0]]}}"
scenario "$tmp/robot.yaml" "plant: {robot: rrr3_heavy.urdf}"
scenario "$tmp/nominal.yaml" ""
for c in mass com robot nominal; do
    expect_ok "sil $c" sil "$tmp/$c.yaml" -o "$tmp/$c" >/dev/null && pass "sil $c runs"
done

check_py "settled sag = -Δg/kp" '
import csv, math, sys
g, m, kp = 9.81, 10.0, 1e4
want = {"mass": (0.2*m*g*1.5/kp, 0.2*m*g*0.5/kp), "com": (m*g*0.1/kp, m*g*0.1/kp), "nominal": (0.0, 0.0)}
out = []
for case, (d2, d3) in want.items():
    rows = list(csv.DictReader(open(sys.argv[1] + "/" + case + "/log.csv")))
    q2, q3 = float(rows[-1]["q2"]), float(rows[-1]["q3"])
    for got, w in ((q2, -d2), (q3, -d3)):
        assert abs(got - w) <= 2 * math.pi / 2**20, (case, got, w)
    out.append("%s q2 %.4e (closed form %.4e) q3 %.4e (%.4e)" % (case, q2, -d2, q3, -d3))
print("; ".join(out))' "$tmp"

if cmp -s <(cut -d, -f1-7 "$tmp/mass/log.csv") <(cut -d, -f1-7 "$tmp/robot/log.csv"); then
    pass "plant.robot (link 3 at 12 kg) and mass_scale 1.2: identical q, qd columns"
else
    fail "plant.robot vs mass_scale logs differ" "$(diff <(cut -d, -f1-7 "$tmp/mass/log.csv") <(cut -d, -f1-7 "$tmp/robot/log.csv") | head -5)"
fi

scenario "$tmp/bad.yaml" "plant: {perturb: {inertia_scale: [1, -1, 1]}}"
expect_error "negative inertia scale" "bad.yaml:8:.*plant.perturb.inertia_scale\[1\].*greater than 0" sil "$tmp/bad.yaml" -o "$tmp/bad"
[ ! -e "$tmp/bad" ] && pass "nothing written for a bad scenario" || fail "a bad scenario wrote $tmp/bad"
scenario "$tmp/bad2.yaml" "plant: {robot: planar2}"
expect_error "plant.robot with other joints" "bad2.yaml:8:.*plant.robot.*2 movable joints" scenario check "$tmp/bad2.yaml"

finish
