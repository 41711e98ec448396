#!/usr/bin/env bash
# Tests of `tauq gains` (host/cli/gains_command.cpp) through the built binary:
# seed 002's gain tables (eq. 8: wn = 20, eq. 9: wn = 8, zeta = 1) to their 4
# printed decimals from the Km, Tm they imply, --robot omni3 (Km = 1/F of the
# URDF), the table output, and the error paths (exit 2, empty stdout, the
# problem named on stderr). One line per check, then "N passed, M failed".
#   tests/cli/test_tauq_gains.sh            (uses build/host/bin/tauq)
#   TAUQ=/path/to/tauq tests/cli/test_tauq_gains.sh
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
tauq=${TAUQ:-$root/build/host/bin/tauq}
py=/usr/bin/python3
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
[ -x "$tauq" ] || { echo "test_tauq_gains: $tauq not built" >&2; exit 1; }

passed=0
failed=0
report() {  # report OK|FAILED TEXT [DETAIL]
    if [ "$1" = OK ]; then passed=$((passed + 1)); else failed=$((failed + 1)); fi
    printf '%-7s %s\n' "$1" "$2"
    [ -z "${3:-}" ] || printf '%s\n' "$3" | sed 's/^/    /'
}
invoke() {  # invoke ARGS...: rc, $tmp/out, $tmp/err
    set +e
    (cd "$tmp" && "$tauq" "$@") >"$tmp/out" 2>"$tmp/err"
    rc=$?
    set -e
}

# Km = 1/F (F = 0.0089, 0.017, 0.0058) and Tm inside the intervals both
# tables allow (see tests/unit/test_control_gains.cpp).
KM=112.35955056179775,58.82352941176471,172.41379310344828
TM=0.840152,0.309103,0.213448
table_check='
import json, sys
d = json.load(open(sys.argv[1]))
want = {"20": ([3.3469, 2.7819, 0.7272], [3.5600, 6.8000, 2.3200], [0.2991, 0.2102, 0.0495]),
        "8": ([0.6210, 0.6083, 0.1720], [0.5696, 1.0880, 0.3712], [0.1196, 0.0841, 0.0198])}[sys.argv[2]]
wn = float(sys.argv[2])
assert set(["kp", "ki", "kd", "ff_vel", "ff_acc"]) <= set(d), sorted(d)
worst = 0
for key, table in zip(("kp", "ki", "kd"), want):
    for got, exp in zip(d[key], table):
        worst = max(worst, abs(got - exp))
        assert abs(got - exp) <= 0.5e-4 + 1e-12, "%s = %.6f, table %.4f" % (key, got, exp)
for v in d["ff_vel"]:
    assert abs(v - 2 / wn) < 1e-12, ("ff_vel", v)
for v in d["ff_acc"]:
    assert abs(v - 1 / wn ** 2) < 1e-12, ("ff_acc", v)
print("max |gain - table| %.1e (<= 5e-5), ff_vel 1/Kp, ff_acc 1/wn^2" % worst)
'
for wn in 20 8; do
    invoke gains --km "$KM" --tm "$TM" --wn "$wn" --zeta 1 --json
    if [ "$rc" -eq 0 ] && [ ! -s "$tmp/err" ] && msg=$("$py" - "$tmp/out" "$wn" <<<"$table_check" 2>&1); then
        report OK "seed 002 table for wn = $wn: ${msg##*$'\n'}"
    else
        report FAILED "seed 002 table for wn = $wn (exit $rc)" "$(cat "$tmp/err"; echo "${msg:-}")"
    fi
done

invoke gains --robot omni3 --wn 8 --zeta 1 --json
omni_check='
import json, sys
d = json.load(open(sys.argv[1]))
F = [0.0089, 0.017, 0.0058]
assert len(d["km"]) == 3 and all(abs(k * f - 1) < 1e-12 for k, f in zip(d["km"], F)), d["km"]
assert all(abs(ki - 64 / k) < 1e-9 for ki, k in zip(d["ki"], d["km"])), d["ki"]
assert all(abs(kd - 16 * t / k) < 1e-9 for kd, t, k in zip(d["kd"], d["tm"], d["km"])), d["kd"]
print("Km = 1/F, ki = wn^2/Km, kd = 2 zeta wn Tm/Km; Tm = %s s" % ", ".join("%.4f" % t for t in d["tm"]))
'
if [ "$rc" -eq 0 ] && msg=$("$py" - "$tmp/out" <<<"$omni_check" 2>&1); then
    report OK "--robot omni3: ${msg##*$'\n'}"
else
    report FAILED "--robot omni3 (exit $rc)" "$(cat "$tmp/err"; echo "${msg:-}")"
fi

invoke gains --km "$KM" --tm "$TM" --wn 20 --zeta 1
if [ "$rc" -eq 0 ] && grep -q "kp, N·m/rad" "$tmp/out" && [ "$(grep -cE '^ +[123] ' "$tmp/out")" -eq 3 ]; then
    report OK "table: heading with units and one row per joint"
else
    report FAILED "table output" "$(cat "$tmp/out" "$tmp/err")"
fi

expect_error() {  # expect_error NAME PATTERN ARGS...
    local name=$1 pattern=$2
    shift 2
    invoke "$@"
    if [ "$rc" -eq 2 ] && [ ! -s "$tmp/out" ] && grep -Eqi -- "$pattern" "$tmp/err"; then
        report OK "$name: exit 2, no stdout, stderr: $(head -c 140 "$tmp/err" | tr '\n' ' ')"
    else
        report FAILED "$name: exit $rc" "$(printf 'stdout:\n%s\nstderr:\n%s' "$(head -5 "$tmp/out")" "$(cat "$tmp/err")")"
    fi
}
expect_error "count mismatch" "--km has 2 values, --tm 1" gains --km 1,2 --tm 1 --wn 3 --zeta 1
expect_error "negative wn" "--wn must be a finite number > 0" gains --km 1 --tm 1 --wn -3 --zeta 1
expect_error "zero zeta" "--zeta must be a finite number > 0" gains --km 1 --tm 1 --wn 3 --zeta 0
expect_error "non-numeric --km" "--km: value 2: 'x' is not a number" gains --km 1,x --tm 1,1 --wn 3 --zeta 1
expect_error "Km = 0" "joint 1: Km = 0 and Tm = 1 must both be > 0" gains --km 0 --tm 1 --wn 3 --zeta 1
expect_error "no joint model" "give --km and --tm .* or --robot" gains --wn 3 --zeta 1
expect_error "--robot with --km" "--robot excludes --km and --tm" gains --robot omni3 --km 1 --tm 1 --wn 3 --zeta 1
expect_error "robot without friction" "rrr3_joint_1\) has B_bar = .* viscous damping F = 0" gains --robot rrr3 --wn 3 --zeta 1
expect_error "unknown robot" "unknown robot 'nosuchbot'" gains --robot nosuchbot --wn 3 --zeta 1
expect_error "missing --wn" "--wn is required" gains --km 1 --tm 1 --zeta 1

invoke --help
if [ "$rc" -eq 0 ] && grep -q "gains" "$tmp/out"; then report OK "tauq --help lists gains"; else
    report FAILED "tauq --help does not list gains"; fi

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
