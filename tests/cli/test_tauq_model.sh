#!/usr/bin/env bash
# Tests of `tauq model` (host/cli/model_command.cpp) through the built binary:
# rrr3's mass matrix and gravity against the closed form of seed 001, the
# fixed-point and float paths against double, the error paths (exit 2, empty
# stdout, a message naming the problem on stderr), --help / --version and
# the table output. One line per check, then "N passed, M failed"; exits
# non-zero if any check failed.
#   tests/cli/test_tauq_model.sh            (uses build/host/bin/tauq)
#   TAUQ=/path/to/tauq tests/cli/test_tauq_model.sh
set -euo pipefail

NAME=test_tauq_model
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"

Q=0,0.7853981633974483,-1.5707963267948966

# --- rrr3 against seed 001's closed form --------------------------------------
closed_form='
import json, math, sys
d = json.load(open(sys.argv[1]))
q = [0.0, 0.7853981633974483, -1.5707963267948966]
m, L, g = 10.0, 1.0, 9.81
mL2 = m * L * L
Ia, Ib = mL2 / 12, m * (0.1 * L) ** 2
c2, s2, c3 = math.cos(q[1]), math.sin(q[1]), math.cos(q[2])
c23, s23 = math.cos(q[1] + q[2]), math.sin(q[1] + q[2])
D = [[0.0] * 3 for _ in range(3)]
D[0][0] = (0.25 * mL2 * c2**2 + 0.25 * mL2 * (c23 + 2 * c2) ** 2 + Ib + Ia * (c2**2 + c23**2)
           + Ib * (s2**2 + s23**2))
D[1][1] = 1.5 * mL2 + mL2 * c3 + 2 * Ia
D[1][2] = D[2][1] = 0.25 * mL2 + 0.5 * mL2 * c3 + Ia
D[2][2] = 0.25 * mL2 + Ia
G = [0.0, 0.5 * m * g * L * (3 * c2 + c23), 0.5 * m * g * L * c23]
keys = ["dof", "robot", "scalar", "ee_position", "ee_rotation", "jacobian", "mass_matrix", "gravity",
        "coriolis", "tau", "jdot_qdot"]
missing = [k for k in keys if k not in d]
assert not missing, "missing keys %s" % missing
assert d["dof"] == 3 and d["robot"] == "rrr3" and d["scalar"] == "double", (d["dof"], d["robot"], d["scalar"])
assert len(d["ee_position"]) == 3 and [len(r) for r in d["ee_rotation"]] == [3] * 3
assert [len(r) for r in d["jacobian"]] == [3] * 6 and len(d["jdot_qdot"]) == 6
M = d["mass_matrix"]
assert [len(r) for r in M] == [3] * 3
errM = max(abs(M[i][j] - D[i][j]) for i in range(3) for j in range(3))
errG = max(abs(d["gravity"][i] - G[i]) for i in range(3))
assert errM <= 1e-12, "mass matrix off by %.3g (got %s, closed form %s)" % (errM, M, D)
assert errG <= 1e-12, "gravity off by %.3g (got %s, closed form %s)" % (errG, d["gravity"], G)
# q = (0, 45 deg, -90 deg): the end effector is at (sqrt 2, 0, 1).
ee = [math.sqrt(2), 0.0, 1.0]
errP = max(abs(d["ee_position"][i] - ee[i]) for i in range(3))
assert errP <= 1e-12, "ee_position %s, expected %s" % (d["ee_position"], ee)
assert d["coriolis"] == [0, 0, 0] and d["jdot_qdot"] == [0] * 6, "at rest: coriolis and jdot_qdot must be 0"
print("max |M - D| %.2g, max |g - G| %.2g, |ee - (sqrt2, 0, 1)| %.2g" % (errM, errG, errP))
'
if expect_ok "rrr3 --json" model rrr3 --q "$Q" --json; then
    cp "$tmp/out" "$tmp/double.json"
    check_py "rrr3 --json: one JSON object, mass matrix and gravity = seed 001 closed form (1e-12)" \
        "$closed_form" "$tmp/double.json"
