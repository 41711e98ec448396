#!/usr/bin/env bash
# Tests of `tauq identify` and `tauq excite` (host/cli/identify_command.cpp)
# through the built binary: an identification from a short synthetic log in
# the documented plain CSV format (t, q, tau of the firmware model's inverse
# dynamics: recovered to the digits), its outputs, and the bad-input paths
# (exit 2, nothing on stdout, the file / line / column named, nothing written).
#   tests/cli/test_tauq_identify.sh            (uses build/host/bin/tauq)
set -euo pipefail
NAME=test_tauq_identify
source "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"

# A 6 s log of rrr3 along a designed excitation, torques from `tauq model` would be slow:
# the excitation's own samples through the plain CSV path, torque = M qdd + C qd + g + friction,
# computed here in Python from the closed form of seed 001 (rrr3: m = 10 kg, L = 1 m).
expect_ok "excite rrr3" excite --robot rrr3 --period 3 --harmonics 3 --evaluations 40 && {
    grep -q "kind: fourier" "$tmp/out" && pass "excite rrr3: prints a fourier reference ($(head -1 "$tmp/out" | cut -c1-80))" ||
        fail "excite rrr3: no fourier reference" "$(cat "$tmp/out")"
}
cp "$tmp/out" "$tmp/excite.yaml"
# The start constraints: qd(0) = sum_l a_l = 0 always; qdd(0) = w sum_l l b_l = 0 unless --free-start-acceleration.
start_check='
import re, sys
text = open(sys.argv[1]).read()
rows = [[float(x) for x in r.split(",")] for r in re.findall(r"- \[(.*)\]", text)]
a, b = rows[:3], rows[3:]
qd0 = max(abs(sum(r)) for r in a)
qdd0 = max(abs(sum((l + 1) * x for l, x in enumerate(r))) for r in b)
free = sys.argv[2] == "free"
assert qd0 < 1e-5, qd0
assert (qdd0 > 0.05) if free else (qdd0 < 1e-5), qdd0
print("qd(0) sum %.1g, max |sum l b_l| %.3g rad/s" % (qd0, qdd0))
'
check_py "excite: starts at rest with qdd(0) = 0" "$start_check" "$tmp/excite.yaml" zero
expect_ok "excite rrr3 --free-start-acceleration" excite --robot rrr3 --period 3 --harmonics 3 --evaluations 40 \
    --free-start-acceleration && check_py "excite --free-start-acceleration: qd(0) = 0, qdd(0) free" "$start_check" \
    "$tmp/out" free

"$py" - "$tmp/excite.yaml" "$tmp/log.csv" <<'EOF'
import math, sys, re
text = open(sys.argv[1]).read()
period = float(re.search(r"period_s: (\S+)", text).group(1))
offset = [float(x) for x in re.search(r"offset: \[(.*)\]", text).group(1).split(",")]
rows = re.findall(r"- \[(.*)\]", text)
a = [[float(x) for x in r.split(",")] for r in rows[:3]]
b = [[float(x) for x in r.split(",")] for r in rows[3:]]
w = 2 * math.pi / period
m, L, g = 10.0, 1.0, 9.81
Ia, Ib = m * L * L / 12, m * 0.01 * L * L
fv, fc = [0.5, 0.8, 0.3], [1.0, 1.5, 0.5]
def sample(t):
    q, qd, qdd = [], [], []
    for i in range(3):
        x, v, acc = offset[i], 0.0, 0.0
        for l in range(len(a[i])):
            wl = w * (l + 1)
            x += a[i][l] / wl * math.sin(wl * t) - b[i][l] / wl * math.cos(wl * t)
            v += a[i][l] * math.cos(wl * t) + b[i][l] * math.sin(wl * t)
            acc += wl * (b[i][l] * math.cos(wl * t) - a[i][l] * math.sin(wl * t))
        q.append(x); qd.append(v); qdd.append(acc)
    return q, qd, qdd
def D(q):
    c2, c3, c23 = math.cos(q[1]), math.cos(q[2]), math.cos(q[1] + q[2])
    s2, s23 = math.sin(q[1]), math.sin(q[1] + q[2])
    mL2 = m * L * L
    d = [[0.0] * 3 for _ in range(3)]
    d[0][0] = 0.25 * mL2 * c2 * c2 + 0.25 * mL2 * (c23 + 2 * c2) ** 2 + Ib + Ia * (c2 * c2 + c23 * c23) + Ib * (s2 * s2 + s23 * s23)
    d[1][1] = 1.5 * mL2 + mL2 * c3 + 2 * Ia
    d[1][2] = d[2][1] = 0.25 * mL2 + 0.5 * mL2 * c3 + Ia
    d[2][2] = 0.25 * mL2 + Ia
    return d
