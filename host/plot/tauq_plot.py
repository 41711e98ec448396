#!/usr/bin/python3
"""Figures of tauq SIL runs (called by `tauq plot` and `tauq report`; docs/plots.md).

    tauq_plot.py --jobs JOBS.tsv

Each line of JOBS.tsv: OUT_DIR, then pairs RUN_DIR FK_FILE, tab-separated.
A job with one run writes that run's figures into OUT_DIR; a job with several
runs writes overlays (compare_*.png) comparing them. RUN_DIR holds log.csv and
metrics.json as `tauq sil` writes them (docs/metrics.md); tauq has validated
them already. FK_FILE (written by tauq) is the end effector at q_des by the
firmware's forward kinematics, one row per log record, which is the desired
EE path of joint-space runs (their log has no Cartesian reference).

Needs Debian's python3-numpy and python3-matplotlib (run with /usr/bin/python3).
"""
import json
import os
import sys
import textwrap

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")  # files only, no display
    import matplotlib.pyplot as plt
except ImportError as error:
    sys.stderr.write("tauq_plot: %s (python %s): install Debian's python3-matplotlib and python3-numpy "
                     "(make deps) and run it with /usr/bin/python3\n" % (error, sys.executable))
    sys.exit(3)

DPI = 100
SIZE = (9.0, 5.0)  # inches: 900 x 500 pixels (legend on the right)
JOINT_COLOURS = plt.get_cmap("tab10").colors
AXES = ("x", "y", "z")


class Run:
    """One SIL run: the log's columns as arrays (K records; joint arrays K x N)."""

    def __init__(self, run_dir, fk_file):
        with open(os.path.join(run_dir, "metrics.json")) as f:
            meta = json.load(f)
        self.scenario = meta["scenario"]
        self.robot = meta["robot"]
        self.controller = meta["controller"]
        self.scalar = meta.get("scalar") or ""
        log = os.path.join(run_dir, "log.csv")
        with open(log) as f:
            header = f.readline().strip().split(",")
        numeric = [i for i, name in enumerate(header) if name != "state"]
        data = np.loadtxt(log, delimiter=",", skiprows=1, usecols=numeric, ndmin=2)
        col = {header[i]: data[:, j] for j, i in enumerate(numeric)}
        self.dof = 0
        while "q%d" % (self.dof + 1) in col:
            self.dof += 1
        joints = lambda name: np.column_stack([col["%s%d" % (name, i + 1)] for i in range(self.dof)])
        self.t = col["t"]
        self.q, self.qd = joints("q"), joints("qd")
        self.q_des, self.qd_des = joints("q_des"), joints("qd_des")
        self.tau = joints("tau")
        self.x = np.column_stack([col[a] for a in AXES])
        x_des = np.column_stack([col[a + "_des"] for a in AXES])
        self.e_norm = col["e_norm"]
        self.prismatic = [False] * self.dof
        with open(fk_file) as f:
            first = f.readline()
        if first.startswith("# joints "):
            self.prismatic = [k == "P" for k in first[len("# joints "):].strip().split(",")]
        fk = np.loadtxt(fk_file, delimiter=",", skiprows=2 if first.startswith("#") else 1, ndmin=2)
        cartesian = np.all(np.isfinite(x_des), axis=1)
        # The Cartesian reference where the run has one, else the EE at q_des.
        self.x_des = np.where(cartesian[:, None], x_des, fk)
        self.desired_source = "x_des" if cartesian.all() else ("FK(q_des)" if not cartesian.any() else
                                                               "x_des / FK(q_des)")
        self.xd = derivative(self.x, self.t)
        self.xd_des = derivative(self.x_des, self.t)
        self.speed = np.linalg.norm(self.xd, axis=1)
        self.speed_des = np.linalg.norm(self.xd_des, axis=1)
        self.ee_error = np.linalg.norm(self.x - self.x_des, axis=1)

    def label(self):
        return "%s\n(%s)" % (self.scenario, self.controller)

    def title(self):
        return "%s — controller %s, %s, %s" % (self.scenario, self.controller, self.robot, self.scalar)

    def joint_unit(self, i, kind):
        units = {"pos": ("rad", "m"), "vel": ("rad/s", "m/s"), "tau": ("N·m", "N")}[kind]
        return units[1] if self.prismatic[i] else units[0]

    def unit_label(self, kind):
        """One unit for all joints, or 'rad or m' when the chain mixes kinds."""
        units = sorted({self.joint_unit(i, kind) for i in range(self.dof)})
        return " or ".join(units)


def derivative(x, t):
    """dx/dt by central differences (one-sided at the ends); the log samples every tick."""
    if len(t) < 2:
        return np.zeros_like(x)
    return np.gradient(x, t, axis=0)


def new_figure(title, rows=1, sharex=True):
    fig, axes = plt.subplots(rows, 1, figsize=(SIZE[0], SIZE[1] if rows <= 3 else 1.6 * rows + 1.0),
                             sharex=sharex, squeeze=False)
    fig.suptitle(wrap(title), fontsize=10)
    return fig, axes[:, 0]