fi

# A second state with velocities and accelerations: tau = M qdd + C qd + g,
# and M symmetric positive definite.
consistency='
import json, sys
d = json.load(open(sys.argv[1]))
qdd = [float(x) for x in sys.argv[2].split(",")]
M, n = d["mass_matrix"], d["dof"]
res = max(abs(d["tau"][i] - sum(M[i][j] * qdd[j] for j in range(n)) - d["coriolis"][i] - d["gravity"][i])
          for i in range(n))
asym = max(abs(M[i][j] - M[j][i]) for i in range(n) for j in range(n))
assert res <= 1e-9, "tau - (M qdd + C qd + g) = %.3g" % res
assert asym == 0, "mass matrix not symmetric (%.3g)" % asym
assert any(abs(c) > 1e-6 for c in d["coriolis"]), "coriolis is zero at qd != 0"
print("max |tau - (M qdd + c + g)| %.2g" % res)
'
QD=0.3,-0.5,1.2
QDD=-1,2,0.5
if expect_ok "rrr3 --qd --qdd --json" model rrr3 --q 0.4,-0.3,1.1 --qd "$QD" --qdd "$QDD" --json; then
    check_py "rrr3 with --qd/--qdd: tau = M qdd + coriolis + gravity" "$consistency" "$tmp/out" "$QDD"
fi

# --- fixed point and float against double ------------------------------------
versus='
import json, math, sys
f, d = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
scalar, tol = sys.argv[3], float(sys.argv[4])
assert f["scalar"] == scalar, f["scalar"]
if scalar == "fixed":
    assert f.get("saturated") is False, "saturated: %r" % f.get("saturated")
else:
    assert "saturated" not in f
norm = math.sqrt(sum(x * x for x in d["gravity"]))
err = math.sqrt(sum((a - b) ** 2 for a, b in zip(f["gravity"], d["gravity"]))) / norm
worst = max(abs(a - b) / abs(b) for a, b in zip(f["gravity"], d["gravity"]) if abs(b) > 1e-6 * norm)
assert err <= tol and worst <= tol, "gravity relative error %.3g (worst component %.3g) > %g" % (err, worst, tol)
print("gravity relative error %.2g (worst component %.2g), saturated %s" % (err, worst, f.get("saturated", "-")))
'
if expect_ok "rrr3 --scalar fixed --json" model rrr3 --q "$Q" --scalar fixed --json && [ -s "$tmp/double.json" ]; then
    cp "$tmp/out" "$tmp/fixed.json"
    check_py "rrr3 --scalar fixed: gravity within 1e-3 relative of double, \"saturated\": false" \
        "$versus" "$tmp/fixed.json" "$tmp/double.json" fixed 1e-3
fi
if expect_ok "rrr3 --scalar float --json" model rrr3 --q "$Q" --scalar float --json && [ -s "$tmp/double.json" ]; then
    cp "$tmp/out" "$tmp/float.json"
    check_py "rrr3 --scalar float: gravity within 1e-5 relative of double" \
        "$versus" "$tmp/float.json" "$tmp/double.json" float 1e-5
fi

# Saturation is reported: joint rates far beyond Q16.16 products.
if expect_ok "iiwa14 --scalar fixed, huge qd" model iiwa14 --q 0,0.5,0,-1,0,0.5,0 --qd 3000,3000,3000,3000,3000,3000,3000 \
    --scalar fixed --json; then
    check_py "iiwa14 --scalar fixed with qd = 3000 rad/s: \"saturated\": true" '
import json, sys
d = json.load(open(sys.argv[1]))
assert d["saturated"] is True, d.get("saturated")
print("saturated true")' "$tmp/out"
fi

