#!/usr/bin/env python3
"""The fault matrix of docs/safety.md from a SIL suite run of host/scenarios/faults/
and PIL runs of the link faults in host/scenarios/faults_link/ (each into PIL_OUT/NAME):

    build/host/bin/tauq suite host/scenarios/faults -o OUT
    tests/safety/test_link_faults.sh --out PIL_OUT    # the PIL runs
    tests/safety/fault_matrix.py --sil OUT [--pil PIL_OUT]   # print the table
    tests/safety/fault_matrix.py --sil OUT --pil PIL_OUT --update-doc docs/safety.md

One row per run: the injected fault, the robot, the fault code the scenario
expects and the codes the firmware latched, the ticks from injection to the
latched fault, the largest joint excursion from then to the end of the run
(stopping distance), the peak torque as a share of the joint's effort limit
and the final state. Exits 1 if a run is missing or a torque exceeded its limit.
"""
import argparse
import csv
import glob
import json
import os
import re
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
BEGIN, END = "<!-- fault-matrix:begin -->", "<!-- fault-matrix:end -->"


def efforts(robot):
    text = open(os.path.join(ROOT, "plant", "robots", robot + ".urdf")).read()
    return [float(e) for e in re.findall(r'<limit [^>]*effort="([^"]+)"', text)]


def expected_code(yaml_path):
    text = open(yaml_path).read()
    if "faults: {none: true}" in text:
        return "none"
    m = re.search(r"faults: \{includes: \[([a-z_]+)\]\}", text)
    return m.group(1) if m else "?"


def rows(out, scenario_dir):
    table, bad = [], []
    for path in sorted(glob.glob(os.path.join(ROOT, "host", "scenarios", scenario_dir, "*.yaml"))):
        name = os.path.splitext(os.path.basename(path))[0]
        robot, fault = name.split("_", 1)
        mfile = os.path.join(out, name, "metrics.json")
        if not os.path.exists(mfile):
            bad.append(name + ": no metrics.json")
            continue
        m = json.load(open(mfile))
        lim = efforts(robot)
        share = max(abs(t) / l for t, l in zip(m["peak_torque_nm"], lim))
        if share > 1 + 1e-9:
            bad.append("%s: torque %.1f %% of its limit" % (name, 100 * share))
        # The states the run went through, in order.
        states = []
        with open(os.path.join(out, name, "log.csv")) as f:
            for r in csv.DictReader(f):
                if not states or states[-1] != r["state"]:
                    states.append(r["state"])
        det = m["fault_detection_ticks"]
        dist = "%.4f" % max(m["stopping_distance"]) if m["stopping_distance"] else "-"
        table.append((fault, robot, expected_code(path), ", ".join(m["faults"]) or "none",
                      "-" if det is None else "%d" % det, dist, "%.0f %%" % (100 * share),
                      " → ".join(states)))
    return table, bad


def markdown(table):
    head = ("fault", "robot", "expected", "latched", "detected after (ticks)", "stopping distance (rad)",
            "peak torque / limit", "states")
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    lines += ["| " + " | ".join(r) + " |" for r in table]
    return "\n".join(lines) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--sil", metavar="OUT", help="output directory of the SIL suite of host/scenarios/faults")
    ap.add_argument("--pil", metavar="OUT", help="output directory of the PIL runs of host/scenarios/faults_link")
    ap.add_argument("--update-doc", metavar="MD", help="replace the table between the fault-matrix markers of MD")
    a = ap.parse_args()
    if not a.sil and not a.pil:
        ap.error("give --sil OUT, --pil OUT or both")
    if a.update_doc and not (a.sil and a.pil):
        ap.error("--update-doc needs both --sil and --pil: the table has every fault")
    table, bad = [], []
    for out, scenario_dir in ((a.sil, "faults"), (a.pil, "faults_link")):
        if out:
            t, b = rows(out, scenario_dir)
            table += t
            bad += b
    text = markdown(table)
    if a.update_doc:
        doc = open(a.update_doc).read()
        if BEGIN not in doc or END not in doc:
            print("%s: no %s ... %s markers" % (a.update_doc, BEGIN, END), file=sys.stderr)
            return 2
        head, rest = doc.split(BEGIN, 1)
        _, tail = rest.split(END, 1)
        with open(a.update_doc + ".tmp", "w") as f:
            f.write(head + BEGIN + "\n" + text + END + tail)
        os.replace(a.update_doc + ".tmp", a.update_doc)
    else:
        sys.stdout.write(text)
    for b in bad:
        print("fault matrix: " + b, file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