def wrap(title):
    return "\n".join(textwrap.wrap(title, 95))


def save(fig, out_dir, name):
    fig.subplots_adjust(left=0.1, right=0.72, top=0.88, bottom=0.1)
    fig.savefig(os.path.join(out_dir, name), dpi=DPI)
    plt.close(fig)
    return name


def finish_axes(ax, ylabel, legend=True):
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)
    if legend:  # outside, on the right: never over the curves
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), borderaxespad=0.0)


def equal_3d(ax, points):
    """Equal scale on the three axes (a planar arm's path is flat, not stretched)."""
    finite = points[np.all(np.isfinite(points), axis=1)]
    lo, hi = finite.min(axis=0), finite.max(axis=0)
    half = max(float((hi - lo).max()) / 2, 1e-3)
    mid = (lo + hi) / 2
    ax.set_xlim(mid[0] - half, mid[0] + half)
    ax.set_ylim(mid[1] - half, mid[1] + half)
    ax.set_zlim(mid[2] - half, mid[2] + half)
    ax.set_box_aspect((1, 1, 1))


# ---------------------------------------------------------------------------
# One run


def plot_joint_signal(run, out_dir, name, quantity, actual, desired, kind):
    fig, (ax,) = new_figure("%s: %s" % (run.title(), quantity))
    for i in range(run.dof):
        c = JOINT_COLOURS[i % 10]
        ax.plot(run.t, actual[:, i], color=c, lw=1.4, label="joint %d" % (i + 1))
        if desired is not None:
            ax.plot(run.t, desired[:, i], color=c, lw=1.0, ls="--", label="joint %d desired" % (i + 1))
    ax.set_xlabel("t (s)")
    finish_axes(ax, "%s (%s)" % (quantity, run.unit_label(kind)))
    return save(fig, out_dir, name)


def plot_ee_axes(run, out_dir, name, quantity, actual, desired, unit):
    fig, (ax,) = new_figure("%s: %s" % (run.title(), quantity))
    for a in range(3):
        c = JOINT_COLOURS[a]
        ax.plot(run.t, actual[:, a], color=c, lw=1.4, label=AXES[a])
        ax.plot(run.t, desired[:, a], color=c, lw=1.0, ls="--", label="%s desired (%s)" % (AXES[a], run.desired_source))
    ax.set_xlabel("t (s)")
    finish_axes(ax, "%s (%s)" % (quantity, unit))
    return save(fig, out_dir, name)


def plot_ee_speed(run, out_dir):
    fig, (ax,) = new_figure("%s: end-effector speed" % run.title())
    ax.plot(run.t, run.speed, color="C0", lw=1.4, label="|dx/dt| measured")
    ax.plot(run.t, run.speed_des, color="k", lw=1.0, ls="--", label="|dx_des/dt| desired (%s)" % run.desired_source)
    ax.set_xlabel("t (s)")
    finish_axes(ax, "EE speed (m/s)")
    return save(fig, out_dir, "ee_speed.png")


def plot_path_3d(runs, out_dir, name, title):
    fig = plt.figure(figsize=SIZE)
    ax = fig.add_subplot(projection="3d")
    fig.suptitle(wrap(title), fontsize=10)
    points = []
    for k, run in enumerate(runs):
        c = "C0" if len(runs) == 1 else "C%d" % (k % 10)
        suffix = "" if len(runs) == 1 else " " + run.label()
        ax.plot(run.x[:, 0], run.x[:, 1], run.x[:, 2], color=c, lw=1.6, label="measured" + suffix)
        ax.plot(run.x_des[:, 0], run.x_des[:, 1], run.x_des[:, 2], color="k" if len(runs) == 1 else c, lw=1.0,
                ls="--", label="desired (%s)%s" % (run.desired_source, suffix))
        ax.scatter(*run.x[0], color="g", marker="o", s=40, label="start" if k == 0 else None)
        ax.scatter(*run.x[-1], color="r", marker="s", s=40, label="end" if k == 0 else None)
        ax.scatter(*run.x_des[-1], color="k", marker="*", s=70, label="final target" if k == 0 else None)
        points += [run.x, run.x_des]
    equal_3d(ax, np.vstack(points))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.05, 1.0))
    return save(fig, out_dir, name)


def plot_error_norm(runs, out_dir, name, title):
    fig, axes = new_figure(title, rows=2)
    for k, run in enumerate(runs):
        c = "C%d" % (k % 10)
        suffix = run.label() if len(runs) > 1 else "controller error norm"
        axes[0].plot(run.t, run.e_norm, color=c, lw=1.3, label=suffix)
        axes[1].plot(run.t, run.ee_error, color=c, lw=1.3,
                     label=run.label() if len(runs) > 1 else "desired: %s" % run.desired_source)
    # The controller's own error: joint error (rad) for joint-space, task error (m) for task-space controllers.
    finish_axes(axes[0], "e_norm (rad or m)")
    finish_axes(axes[1], "EE error |x - x_des| (m)", legend=len(runs) == 1)
    axes[1].set_xlabel("t (s)")
    return save(fig, out_dir, name)