# --- every built-in robot, every scalar (dispatch N = 2, 3, 4, 7) -------------
mid_q='
import sys, xml.etree.ElementTree as ET
qs = []
for j in ET.parse(sys.argv[1]).getroot().iter("joint"):
    if j.get("type") in ("revolute", "prismatic"):
        lim = j.find("limit")
        lo, hi = float(lim.get("lower")), float(lim.get("upper"))
        qs.append(lo + 0.37 * (hi - lo))
    elif j.get("type") == "continuous":
        qs.append(0.3)
print(",".join(repr(x) for x in qs))
'
shape='
import json, sys
d = json.load(open(sys.argv[1]))
n = d["dof"]
assert n == int(sys.argv[2]), "dof %d, expected %s" % (n, sys.argv[2])
assert d["robot"] == sys.argv[3] and d["scalar"] == sys.argv[4]
assert [len(r) for r in d["jacobian"]] == [n] * 6 and [len(r) for r in d["mass_matrix"]] == [n] * n
assert len(d["gravity"]) == len(d["coriolis"]) == len(d["tau"]) == n and len(d["jdot_qdot"]) == 6
if sys.argv[4] == "fixed":
    assert d["saturated"] is False
print("dof %d, shapes ok" % n)
'
for robot in rrr3 planar2 rprp4 omni3 iiwa14; do
    q=$("$py" - "$root/plant/robots/$robot.urdf" <<<"$mid_q")
    n=$(awk -F, '{print NF}' <<<"$q")
    for scalar in double float fixed; do
        if expect_ok "$robot --scalar $scalar" model "$robot" --q "$q" --qd "$q" --scalar "$scalar" --json; then
            check_py "$robot --scalar $scalar --json" "$shape" "$tmp/out" "$n" "$robot" "$scalar"
        fi
    done
done

# A URDF path gives the same numbers as the built-in name.
if expect_ok "rrr3 by path" model "$root/plant/robots/rrr3.urdf" --q "$Q" --json && [ -s "$tmp/double.json" ]; then
    if cmp -s "$tmp/out" "$tmp/double.json"; then pass "ROBOT as a URDF path = the built-in name"; else
        fail "ROBOT as a URDF path differs from the built-in name" "$(diff "$tmp/out" "$tmp/double.json" | head)"; fi
fi
# TAUQ_ROBOTS_DIR overrides the directory of the built-ins.
mkdir -p "$tmp/robots"
cp "$root/plant/robots/rrr3.urdf" "$tmp/robots/rrr3.urdf"
if TAUQ_ROBOTS_DIR=$tmp/robots expect_ok "TAUQ_ROBOTS_DIR" model rrr3 --q "$Q" --json && [ -s "$tmp/double.json" ]; then
    if cmp -s "$tmp/out" "$tmp/double.json"; then pass "TAUQ_ROBOTS_DIR: built-in read from there"; else
        fail "TAUQ_ROBOTS_DIR: output differs"; fi
fi

# --- errors: exit 2, nothing on stdout, the problem named on stderr ----------
expect_error "wrong count (iiwa14, 3 values)" "--q expects 7 values for iiwa14, got 3" model iiwa14 --q 0,0,0
expect_error "wrong count (rrr3, 4 values)" "--q expects 3 values for rrr3, got 4" model rrr3 --q 0,0,0,0
expect_error "wrong count --qd" "--qd expects 3 values for rrr3, got 2" model rrr3 --q "$Q" --qd 1,2
expect_error "wrong count --qdd" "--qdd expects 3 values for rrr3, got 1" model rrr3 --q "$Q" --qdd 1
expect_error "non-numeric value" "'abc' is not a number" model rrr3 --q 0,abc,0
expect_error "non-numeric value (trailing junk)" "'0.5rad' is not a number" model rrr3 --q 0,0.5rad,0
expect_error "non-numeric --qd" "--qd: value 3 .*'x' is not a number" model rrr3 --q "$Q" --qd 0,0,x
expect_error "empty value" "value 2 .* is empty" model rrr3 --q 0,,0
expect_error "non-finite value" "'inf' is not a finite number" model rrr3 --q 0,inf,0
expect_error "position above the upper limit" "joint 2 \(rrr3_joint_2\) = 7 rad is outside its position limits" \
    model rrr3 --q 0,7,0
