#!/usr/bin/python3
"""The acceleration and jerk of a `tauq traj joint` CSV or of the reference in a SIL/PIL log.csv (docs/trajectories.md).

    traj_jerk_figure.py CSV OUT.png [--jmax J] [--title TEXT] [--mark T1,T2,...]

A `tauq traj joint` CSV: plots q1..qN, qd1..qdN, qdd1..qddN and the jerk as
the difference of qdd between rows over the row period. A run's log.csv
(columns q_desI, qd_desI): the reference q_des, qd_des, its acceleration
Δqd_des/Δt and its jerk, the second difference of qd_des over 5 ms (the
logged reference carries no acceleration, and its Q16.16 qd_des over one
tick squared would be 30 rad/s³ of noise at 1 kHz; the metric
peak_ref_jerk of docs/metrics.md is the same), with the measured q
dotted. --mark draws the instants of the scenario's commands. With
--jmax, the limit as dashed lines and a check: exit 1 if any jerk exceeds
it by more than 2 LSB of Q16.16 qdd per row period (a traj CSV), or 3 LSB
of qd_des per 5 ms squared (a log). Needs Debian's python3-matplotlib and
python3-numpy.
"""
import argparse
import csv
import sys

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as error:
    sys.stderr.write("traj_jerk_figure: %s: install Debian's python3-matplotlib and python3-numpy (make deps)\n" % error)
    sys.exit(3)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("out")
    ap.add_argument("--jmax", type=float, default=0)
    ap.add_argument("--title", default="")
    ap.add_argument("--mark", default="", help="instants (s) to mark, comma-separated")
    a = ap.parse_args()
    with open(a.csv) as f:
        rows = list(csv.DictReader(f))
    if len(rows) < 3:
        sys.stderr.write("traj_jerk_figure: %s: fewer than 3 rows\n" % a.csv)
        return 2
    log = "qd_des1" in rows[0]
    n = sum(1 for k in rows[0] if k.startswith("qd_des" if log else "qdd"))
    t = np.array([float(r["t"]) for r in rows])
    col = lambda name: np.array([float(r[name]) for r in rows])
    dt = t[1] - t[0]
    w = max(1, int(round(0.005 / dt)))  # a log's jerk span, rows
    fig, ax = plt.subplots(4, 1, sharex=True, figsize=(8, 9))
    worst = 0.0
    for i in range(1, n + 1):
        if log:
            qd = col("qd_des%d" % i)
            qdd = np.diff(qd) / dt
            tq, tj = t[1:], t[w:-w]
            ax[0].plot(t, col("q%d" % i), ":", color="gray", linewidth=0.8)
            q = col("q_des%d" % i)
            jerk = (qd[2 * w:] - 2 * qd[w:-w] + qd[:-2 * w]) / (w * dt) ** 2
        else:
            qd, qdd, q = col("qd%d" % i), col("qdd%d" % i), col("q%d" % i)
            tq, tj = t, t[1:]
            jerk = np.diff(qdd) / dt
        worst = max(worst, float(np.max(np.abs(jerk))))
        ax[0].plot(t, q, label="joint %d" % i)
        ax[1].plot(t, qd)
        ax[2].plot(tq, qdd)
        ax[3].plot(tj, jerk)
    for m in [float(x) for x in a.mark.split(",") if x.strip()]:
        for axis in ax:
            axis.axvline(m, color="r", linestyle=":", linewidth=0.8)
    labels = ["q_des, q dotted (rad)", "q̇_des (rad/s)", "Δq̇_des/Δt (rad/s²)", "jerk Δ²q̇_des / (5 ms)² (rad/s³)"] if log \
        else ["q (rad)", "q̇ (rad/s)", "q̈ (rad/s²)", "jerk Δq̈/Δt (rad/s³)"]
    for k, label in enumerate(labels):
        ax[k].set_ylabel(label)
        ax[k].grid(True, alpha=0.3)
    if a.jmax > 0:
        for s in (1, -1):
            ax[3].axhline(s * a.jmax, color="k", linestyle="--", linewidth=0.8)
    ax[0].legend(loc="best", fontsize=8)
    ax[3].set_xlabel("t (s)")
    fig.suptitle(a.title or a.csv)
    fig.tight_layout()
    fig.savefig(a.out, dpi=90)
    print("%s: %d rows, %d joints, peak |jerk| %.4f rad/s³%s" % (a.out, len(rows), n, worst,
          " (limit %g)" % a.jmax if a.jmax > 0 else ""))
    if a.jmax > 0 and worst > a.jmax + (3 / 65536 / (w * dt) ** 2 if log else 2 / 65536 / dt):
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
