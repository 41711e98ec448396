#!/usr/bin/env bash
# Tests of `tauq traj` (host/cli/traj_command.cpp) through the built binary:
# the seed 000 trapezoid and the cubic against their closed forms, a
# synchronized joint move ending exactly on target, the seed circle returning
# to its start, fixed against double, a jerk-limited move from any state to
# any state (start state, target, limits, jerk), and the error paths (exit 2, no CSV, a
# message naming the problem). One line per check, then "N passed, M failed".
#   TAUQ=/path/to/tauq tests/cli/test_tauq_traj.sh
set -euo pipefail

NAME=test_tauq_traj
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"

# --- profiles against the closed forms --------------------------------------
closed_form='
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
tf, tc, kind = float(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
worst = 0.0
for r in rows:
    t = float(r["t"])
    if kind == "trapezoid":
        a = 1 / (tc * (tf - tc))
        if t <= tc: s, sd = 0.5 * a * t * t, a * t
        elif t <= tf - tc: s, sd = a * tc * (t - tc / 2), a * tc
        else: s, sd = 1 - 0.5 * a * (tf - t) ** 2, a * (tf - t)
    else:
        u = t / tf
        s, sd = 3 * u * u - 2 * u ** 3, (6 * u - 6 * u * u) / tf
    worst = max(worst, abs(float(r["s"]) - s), abs(float(r["sd"]) - sd))
assert len(rows) == round(tf / 0.001) + 1, len(rows)
assert list(rows[0].keys()) == ["t", "s", "sd", "sdd"], rows[0].keys()
tol = 1e-9 if sys.argv[5] == "double" else 2 / 65536
assert worst <= tol, "worst %g > %g" % (worst, tol)
print("%d rows, worst |error| %.2e (tolerance %.1e)" % (len(rows), worst, tol))
'
for scalar in double fixed; do
    if expect_ok "trapezoid $scalar" traj profile --kind trapezoid --duration 5 --accel-time 1 --dt 0.001 --scalar $scalar; then
        check_py "seed 000 trapezoid tf=5 tc=1 ($scalar)" "$closed_form" "$tmp/out" 5 1 trapezoid $scalar
    fi
    if expect_ok "cubic $scalar" traj profile --kind cubic --duration 2 --dt 0.001 --scalar $scalar; then
        check_py "cubic tf=2 ($scalar)" "$closed_form" "$tmp/out" 2 0 cubic $scalar
    fi
done

# --- joint move: synchronized, exact end -------------------------------------
joint_check='
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
last = rows[-1]
target = [float(x) for x in sys.argv[2].split(",")]
n = len(target)
assert list(last.keys()) == ["t"] + ["%s%d" % (p, i) for p in ("q", "qd", "qdd") for i in range(1, n + 1)]
for i in range(n):
    assert abs(float(last["q%d" % (i + 1)]) - target[i]) <= 0.5 / 65536, last
    assert float(last["qd%d" % (i + 1)]) == 0 and float(last["qdd%d" % (i + 1)]) == 0
vmax = max(abs(float(r["qd1"])) for r in rows)
assert vmax <= 1.0 + 2 / 65536, vmax
print("%d rows (%.3f s), ends on target, peak |qd1| %.6f rad/s (limit 1)" % (len(rows), float(last["t"]), vmax))
'
for kind in trapezoid quintic scurve; do
    if expect_ok "joint $kind" traj joint --from 0,1,-0.5 --to 1,-1,-0.4 --kind $kind --vmax 1,2,0.5 --amax 2,4,1 --jmax 10 --dt 0.001; then
        check_py "joint $kind move" "$joint_check" "$tmp/out" 1,-1,-0.4
    fi
done
if expect_ok "joint stretched" traj joint --from 0 --to 1 --kind trapezoid --vmax 1 --amax 2 --duration 3 --dt 0.001 --scalar double; then
    check_py "joint move stretched to 3 s" '
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert float(rows[-1]["t"]) == 3.0
vmax = max(float(r["qd1"]) for r in rows)
assert abs(vmax - 0.5) < 1e-9, vmax   # 1.5 s minimum, stretched x2: v / 2
print("ends at 3 s, peak qd %.6f (0.5 = minimum-time peak / 2)" % vmax)' "$tmp/out"
fi

# --- seed circle returns to its start; fixed agrees with double -------------
if expect_ok "circle double" traj path --kind circle --from 0.5,0,0.5 --radius 0.1 --profile trapezoid --duration 4 --accel-time 1 --dt 0.001 --scalar double; then
    cp "$tmp/out" "$tmp/circle_double.csv"
    if expect_ok "circle fixed" traj path --kind circle --from 0.5,0,0.5 --radius 0.1 --profile trapezoid --duration 4 --accel-time 1 --dt 0.001; then
        check_py "seed circle: closed, on radius, fixed vs double" '
import csv, math, sys
d = list(csv.DictReader(open(sys.argv[1])))
f = list(csv.DictReader(open(sys.argv[2])))
assert len(d) == len(f) == 4001
worst_r = max(abs(math.hypot(float(r["y"]) - 0.1, float(r["z"]) - 0.5) - 0.1) for r in d)
assert worst_r < 1e-9, worst_r   # the CSV has 10 significant digits
assert all(float(r["x"]) == 0.5 for r in d)
last = d[-1]
assert abs(float(last["y"])) < 1e-12 and abs(float(last["z"]) - 0.5) < 1e-12, last
worst = max(abs(float(a[c]) - float(b[c])) for a, b in zip(d, f) for c in ("x", "y", "z", "vx", "vy", "vz"))
assert worst < 1e-4, worst
print("on the circle to %.1e m, back at the start, fixed vs double %.2e" % (worst_r, worst))' "$tmp/circle_double.csv" "$tmp/out"
    fi
fi
if expect_ok "line amax" traj path --kind line --from 0.1,0,0.1 --to 0.1,0.2,0.05 --profile trapezoid --duration 5 --amax 0.5 --dt 0.001 --scalar double; then
    check_py "seed 002 Q6 op-space trapezoid" '
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
amax = max(math.sqrt(sum(float(r[c]) ** 2 for c in ("ax", "ay", "az"))) for r in rows)
assert 0.49 < amax <= 0.5 + 1e-12, amax
print("peak acceleration %.6f m/s^2 (amax 0.5)" % amax)' "$tmp/out"
fi

# --- joint move from any state: starts on the start state, ends on the target, limits and jerk held ---
state_check='
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
start = [[float(x) for x in a.split(",")] for a in sys.argv[2:5]]
end = [[float(x) for x in a.split(",")] for a in sys.argv[5:8]]
vmax, vmin, amax, amin, jmax = (float(x) for x in sys.argv[8:13])
tol = float(sys.argv[13])
n = len(start[0])
for i in range(n):
    for k, p in enumerate(("q", "qd", "qdd")):
        assert abs(float(rows[0]["%s%d" % (p, i + 1)]) - start[k][i]) <= tol, (p, i, rows[0])
        assert float(rows[-1]["%s%d" % (p, i + 1)]) == end[k][i] or abs(float(rows[-1]["%s%d" % (p, i + 1)]) - end[k][i]) <= 0.5 / 65536, (p, i, rows[-1])
worst_j = 0.0
for a, b in zip(rows, rows[1:]):
    dt = float(b["t"]) - float(a["t"])
    for i in range(1, n + 1):
        assert vmin - tol <= float(b["qd%d" % i]) <= vmax + tol, b
        assert amin - tol <= float(b["qdd%d" % i]) <= amax + tol, b
        worst_j = max(worst_j, abs(float(b["qdd%d" % i]) - float(a["qdd%d" % i])) / dt)
assert worst_j <= jmax * (1 + 1e-6) + tol / 0.001, worst_j
print("%d rows (%.3f s): starts on the start state, ends on the target, peak jerk %.3f (limit %g)" % (len(rows), float(rows[-1]["t"]), worst_j, jmax))
'
for scalar in double fixed; do
    tol=1e-9; [ $scalar = fixed ] && tol=$(python3 -c 'print(1.01 / 65536)')
    if expect_ok "joint from any state ($scalar)" traj joint --from 0,0.5 --to 1,-0.5 --from-vel 0.5,-0.3 --from-acc 1,0 \
        --to-vel 0.2,0 --kind scurve --vmax 1 --vmin -0.8 --amax 2 --amin -1.5 --jmax 10 --dt 0.001 --scalar $scalar; then
        check_py "joint from any state to any state ($scalar)" "$state_check" "$tmp/out" 0,0.5 0.5,-0.3 1,0 1,-0.5 0.2,0 0,0 \
            1 -0.8 2 -1.5 10 $tol
    fi
done

# --- errors: exit 2, no CSV ------------------------------------------------
expect_error "state option, other kind" "apply to --kind scurve only" traj joint --from 0 --to 1 --from-vel 0.5 --kind cubic --vmax 1 --amax 1
expect_error "positive vmin" "lower limits must be negative" traj joint --from 0 --to 1 --kind scurve --vmax 1 --amax 1 --jmax 10 --vmin 0.5
expect_error "target velocity beyond" "target velocity outside" traj joint --from 0 --to 1 --kind scurve --vmax 1 --amax 1 --jmax 10 --to-vel 2
expect_error "target acceleration beyond" "target acceleration outside" traj joint --from 0 --to 1 --kind scurve --vmax 1 --amax 1 --jmax 10 --amin -0.5 --to-acc -0.7
expect_error "state with duration" "does not apply" traj joint --from 0 --to 1 --kind scurve --vmax 1 --amax 1 --jmax 10 --from-vel 0.2 --duration 3
expect_error "from-vel count" "--from-vel expects 1 or 2" traj joint --from 0,0 --to 1,1 --kind scurve --vmax 1 --amax 1 --jmax 10 --from-vel 1,2,3
expect_error "state without jerk" "--jmax is required" traj joint --from 0 --to 1 --kind scurve --vmax 1 --amax 1 --from-acc 1
expect_error "tc > tf/2" "acceleration time" traj profile --kind trapezoid --duration 5 --accel-time 3 --dt 0.001
expect_error "trapezoid without tc" "accel-time" traj profile --kind trapezoid --duration 5 --dt 0.001
expect_error "unknown kind" "'sine' is not one of" traj profile --kind sine --duration 5 --dt 0.001
expect_error "bad dt" "dt" traj profile --kind cubic --duration 1 --dt 0.0003
expect_error "fractional ticks" "whole number of ticks" traj profile --kind cubic --duration 1.0005 --dt 0.001
expect_error "negative duration" "positive" traj profile --kind cubic --duration -1 --dt 0.001
expect_error "from/to mismatch" "--to expects 3 values" traj joint --from 0,0,0 --to 1,1 --kind cubic --vmax 1 --amax 1
expect_error "limit count" "--vmax expects 1 or 3" traj joint --from 0,0,0 --to 1,1,1 --kind cubic --vmax 1,2 --amax 1
expect_error "zero limit" "positive" traj joint --from 0 --to 1 --kind cubic --vmax 0 --amax 1
expect_error "nan" "not a finite number" traj joint --from nan --to 1 --kind cubic --vmax 1 --amax 1
expect_error "scurve without jerk" "--jmax is required" traj joint --from 0 --to 1 --kind scurve --vmax 1 --amax 1
expect_error "zero-length move" "zero length" traj joint --from 1 --to 1 --kind cubic --vmax 1 --amax 1
expect_error "too short" "infeasible" traj joint --from 0 --to 1 --kind trapezoid --vmax 1 --amax 1 --duration 0.5
expect_error "zero-length line" "zero length" traj path --kind line --from 0,0,0 --to 0,0,0 --profile cubic --duration 1
expect_error "circle without radius" "radius" traj path --kind circle --from 0,0,0 --profile cubic --duration 1
expect_error "normal in the plane" "bad geometry" traj path --kind circle --from 1,0,0 --center 0,0,0 --normal 1,0,0 --profile cubic --duration 1
expect_error "infeasible amax" "infeasible" traj path --kind line --from 0,0,0 --to 3.2,0,0 --profile trapezoid --duration 5 --amax 0.5
expect_error "no form" "traj" traj

if expect_ok "help" traj joint --help && grep -q -- "--jmax" "$tmp/out"; then
    pass "traj joint --help lists the options"
else
    fail "traj joint --help" "$(head -5 "$tmp/out")"
fi

finish
