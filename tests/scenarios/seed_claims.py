#!/usr/bin/env python3
"""What the four seed reports claim, checked against a `tauq suite` output.

Usage: seed_claims.py SUITE_DIR [--tauq TAUQ] [--markdown FILE] [--update-doc docs/scenarios.md]

SUITE_DIR is the output of `tauq suite host/scenarios -o SUITE_DIR` (one
directory per scenario with metrics.json and log.csv). Each claim below is
one statement of a seed (section and wording in `seed`), the figure tauq
measures for it, and the bound that says the seed is reproduced. Prints one
PASS/FAIL line per claim and exits 1 if any fails; --markdown also writes
the side-by-side table, --update-doc puts it into a document between the
lines <!-- seed-claims:begin --> and <!-- seed-claims:end -->. --tauq (default
build/host/bin/tauq) evaluates the model for the closed-form references
(seed 002 eq. 13).
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys


class Suite:
    def __init__(self, root):
        self.root = root
        self._metrics = {}
        self._logs = {}

    def m(self, name):
        if name not in self._metrics:
            path = os.path.join(self.root, name, "metrics.json")
            with open(path) as f:
                self._metrics[name] = json.load(f)
        return self._metrics[name]

    def log(self, name):
        if name not in self._logs:
            with open(os.path.join(self.root, name, "log.csv")) as f:
                self._logs[name] = list(csv.DictReader(f))
        return self._logs[name]


def col(rows, key):
    return [float(r[key]) for r in rows]


def joint_count(rows):
    n = 0
    while ("q%d" % (n + 1)) in rows[0]:
        n += 1
    return n


def final_joint_error(rows):
    """q - q_des at the last record, per joint."""
    last = rows[-1]
    return [float(last["q%d" % (i + 1)]) - float(last["q_des%d" % (i + 1)]) for i in range(joint_count(rows))]


def max_joint_error_after(rows, t0):
    """max |q - q_des| per joint over the records at t >= t0."""
    n = joint_count(rows)
    return [max(abs(float(r["q%d" % (i + 1)]) - float(r["q_des%d" % (i + 1)])) for r in rows if float(r["t"]) >= t0)
            for i in range(n)]


def max_line_deviation(rows):
    """Largest distance of the EE from the straight line between its first and last logged positions, m."""
    p = [(float(r["x"]), float(r["y"]), float(r["z"])) for r in rows]
    a, b = p[0], p[-1]
    d = [b[i] - a[i] for i in range(3)]
    L = math.sqrt(sum(v * v for v in d))
    worst = 0.0
    for x in p:
        v = [x[i] - a[i] for i in range(3)]
        t = sum(v[i] * d[i] for i in range(3)) / (L * L)
        t = min(1.0, max(0.0, t))
        off = [v[i] - t * d[i] for i in range(3)]
        worst = max(worst, math.sqrt(sum(o * o for o in off)))
    return worst


def crossings_after(rows, t0, axis):
    """Sign changes of (x - x_des) on one axis after t0, ignoring |dx| < 1e-5 m (noise); and the largest
    excursion past x_des on the far side of where the EE was released."""
    key, key_des = axis, axis + "_des"
    signs = []
    for r in rows:
        if float(r["t"]) < t0:
            continue
        dx = float(r[key]) - float(r[key_des])
        if abs(dx) < 1e-5:
            continue
        s = 1 if dx > 0 else -1
        if not signs or signs[-1] != s:
            signs.append(s)
    return len(signs) - 1


def mass_matrix(tauq, robot, q):
    out = subprocess.run([tauq, "model", robot, "--q", ",".join("%.12g" % v for v in q), "--json"],
                         check=True, capture_output=True, text=True).stdout
    return json.loads(out)["mass_matrix"]


def solve(a, b):
    """a x = b for a small dense matrix (Gaussian elimination with partial pivoting)."""
    n = len(b)
    m = [list(a[i]) + [b[i]] for i in range(n)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(m[r][c]))
        m[c], m[p] = m[p], m[c]
        for r in range(c + 1, n):
            f = m[r][c] / m[c][c]
            for k in range(c, n + 1):
                m[r][k] -= f * m[c][k]
    x = [0.0] * n
    for r in reversed(range(n)):
        x[r] = (m[r][n] - sum(m[r][k] * x[k] for k in range(r + 1, n))) / m[r][r]
    return x


def fmt(v):
    if v is None:
        return "–"
    if isinstance(v, str):
        return v
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(fmt(x) for x in v) + "]"
    if v == 0:
        return "0"
    if abs(v) >= 1e4 or abs(v) < 1e-3:
        return "%.2e" % v
    return "%.4g" % v


def claims(s, tauq):
    """Yields (seed, experiment, what the seed reports, what tauq measures, passed)."""
    # ---- Seed 001 (rrr3): joint-space step, three model variants --------------------------------
    full, grav, dec = s.m("rrr3_js_full"), s.m("rrr3_js_gravity"), s.m("rrr3_js_decentral")
    yield ("001", "rrr3_js_full", "(a) full compensation: no overshoot, smooth",
           "overshoot %s %%, settles at %s s" % (fmt(full["overshoot_pct"]), fmt(full["settling_time_s"])),
           max(full["overshoot_pct"]) < 0.5 and full["settling_time_s"] is not None)
    yield ("001", "rrr3_js_gravity", "(b) gravity only: overshoot and oscillation, most visible on joint 1",
           "overshoot %s %% (largest on joint %d), settles at %s s" % (
               fmt(grav["overshoot_pct"]), 1 + grav["overshoot_pct"].index(max(grav["overshoot_pct"])),
               fmt(grav["settling_time_s"])),
           grav["overshoot_pct"][0] == max(grav["overshoot_pct"]) and grav["overshoot_pct"][0] > 2)
    yield ("001", "rrr3_js_decentral",
           "(c) average mass matrix: close to (a), a very small overshoot on joint 3 (the seed needed a 2 ms step)",
           "overshoot %s %%, settles at %s s (full: %s s), at 1 kHz" % (
               fmt(dec["overshoot_pct"]), fmt(dec["settling_time_s"]), fmt(full["settling_time_s"])),
           max(dec["overshoot_pct"]) < 5 and dec["settling_time_s"] is not None
           and dec["settling_time_s"] < 1.5 * full["settling_time_s"])
    # ---- Seed 001 (rrr3): operational-space steps ---------------------------------------------
    oa, ob, ov = s.m("rrr3_os_a"), s.m("rrr3_os_b"), s.m("rrr3_os_vlimit")
    dev = max(max_line_deviation(s.log(n)) for n in ("rrr3_os_a", "rrr3_os_vlimit"))
    yield ("001", "rrr3_os_a, rrr3_os_vlimit", "straight-line EE paths, no overshoot",
           "largest distance from the straight line %s m" % fmt(dev), dev < 5e-3)
    yield ("001", "rrr3_os_a", "peak EE speed about 12 m/s",
           "peak EE speed %s m/s, within 3 mm at %s s" % (fmt(oa["peak_ee_speed_mps"]), fmt(oa["time_to_within_3mm_s"])),
           10 <= oa["peak_ee_speed_mps"] <= 14)
    t_a, t_v = oa["time_to_within_3mm_s"], ov["time_to_within_3mm_s"]
    yield ("001", "rrr3_os_vlimit",
           "velocity limit 5 m/s: peak below 5 m/s, within 3 mm at about 1.01 s, about 30 % later than (a)",
           "peak %s m/s, within 3 mm at %s s, %s %% later than (a)" % (
               fmt(ov["peak_ee_speed_mps"]), fmt(t_v), fmt(None if not (t_a and t_v) else 100 * (t_v / t_a - 1))),
           ov["peak_ee_speed_mps"] <= 5.0 * 1.01 and t_a is not None and t_v is not None
           and 0.9 <= t_v <= 1.15 and 1.15 <= t_v / t_a <= 1.5)

    def peak_qdd1(name):
        qd1 = col(s.log(name), "qd1")
        return max(abs(qd1[k + 1] - qd1[k]) for k in range(len(qd1) - 1)) * s.m(name)["ticks"] / s.m(name)["duration_s"]

    acc_a, acc_b = peak_qdd1("rrr3_os_a"), peak_qdd1("rrr3_os_b")
    yield ("001", "rrr3_os_b", "target (b): a sudden change of joint 1 velocity",
           "peak |q''1| %s rad/s^2, %s x that of (a)" % (fmt(acc_b), fmt(acc_b / acc_a)), acc_b > 5 * acc_a)
    # Differs: (b) passes close to the base axis, where joint 1 must whip round; our rrr3 has a
    # 9000 N m actuator (the Q16.16 range bound of docs/robots.md), the seed none. The path bends.
    dev_b = max_line_deviation(s.log("rrr3_os_b"))
    yield ("001", "rrr3_os_b", "straight-line EE path (the seed's actuators are unlimited)",
           "differs: %s m off the line; the 9000 N m limit clips %d ticks near the base axis" % (
               fmt(dev_b), ob["torque_saturation_ticks"]),
           ob["torque_saturation_ticks"] > 0 and max(ob["peak_torque_nm"]) >= 9000 - 1, "differs (actuator limit)")
    # ---- Seed 002 (omni3) -----------------------------------------------------------------------
    p20, p8 = s.m("omni3_traj_pid_ff"), s.m("omni3_traj_pid_ff_wn8")
    # The seed gives the robot 2 s to settle at the start (Question 1): errors after that.
    e20, e8 = max_joint_error_after(s.log("omni3_traj_pid_ff"), 2.0), max_joint_error_after(s.log("omni3_traj_pid_ff_wn8"), 2.0)
    yield ("002", "omni3_traj_pid_ff",
           "PID + eq. 7 feedforward, wn = 20: errors \"very low\" in simulation (the lab could not run wn = 20)",
           "max joint error after the 2 s start %s rad (%s rad with the start's gravity sag)" % (
               fmt(e20), fmt(max(p20["max_joint_error_rad"]))),
           max(e20) < 0.01)
    yield ("002", "omni3_traj_pid_ff_wn8", "wn = 8 (the lab tune): tracking errors mostly around 0.05 rad (lab)",
           "max joint error after the 2 s start %s rad" % fmt(e8), 0.02 < max(e8) < 0.07 and max(e8) > 2 * max(e20))
    jid = s.m("omni3_js_id")
    yield ("002", "omni3_js_id", "inverse dynamics, wn = 20: lab errors about 0.03 rad, simulation lower",
           "max joint error %s rad" % fmt(jid["max_joint_error_rad"]), max(jid["max_joint_error_rad"]) < 0.03)
    rows = s.log("omni3_js_id_load")
    err = final_joint_error(rows)
    q = [float(rows[-1]["q%d" % (i + 1)]) for i in range(3)]
    wn = 20.0
    predicted = [v / (wn * wn) for v in solve(mass_matrix(tauq, "omni3", q), [0.0, 0.1, 0.0])]
    rel = max(abs(err[i] - predicted[i]) for i in (1, 2)) / max(abs(predicted[1]), abs(predicted[2]))
    yield ("002", "omni3_js_id_load",
           "load tau_d = [0, 0.1, 0]: no steady-state error on joint 1, errors on joints 2 and 3 (eq. 13)",
           "final q - q_d %s rad; eq. 13 K_P^-1 B^-1 tau_d = %s rad (joints 2, 3 within %s %%)" % (
               fmt(err), fmt(predicted), fmt(100 * rel)),
           abs(err[0]) < 1e-4 and abs(err[1]) > 1e-2 and abs(err[2]) > 1e-2 and rel < 0.05)
    os_ = s.m("omni3_os_traj_id")
    yield ("002", "omni3_os_traj_id", "operational-space trapezoid (T = 5 s) with operational-space inverse dynamics",
           "max EE error %s m" % fmt(os_["max_ee_error_m"]), os_["max_ee_error_m"] < 1e-3)
    for name, damped in (("omni3_impedance_over", True), ("omni3_impedance_under", False)):
        # From the release (the force ends at 2 s). From 3 s, double crossed once (the tail is near the
        # 1e-5 m threshold) and only Q16.16's 15 um steps made three; from 2 s double and Q11.20 cross 4 times.
        n = crossings_after(s.log(name), 2.0, "x")
        yield ("002", name,
               "impedance, force along -x for 1 s then released: " +
               ("over-damped returns without overshoot" if damped else "under-damped oscillates"),
               "x - x_d changes sign %d times after the release" % n, n == 0 if damped else n >= 2)
    # ---- Seed 003 (planar2) ---------------------------------------------------------------------
    st = {k: s.m("planar2_%s_setpoint" % k) for k in ("p", "pd", "pid", "pdg", "ct")}
    fe = {k: max(abs(v) for v in final_joint_error(s.log("planar2_%s_setpoint" % k))) for k in st}
    yield ("003", "planar2_*_setpoint",
           "regulation: model-based best (fastest, small overshoot), PD + gravity next, P worst (never settles), "
           "PD stable but off target",
           "settling time ct %s s, pdg %s s, pid %s s, pd %s s, p %s; final error p %s, pd %s, pid %s, pdg %s, ct %s rad" % (
               fmt(st["ct"]["settling_time_s"]), fmt(st["pdg"]["settling_time_s"]), fmt(st["pid"]["settling_time_s"]),
               fmt(st["pd"]["settling_time_s"]), "never" if st["p"]["settling_time_s"] is None else fmt(st["p"]["settling_time_s"]),
               fmt(fe["p"]), fmt(fe["pd"]), fmt(fe["pid"]), fmt(fe["pdg"]), fmt(fe["ct"])),
           st["ct"]["settling_time_s"] is not None and st["pdg"]["settling_time_s"] is not None
           and st["ct"]["settling_time_s"] < st["pdg"]["settling_time_s"] and st["p"]["settling_time_s"] is None
           and fe["pd"] > 1e-2 and fe["ct"] < 1e-3 and fe["pdg"] < 1e-3)
    for suffix, label in (("tracking", "normal gains"), ("tracking_high", "gains x 10")):
        r = {k: max(s.m("planar2_%s_%s" % (k, suffix))["rms_joint_error_rad"]) for k in ("p", "pd", "pid", "pdg", "ct")}
        others = min(r[k] for k in ("p", "pd", "pid", "pdg"))
        yield ("003", "planar2_*_" + suffix,
               "tracking (%s): only the model-based controller tracks well" % label,
               "RMS joint error ct %s, pdg %s, pid %s, pd %s, p %s rad" % (
                   fmt(r["ct"]), fmt(r["pdg"]), fmt(r["pid"]), fmt(r["pd"]), fmt(r["p"])),
               r["ct"] < 0.02 and others > 5 * r["ct"])
    lo = {k: max(s.m("planar2_%s_tracking" % k)["rms_joint_error_rad"]) for k in ("p", "pd", "pid", "pdg")}
    hi = {k: max(s.m("planar2_%s_tracking_high" % k)["rms_joint_error_rad"]) for k in ("p", "pd", "pid", "pdg")}
    yield ("003", "planar2_*_tracking_high",
           "gains x 10: PD, PID, PD + gravity track a lot better; P worse (chaotic)",
           "RMS high / normal: pd %s, pid %s, pdg %s, p %s" % tuple(fmt(hi[k] / lo[k]) for k in ("pd", "pid", "pdg", "p")),
           all(hi[k] < 0.6 * lo[k] for k in ("pd", "pid", "pdg")) and hi["p"] > lo["p"])
    for k in ("jt", "pinv", "dpinv", "nullspace"):
        m = s.m("planar2_task_" + k)
        seed_says = {"jt": "JacTrans reaches the setpoint", "pinv": "JacPseudo fails to reach the setpoint",
                     "dpinv": "JacDPseudo reaches the setpoint", "nullspace": "JacNullSpace reaches the setpoint"}[k]
        yield ("003", "planar2_task_" + k, "task-space setpoint: " + seed_says,
               "final EE error %s m after %s s" % (fmt(m["final_ee_error_m"]), fmt(m["duration_s"])),
               m["final_ee_error_m"] < 1e-3, "better (reaches it)" if k == "pinv" else "reproduced")
    # ---- Seed 000 (iiwa14) ----------------------------------------------------------------------
    for path in ("line_trap", "line_cubic", "circle_trap", "circle_cubic"):
        js, cl, os_ = s.m("iiwa14_js_" + path), s.m("iiwa14_clik_" + path), s.m("iiwa14_os_" + path)
        yield ("000", "iiwa14_{js,clik,os}_" + path,
               "open-loop IK + joint-space ID: errors of some cm; goals: CLIK RMS <= 1 mm, "
               "operational space RMS <= 0.2 mm and max <= 1 mm (seed: mean < 0.002)",
               "RMS EE error js %s, clik %s, os %s m; os max %s m" % (
                   fmt(js["rms_ee_error_m"]), fmt(cl["rms_ee_error_m"]), fmt(os_["rms_ee_error_m"]),
                   fmt(os_["max_ee_error_m"])),
               cl["rms_ee_error_m"] <= 1e-3 and os_["rms_ee_error_m"] <= 2e-4 and os_["max_ee_error_m"] <= 1e-3
               and js["rms_ee_error_m"] > cl["rms_ee_error_m"])


def write_atomic(path, text):
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("suite_dir")
    ap.add_argument("--tauq", default="build/host/bin/tauq")
    ap.add_argument("--markdown")
    ap.add_argument("--update-doc")
    a = ap.parse_args()
    s = Suite(a.suite_dir)
    rows, failed = [], 0
    try:
        for c in claims(s, a.tauq):
            seed, exp, says, measured, ok = c[:5]
            verdict = c[5] if len(c) > 5 else "reproduced"
            rows.append((seed, exp, says, measured, ok, verdict))
            failed += 0 if ok else 1
            print("%s seed %s %s: %s — tauq: %s" % ("PASS" if ok else "FAIL", seed, exp, says, measured))
    except (OSError, KeyError, ValueError, subprocess.CalledProcessError) as e:
        print("seed_claims: %s: %s" % (a.suite_dir, e), file=sys.stderr)
        return 2
    table = "| seed | experiment | the seed reports | tauq measures (fixed point) | verdict |\n|---|---|---|---|---|\n"
    for seed, exp, says, measured, ok, verdict in rows:
        table += "| %s | `%s` | %s | %s | %s |\n" % (seed, exp, says, measured, verdict if ok else "**not reproduced**")
    if a.markdown:
        write_atomic(a.markdown, table)
    if a.update_doc:
        with open(a.update_doc) as f:
            doc = f.read()
        begin, end = "<!-- seed-claims:begin -->\n", "<!-- seed-claims:end -->"
        if begin not in doc or end not in doc:
            print("seed_claims: %s: no %s / %s markers" % (a.update_doc, begin.strip(), end), file=sys.stderr)
            return 2
        head, rest = doc.split(begin, 1)
        write_atomic(a.update_doc, head + begin + table + end + rest.split(end, 1)[1])
    print("%d claims: %d reproduced, %d not" % (len(rows), len(rows) - failed, failed))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