def tau(q, qd, qdd):
    # M qdd + C qd (Christoffel symbols of D by central differences) + g + friction
    h = 1e-6
    dD = []
    for k in range(3):
        qp = list(q); qm = list(q); qp[k] += h; qm[k] -= h
        Dp, Dm = D(qp), D(qm)
        dD.append([[(Dp[i][j] - Dm[i][j]) / (2 * h) for j in range(3)] for i in range(3)])
    d = D(q)
    c2, c23 = math.cos(q[1]), math.cos(q[1] + q[2])
    G = [0, 0.5 * m * g * L * (3 * c2 + c23), 0.5 * m * g * L * c23]
    out = []
    for i in range(3):
        s = sum(d[i][j] * qdd[j] for j in range(3))
        for j in range(3):
            for k in range(3):
                s += 0.5 * (dD[k][i][j] + dD[j][i][k] - dD[i][j][k]) * qd[j] * qd[k]
        sgn = max(-1.0, min(1.0, qd[i] / 0.01))
        out.append(s + G[i] + fv[i] * qd[i] + fc[i] * sgn)
    return out
with open(sys.argv[2], "w") as f:
    f.write("t,q1,q2,q3,tau1,tau2,tau3,comment\n")
    for k in range(6000):
        t = k / 1000.0
        q, qd, qdd = sample(t)
        f.write("%.4f,%s,%s,x\n" % (t, ",".join("%.12f" % x for x in q), ",".join("%.9f" % x for x in tau(q, qd, qdd))))
EOF

expect_ok "identify plain CSV" identify "$tmp/log.csv" --robot rrr3 --torque-timing sample --cutoff 0 --no-plots -o "$tmp/id" && {
    check_py "identify plain CSV: friction and masses recovered" '
import json, sys
d = json.load(open(sys.argv[1]))
fr = d["friction"]
want_v, want_c = [0.5, 0.8, 0.3], [1.0, 1.5, 0.5]
worst = max(max(abs(f["viscous"] - v) / v, abs(f["coulomb"] - c) / c) for f, v, c in zip(fr, want_v, want_c))
assert worst < 0.01, worst
assert not d["consistency_failures"], d["consistency_failures"]
assert d["validation"]["rms_error"][1] < 0.01 * d["validation"]["rms_torque"][1]
assert d["validation"]["prediction_filtered"] is True
print("friction within %.3f %%, %d base parameters, cond %.3g" % (100 * worst, len(d["base_parameters"]), d["condition_number"]))
' "$tmp/id/identified.json"
    [ -s "$tmp/id/identified.urdf" ] && [ -s "$tmp/id/validation.csv" ] && pass "identify writes identified.urdf and validation.csv" ||
        fail "identify outputs missing" "$(ls -l "$tmp/id")"
    expect_ok "identified.urdf loads as a robot" model "$tmp/id/identified.urdf" --q 0,0.5,-1 && pass "tauq model reads identified.urdf"
}

# Bad input: exit 2, no stdout, the problem named; nothing written.
printf 't,q1,q2,tau1,tau2\n0,0,0,0,0\n' >"$tmp/two.csv"
expect_error "missing column" "two.csv:1: no column 'q3'" identify "$tmp/two.csv" --robot rrr3 -o "$tmp/bad1"
sed '5s/^0.0030,[^,]*/0.0030,abc/' "$tmp/log.csv" >"$tmp/nan.csv"
expect_error "not a number" "nan.csv:5: column 'q1': 'abc' is not a finite number" identify "$tmp/nan.csv" --robot rrr3 -o "$tmp/bad2"
head -100 "$tmp/log.csv" | sed '50d' >"$tmp/gap.csv"
expect_error "sample period" "gap.csv:50: column .t.: .* not the sample period" identify "$tmp/gap.csv" --robot rrr3 -o "$tmp/bad3"
expect_error "short log" "too (short|few)" identify "$tmp/two.csv" --robot planar2 -o "$tmp/bad4"
expect_error "unknown robot" "robot" identify "$tmp/log.csv" --robot nosuch -o "$tmp/bad5"
expect_error "missing file" "cannot open" identify "$tmp/none.csv" --robot rrr3 -o "$tmp/bad6"
expect_error "bad timing" "torque-timing must be hold or sample" identify "$tmp/log.csv" --robot rrr3 --torque-timing late -o "$tmp/bad7"
expect_error "excite harmonics" "harmonics must be 2..6" excite --robot rrr3 --harmonics 9
for d in bad1 bad2 bad3 bad4 bad5 bad6 bad7; do
    [ ! -e "$tmp/$d" ] || fail "$d: output written on bad input" "$(ls -l "$tmp/$d")"
done
pass "nothing written on bad input"
finish