expect_error "position below the lower limit (prismatic)" "rprp4_joint_2\) = 0 m is outside its position limits \[0.1, 1\] m" \
    model rprp4 --q 0,0,0,0.5
expect_error "unknown robot" "unknown robot 'nosuchbot'.*rrr3, planar2, rprp4, omni3, iiwa14" model nosuchbot --q 0
printf '<?xml version="1.0"?>\n<robot name="broken">\n  <link name="a">\n' >"$tmp/broken.urdf"
expect_error "malformed URDF file" "broken.urdf: not a valid URDF" model "$tmp/broken.urdf" --q 0
cat >"$tmp/nomass.urdf" <<'EOF'
<?xml version="1.0"?>
<robot name="nomass">
  <link name="base"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
  <link name="l1"/>
</robot>
EOF
expect_error "URDF a chain cannot use (massless link)" "nomass.urdf:[0-9]+: link 'l1'.*mass" model "$tmp/nomass.urdf" --q 0
TAUQ_ROBOTS_DIR=$tmp/empty expect_error "built-in missing from TAUQ_ROBOTS_DIR" "built-in robot 'iiwa14'.*not found" \
    model iiwa14 --q 0,0,0,0,0,0,0
expect_error "bad --scalar" "--scalar" model rrr3 --q "$Q" --scalar long
expect_error "missing --q" "--q is required" model rrr3
expect_error "missing ROBOT" "ROBOT is required" model --q 0
expect_error "no command" "a command is required \(commands: model[,)]"
expect_error "unknown command" "unknown command 'frobnicate' \(commands: model[,)]" frobnicate

# --- help, version, table ----------------------------------------------------
if expect_ok "tauq --help" --help && grep -q "model" "$tmp/out"; then pass "tauq --help: exit 0, lists model"; else
    fail "tauq --help does not list model"; fi
if expect_ok "tauq model --help" model --help && grep -q "TAUQ_ROBOTS_DIR" "$tmp/out" && grep -q -- "--scalar" "$tmp/out"; then
    pass "tauq model --help: exit 0, options and where built-in robots are looked up"
else
    fail "tauq model --help: incomplete" "$(cat "$tmp/out")"
fi
if expect_ok "tauq --version" --version && [ "$(cat "$tmp/out")" = "tauq 0.1.0" ]; then pass "tauq --version: tauq 0.1.0"; else
    fail "tauq --version: '$(cat "$tmp/out")'"; fi
if expect_ok "rrr3 table" model rrr3 --q "$Q" --qd 0.1,0.2,0.3; then
    missing=""
    for heading in "mass matrix M(q), kg·m²" "jacobian J(q)" "end-effector position, m" "end-effector rotation" \
        "joint forces, N·m" "gravity" "coriolis" "tau" "J̇q̇"; do
        grep -qF -- "$heading" "$tmp/out" || missing+=" '$heading'"
    done
    if [ -z "$missing" ]; then pass "rrr3 table: headings with units (mass matrix M(q), kg·m², ...)"; else
        fail "rrr3 table: missing$missing" "$(cat "$tmp/out")"; fi
fi
if expect_ok "rprp4 table" model rprp4 --q 0.3,0.5,-0.2,0.4; then
    if grep -qF "kg between prismatic joints" "$tmp/out" && grep -qF "(N for prismatic joints)" "$tmp/out"; then
        pass "rprp4 table: prismatic units (m, N, kg) named"
    else
        fail "rprp4 table: prismatic units missing" "$(cat "$tmp/out")"
    fi
fi
if expect_ok "rrr3 fixed table" model rrr3 --q "$Q" --scalar fixed && grep -qF "fixed-point saturation: no" "$tmp/out"; then
    pass "rrr3 fixed table: reports 'fixed-point saturation: no'"
else
    fail "rrr3 fixed table: no saturation line" "$(head -5 "$tmp/out")"
fi

finish
