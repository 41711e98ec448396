#!/usr/bin/python3
"""Scatter figures of a tauq sweep (called by `tauq sweep report`; docs/sweeps.md).

    sweep_plot.py TABLE.csv METRICS.tsv OUT_DIR SWEEP_NAME

TABLE.csv (written by tauq): index, verdict, group, one column per varied
scenario field, one per metric. METRICS.tsv: metric name, "max" or "min"
(which way is worse), then its expect: bound(s) if any. Writes
OUT_DIR/<metric>.png: the metric against every parameter that varies as a
number, one panel each; colour = grid point (group), x = a failed run.

Needs Debian's python3-numpy and python3-matplotlib (run with /usr/bin/python3).
"""
import csv
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")  # files only, no display
    import matplotlib.pyplot as plt
except ImportError as error:
    sys.stderr.write("sweep_plot: %s (python %s): install Debian's python3-matplotlib (make deps) "
                     "and run it with /usr/bin/python3\n" % (error, sys.executable))
    sys.exit(3)

DPI = 100


def number(text):
    try:
        v = float(text)
    except ValueError:
        return None
    return v if math.isfinite(v) else None


def main(table, metrics_file, out_dir, name):
    with open(table) as f:
        rows = list(csv.DictReader(f))
    header = list(rows[0].keys()) if rows else []
    metrics = []
    with open(metrics_file) as f:
        for line in f:
            parts = line.rstrip("\n").split("\t")
            metrics.append((parts[0], parts[1], [float(b) for b in parts[2:] if b not in ("", "null")]))
    metric_names = {m[0] for m in metrics}
    params = [h for h in header[3:] if h not in metric_names]
    # Parameters that vary as numbers (a grid of names, e.g. a controller variant, is the colour instead).
    numeric = []
    for p in params:
        values = [number(r[p]) for r in rows]
        if all(v is not None for v in values) and len(set(values)) > 1:
            numeric.append(p)
    groups = sorted({r["group"] for r in rows}, key=lambda g: [r["group"] for r in rows].index(g))
    colours = plt.get_cmap("tab10").colors
    for metric, worse, bounds in metrics:
        ys = [number(r[metric]) for r in rows]
        if not numeric or all(y is None for y in ys):
            continue
        cols = min(3, len(numeric))
        lines = (len(numeric) + cols - 1) // cols
        fig, axes = plt.subplots(lines, cols, figsize=(4.2 * cols + 2.2, 3.2 * lines), squeeze=False)
        for k, p in enumerate(numeric):
            ax = axes[k // cols][k % cols]
            for g_index, g in enumerate(groups):
                colour = colours[g_index % len(colours)]
                for failed in (False, True):
                    pts = [(number(r[p]), number(r[metric])) for r in rows
                           if r["group"] == g and (r["verdict"] != "pass") == failed and number(r[metric]) is not None]
                    if not pts:
                        continue
                    ax.scatter([x for x, _ in pts], [y for _, y in pts], s=14 if not failed else 22,
                               marker="x" if failed else "o", color=colour, alpha=0.75,
                               label=(g + (" (fail)" if failed else "")) if k == 0 else None)
            for b in sorted(set(bounds)):
                ax.axhline(b, color="#c62828", linestyle="--", linewidth=1)
            ax.set_xlabel(p)
            ax.set_ylabel(metric)
            ax.grid(True, alpha=0.3)
        for k in range(len(numeric), lines * cols):
            axes[k // cols][k % cols].axis("off")
        fig.suptitle("%s: %s (worst joint; %s is worse; dashed: the expect: bound)" %
                     (name, metric, "lower" if worse == "min" else "higher"), fontsize=10)
        handles, labels = axes[0][0].get_legend_handles_labels()
        if handles:
            fig.legend(handles, labels, loc="center right", fontsize=8)
        fig.tight_layout(rect=(0, 0, 1 - 2.0 / (4.2 * cols + 2.2), 0.95))
        fig.savefig(os.path.join(out_dir, metric + ".png"), dpi=DPI)
        plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 5:
        sys.stderr.write(__doc__)
        sys.exit(2)
    main(*sys.argv[1:])
