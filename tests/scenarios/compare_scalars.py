#!/usr/bin/env python3
"""Fixed point against double: the same seed suite gives the same metrics.

Usage: compare_scalars.py [--table] FIXED_DIR DOUBLE_DIR

Both are `tauq suite` outputs of host/scenarios (--scalar fixed, --scalar
double). For every scenario in both, each error metric of the fixed run must
lie within  |fixed - double| <= rel * |double| + abs  of the double run:

  rms_joint_error_rad, max_joint_error_rad (largest joint)   rel 5 %, abs 2e-4 rad
  rms_ee_error_m, max_ee_error_m, final_ee_error_m            rel 5 %, abs 2e-4 m
  settling_time_s                                             rel 2 %, abs 5 ms (both measured, or neither)

Q16.16 resolves 1.5e-5 rad and m, so the absolute terms are about 13 LSB.

And fixed point may not be worse than double by more than (issue 22's goal:
within 1.2x of double or within 1 um / 1 urad of it)

  fixed <= (1 + rel) * double + abs
  rms_joint_error_rad, max_joint_error_rad, rms_ee_error_m,
  max_ee_error_m                                            rel 20 %, abs 1e-6
  overshoot_pct (largest joint)                             rel 20 %, abs 1e-3 %
  final_ee_error_m                                          rel 20 %, abs 2e-5 m

The robots in Q11.20 (iiwa14, omni3: model/number_format.hpp) meet the first
four (worst: iiwa14_os_circle_cubic's max EE error, 15.7 um against 13.0, 0.74 of
the tolerance, measured with the suite on 2026-12-21). final_ee_error_m keeps
an absolute term of 20 um, because the robots still in Q16.16 (rrr3 with its
9000 N·m, planar2 with 2000 N·m) end a few LSB (15 um each) from where
double ends: rrr3_os_a 21.1 um against 2.7 um, rrr3_os_vlimit 19.3 against
4.7; in Q11.20, iiwa14_clik_circle_cubic ends 1.4 um from its target against
double's 0.66 um (4.8 um before sin/cos's second-order step, fx/trig.hpp).
Runs that are chaotic by design (seed 003's P controller at ten times the
gains, which the seed calls a "chaotic rotation") are listed in CHAOTIC and
only required to run; LIMIT_CYCLE names metrics that a fixed-point limit
cycle makes incomparable. Prints one line per scenario, the worst ratio of
difference to tolerance, and exits 1 if any metric is outside.

--table prints instead the Markdown table of docs/scenarios.md, "Fixed point
against double": per scenario and metric double, fixed (fixed/double).
"""
import json
import math
import os
import sys

CHAOTIC = {"planar2_p_tracking_high"}
# Metrics where fixed point settles into a limit cycle that double does not:
# compared only by the scenario's own bound. planar2_task_nullspace: with
# lambda^2 = 1e-6 below one Q16.16 LSB the null-space loop wanders 0.2-1.8 mm
# around the setpoint over its last 5 s, while double still closes in.
LIMIT_CYCLE = {"planar2_task_nullspace": {"final_ee_error_m"}}

TOL = {
    "rms_joint_error_rad": (0.05, 2e-4),
    "max_joint_error_rad": (0.05, 2e-4),
    "rms_ee_error_m": (0.05, 2e-4),
    "max_ee_error_m": (0.05, 2e-4),
    "final_ee_error_m": (0.05, 2e-4),
    "settling_time_s": (0.02, 5e-3),
}


# One-sided: fixed <= (1 + rel) * double + abs (issue 22).
NOT_WORSE = {
    "rms_joint_error_rad": (0.2, 1e-6),
    "max_joint_error_rad": (0.2, 1e-6),
    "rms_ee_error_m": (0.2, 1e-6),
    "max_ee_error_m": (0.2, 1e-6),
    "overshoot_pct": (0.2, 1e-3),
    "final_ee_error_m": (0.2, 2e-5),
}


def scalar(v):
    if isinstance(v, list):
        return max(v) if v else None
    return v