def single_run_figures(run, out_dir):
    return [
        plot_joint_signal(run, out_dir, "joint_positions.png", "joint positions", run.q, run.q_des, "pos"),
        plot_joint_signal(run, out_dir, "joint_velocities.png", "joint velocities", run.qd, run.qd_des, "vel"),
        plot_ee_axes(run, out_dir, "ee_position.png", "end-effector position", run.x, run.x_des, "m"),
        plot_ee_axes(run, out_dir, "ee_velocity.png", "end-effector velocity", run.xd, run.xd_des, "m/s"),
        plot_ee_speed(run, out_dir),
        plot_path_3d([run], out_dir, "ee_path_3d.png", "%s: end-effector path" % run.title()),
        plot_joint_signal(run, out_dir, "joint_torques.png", "joint torques (commanded)", run.tau, None, "tau"),
        plot_error_norm([run], out_dir, "error_norm.png", "%s: error norms" % run.title()),
    ]


# ---------------------------------------------------------------------------
# Several runs: overlays, one colour per run, one panel per joint or axis


def same_reference(runs, attr):
    first = getattr(runs[0], attr)
    return all(getattr(r, attr).shape == first.shape and np.allclose(getattr(r, attr), first, equal_nan=True)
               for r in runs[1:])


def compare_title(runs, quantity):
    robots = sorted({r.robot for r in runs})
    return "%s compared (%s): %s" % (quantity, ", ".join(robots),
                                     ", ".join("%s [%s]" % (r.scenario, r.controller) for r in runs))


def compare_panels(runs, out_dir, name, quantity, actual, desired, kind, count, panel_label):
    fig, axes = new_figure(compare_title(runs, quantity), rows=count)
    shared = desired is not None and same_reference(runs, desired)
    for i in range(count):
        ax = axes[i]
        for k, run in enumerate(runs):
            c = "C%d" % (k % 10)
            ax.plot(run.t, getattr(run, actual)[:, i], color=c, lw=1.3, label=run.label() if i == 0 else None)
            if desired is not None and (not shared or k == 0):
                ax.plot(run.t, getattr(run, desired)[:, i], color="k" if shared else c, lw=1.0, ls="--",
                        label=("desired" if shared else run.label() + " desired") if i == 0 else None)
        unit = runs[0].joint_unit(i, kind) if kind else "m" if actual == "x" else "m/s"
        finish_axes(ax, "%s (%s)" % (panel_label(i), unit), legend=(i == 0))
    axes[-1].set_xlabel("t (s)")
    return save(fig, out_dir, name)


def compare_speed(runs, out_dir):
    fig, (ax,) = new_figure(compare_title(runs, "end-effector speed"))
    shared = same_reference(runs, "speed_des")
    for k, run in enumerate(runs):
        c = "C%d" % (k % 10)
        ax.plot(run.t, run.speed, color=c, lw=1.3, label=run.label())
        if not shared or k == 0:
            ax.plot(run.t, run.speed_des, color="k" if shared else c, lw=1.0, ls="--",
                    label="desired" if shared else run.label() + " desired")
    ax.set_xlabel("t (s)")
    finish_axes(ax, "EE speed (m/s)")
    return save(fig, out_dir, "compare_ee_speed.png")


def comparison_figures(runs, out_dir):
    n = runs[0].dof
    joint = lambda symbol: (lambda i: "%s%d" % (symbol, i + 1))
    return [
        compare_panels(runs, out_dir, "compare_joint_positions.png", "joint positions", "q", "q_des", "pos", n,
                       joint("q")),
        compare_panels(runs, out_dir, "compare_joint_velocities.png", "joint velocities", "qd", "qd_des", "vel", n,
                       joint("dq/dt ")),
        compare_panels(runs, out_dir, "compare_joint_torques.png", "joint torques", "tau", None, "tau", n,
                       joint("tau")),
        compare_panels(runs, out_dir, "compare_ee_position.png", "end-effector position", "x", "x_des", None, 3,
                       lambda a: AXES[a]),
        compare_speed(runs, out_dir),
        plot_path_3d(runs, out_dir, "compare_ee_path_3d.png", compare_title(runs, "end-effector path")),
        plot_error_norm(runs, out_dir, "compare_error_norm.png", compare_title(runs, "error norms")),
    ]


def main(argv):
    if len(argv) != 3 or argv[1] != "--jobs":
        sys.stderr.write("usage: tauq_plot.py --jobs JOBS.tsv (called by tauq plot / tauq report)\n")
        return 2
    with open(argv[2]) as f:
        jobs = [line.rstrip("\n").split("\t") for line in f if line.strip()]
    for job in jobs:
        out_dir, pairs = job[0], job[1:]
        if not pairs or len(pairs) % 2:
            sys.stderr.write("tauq_plot: bad job line %r\n" % "\t".join(job))
            return 2
        runs = [Run(pairs[i], pairs[i + 1]) for i in range(0, len(pairs), 2)]
        os.makedirs(out_dir, exist_ok=True)
        if len(runs) == 1:
            single_run_figures(runs[0], out_dir)
        else:
            comparison_figures(runs, out_dir)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
