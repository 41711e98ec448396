#!/usr/bin/python3
"""The acceleration and jerk of a `tauq traj joint` CSV (docs/trajectories.md).

    traj_jerk_figure.py CSV OUT.png [--jmax J] [--title TEXT]

Plots q1..qN, qd1..qdN, qdd1..qddN and the jerk as the difference of qdd
between rows over the row period; with --jmax, the limit as dashed lines
and a check: exit 1 if any jerk exceeds it by more than 2 LSB of Q16.16
per row period. Needs Debian's python3-matplotlib and python3-numpy.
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
    a = ap.parse_args()
    with open(a.csv) as f:
        rows = list(csv.DictReader(f))
    if len(rows) < 3:
        sys.stderr.write("traj_jerk_figure: %s: fewer than 3 rows\n" % a.csv)
        return 2
    n = sum(1 for k in rows[0] if k.startswith("qdd"))
    t = np.array([float(r["t"]) for r in rows])
    col = lambda name: np.array([float(r[name]) for r in rows])
    dt = t[1] - t[0]
    fig, ax = plt.subplots(4, 1, sharex=True, figsize=(8, 9))
    worst = 0.0
    for i in range(1, n + 1):
        qdd = col("qdd%d" % i)
        jerk = np.diff(qdd) / dt
        worst = max(worst, float(np.max(np.abs(jerk))))
        ax[0].plot(t, col("q%d" % i), label="joint %d" % i)
        ax[1].plot(t, col("qd%d" % i))
        ax[2].plot(t, qdd)
        ax[3].plot(t[1:], jerk)
    for k, label in enumerate(["q (rad)", "q̇ (rad/s)", "q̈ (rad/s²)", "jerk Δq̈/Δt (rad/s³)"]):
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
    if a.jmax > 0 and worst > a.jmax + 2 / 65536 / dt:
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