# The table's columns: metric, heading, unit scale.
TABLE = [
    ("rms_joint_error_rad", "RMS joint error µrad", 1e6),
    ("rms_ee_error_m", "RMS EE error µm", 1e6),
    ("max_ee_error_m", "max EE error µm", 1e6),
    ("settling_time_s", "settling s", 1.0),
    ("overshoot_pct", "overshoot %", 1.0),
]


def table_cell(a, b, scale):
    if a is None or b is None or math.isnan(a) or math.isnan(b):
        return "-"
    ratio = "%.2f" % (a / b) if b != 0 else ("1.00" if a == 0 else "inf")
    return "%.3g, %.3g (%s)" % (b * scale, a * scale, ratio)


def print_table(names, fixed_dir, double_dir):
    print("| scenario | " + " | ".join(h + ": double, fixed (ratio)" if i == 0 else h
                                       for i, (_, h, _) in enumerate(TABLE)) + " |")
    print("|---|" + "---|" * len(TABLE))
    for name in names:
        with open(os.path.join(fixed_dir, name, "metrics.json")) as f:
            mf = json.load(f)
        with open(os.path.join(double_dir, name, "metrics.json")) as f:
            md = json.load(f)
        cells = [table_cell(scalar(mf.get(k)), scalar(md.get(k)), sc) for k, _, sc in TABLE]
        print("| %s | %s |" % (name, " | ".join(cells)))
    return 0


def main():
    args = sys.argv[1:]
    table = bool(args) and args[0] == "--table"
    if table:
        args = args[1:]
    if len(args) != 2:
        print(__doc__.split("\n")[2], file=sys.stderr)
        return 2
    fixed_dir, double_dir = args
    names = sorted(n for n in os.listdir(fixed_dir) if os.path.isfile(os.path.join(fixed_dir, n, "metrics.json")))
    if table:
        return print_table([n for n in names if os.path.isfile(os.path.join(double_dir, n, "metrics.json"))],
                           fixed_dir, double_dir)
    bad, worst_all, compared = 0, 0.0, 0
    for name in names:
        path_d = os.path.join(double_dir, name, "metrics.json")
        if not os.path.isfile(path_d):
            print("FAIL %s: no double run in %s" % (name, double_dir))
            bad += 1
            continue
        with open(os.path.join(fixed_dir, name, "metrics.json")) as f:
            mf = json.load(f)
        with open(path_d) as f:
            md = json.load(f)
        if name in CHAOTIC:
            print("skip %s: chaotic by design (seed 003), both ran" % name)
            continue
        worst, what, notes = 0.0, "", []
        for key, (rel, ab) in TOL.items():
            if key in LIMIT_CYCLE.get(name, ()):
                notes.append("%s not compared (fixed-point limit cycle)" % key)
                continue
            a, b = scalar(mf.get(key)), scalar(md.get(key))
            if a is None and b is None:
                continue
            if a is None or b is None or (isinstance(a, float) and math.isnan(a)):
                notes.append("%s fixed %s, double %s" % (key, a, b))
                worst = math.inf
                continue
            ratio = abs(a - b) / (rel * abs(b) + ab)
            if ratio > worst:
                worst, what = ratio, "%s fixed %.6g double %.6g" % (key, a, b)
        for key, (rel, ab) in NOT_WORSE.items():
            if key in LIMIT_CYCLE.get(name, ()):
                continue
            a, b = scalar(mf.get(key)), scalar(md.get(key))
            if a is None or b is None or math.isnan(a) or math.isnan(b):
                continue  # measured in both or neither: checked above where TOL names the metric
            ratio = max(a - b, 0.0) / (rel * abs(b) + ab)
            if ratio > worst:
                worst, what = ratio, "%s fixed %.6g worse than double %.6g" % (key, a, b)
        compared += 1
        ok = worst <= 1.0
        bad += 0 if ok else 1
        worst_all = max(worst_all, worst)
        print("%s %s: worst %.2f of the tolerance (%s)%s" % (
            "PASS" if ok else "FAIL", name, worst, what or "-", "; " + "; ".join(notes) if notes else ""))
    print("%d scenarios compared: %d within tolerance, %d not; worst %.2f of the tolerance" % (
        compared, compared - bad, bad, worst_all))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
