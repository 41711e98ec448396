#!/usr/bin/python3
"""Validation figure of `tauq identify` (docs/identification.md).

    identify_plot.py VALIDATION.csv OUT_DIR

VALIDATION.csv (written by tauq identify): t, then tau<j>, tau_pred<j> per
joint: the measured (filtered) torque of the held-out log and the torque the
identified model predicts from its motion. Writes OUT_DIR/validation_tau.png:
one panel per joint, both torques and their difference.

Needs Debian's python3-numpy and python3-matplotlib (run with /usr/bin/python3).
"""
import os
import sys

try:
    import numpy as np
    import matplotlib

    matplotlib.use("Agg")  # files only, no display
    import matplotlib.pyplot as plt
except ImportError as error:
    sys.stderr.write("identify_plot: %s (python %s): install Debian's python3-matplotlib and python3-numpy "
                     "(make deps) and run it with /usr/bin/python3\n" % (error, sys.executable))
    sys.exit(3)


def main(argv):
    if len(argv) != 3:
        sys.stderr.write(__doc__)
        return 2
    data = np.genfromtxt(argv[1], delimiter=",", names=True)
    names = data.dtype.names
    joints = sum(1 for n in names if n.startswith("tau_pred"))
    fig, axes = plt.subplots(joints, 1, figsize=(10, 2.2 * joints), sharex=True, squeeze=False)
    t = data["t"]
    for j in range(joints):
        ax = axes[j][0]
        meas = data["tau%d" % (j + 1)]
        pred = data["tau_pred%d" % (j + 1)]
        rms = np.sqrt(np.mean(meas ** 2))
        err = np.sqrt(np.mean((pred - meas) ** 2))
        ax.plot(t, meas, label="measured", linewidth=1.2)
        ax.plot(t, pred, "--", label="predicted (identified model)", linewidth=1.0)
        ax.plot(t, pred - meas, label="difference", linewidth=0.8)
        ax.set_ylabel("τ%d [N·m]" % (j + 1))
        ax.set_title("joint %d: RMS error %.3g N·m (%.2f %% of %.3g N·m RMS)"
                     % (j + 1, err, 100 * err / max(rms, 1e-12), rms), fontsize=9)
        ax.grid(True, alpha=0.3)
        if j == 0:
            ax.legend(fontsize=8, loc="upper right")
    axes[-1][0].set_xlabel("t [s]")
    fig.tight_layout()
    out = os.path.join(argv[2], "validation_tau.png")
    fig.savefig(out + ".tmp.png", dpi=110)
    os.replace(out + ".tmp.png", out)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
