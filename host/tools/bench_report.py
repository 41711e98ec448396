#!/usr/bin/env python3
"""The figures of `make bench`: bench.json, the goals, docs/performance.md.

Reads
  --gbench FILE   Google Benchmark JSON of build/bench/tauq_bench (run with
                  repetitions: the median aggregate of each case is taken,
                  CPU time, in ns);
  --sil DIR       DIR/SCENARIO.SCALAR.RUN/metrics.json of `tauq sil` runs (the ODE plant), and
                  DIR/SCENARIO.SCALAR.reference.RUN/ of runs with --plant reference
                  (the median real-time factor over the runs of each pair);
  --target FILE   build/bench/target.json of `make bench-target`, when it
                  exists: instructions per tick of every run, soft float /
                  fixed ratios, flash and RAM + stack per PIL image, with
                  issue 8's goals (a JSON array of figures is copied as is);
  --load TEXT     `uptime` output at the start and end (repeatable);
writes
  --out FILE      a JSON array, one object per figure: name (dotted, e.g.
                  iiwa14.rnea.double), value, unit; comparisons add baseline
                  and ratio (value / baseline); figures with a goal of issue 11
                  add goal ({"on": "value"|"ratio", "max"|"min": number}) and
                  met. Written to FILE.tmp and renamed.
  --doc FILE      the tables between <!-- bench:NAME begin --> and
                  <!-- bench:NAME end --> markers replaced (the prose and
                  every other section kept). Optional.
and prints which goals are met. `--validate FILE` only checks a bench.json
against that schema (exit 1 with the reason). Bad input exits 2 naming the
file. Python 3 standard library only.
"""

import argparse
import json
import math
import os
import re
import statistics
import sys

ROBOTS = ("rrr3", "omni3", "iiwa14")
SCALARS = ("double", "float", "fixed")
MODEL_ALGOS = (("fk", "forward kinematics (all link frames)"), ("jacobian", "geometric Jacobian (with its FK)"),
               ("rnea", "inverse dynamics (RNEA)"), ("mass_matrix", "mass matrix (CRBA)"))
CONTROLLERS = ("pid", "pd", "pd_gravity", "computed_torque_full", "computed_torque_gravity",
               "computed_torque_decentralized", "op_space", "impedance", "op_space_pose", "task_jt", "task_pinv",
               "task_dpinv", "task_nullspace", "clik")
APP_TICKS = (("rrr3", "computed_torque"), ("rrr3", "op_space"), ("omni3", "pid"), ("omni3", "impedance"),
             ("iiwa14", "op_space_pose"), ("iiwa14", "clik"))

# Issue 11's goals: figure name -> goal.
GOALS = {
    "iiwa14.rnea.double": {"on": "ratio", "max": 0.5},
    "iiwa14.mass_matrix.double": {"on": "ratio", "max": 0.5},
    "iiwa14.op_space_pose.fixed": {"on": "value", "max": 20000},
    "iiwa14.app_tick.op_space_pose.fixed": {"on": "value", "max": 20000},
}
SIL_GOALS = {"rrr3": 200, "iiwa14": 20}  # real-time factor at 1 kHz, by robot (scenario name prefix)


class InputError(Exception):
    pass


class SchemaError(InputError):
    """A bench.json that breaks the schema (exit 1 with --validate)."""


def load_json(path):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror}") from e
    except json.JSONDecodeError as e:
        raise InputError(f"{path}:{e.lineno}: not JSON: {e.msg}") from e


def gbench_figures(path):
    """name -> median CPU time in ns, from the median aggregates (or single runs)."""
    doc = load_json(path)
    if not isinstance(doc, dict) or not isinstance(doc.get("benchmarks"), list):
        raise InputError(f"{path}: no 'benchmarks' array (is it Google Benchmark JSON?)")
    scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}
    medians, singles = {}, {}
    for i, b in enumerate(doc["benchmarks"]):
        where = f"{path}: benchmarks[{i}]"
        if not isinstance(b, dict) or "cpu_time" not in b or "time_unit" not in b:
            raise InputError(f"{where}: needs cpu_time and time_unit")
        if b.get("error_occurred"):
            raise InputError(f"{where} ({b.get('name')}): the benchmark failed: {b.get('error_message', '')}")
        unit = b["time_unit"]
        if unit not in scale:
            raise InputError(f"{where}: unknown time_unit '{unit}'")
        ns = float(b["cpu_time"]) * scale[unit]
        run = b.get("run_name", b.get("name"))
        if b.get("run_type") == "aggregate":
            if b.get("aggregate_name") == "median":
                medians[run] = ns
        else:
            singles.setdefault(run, []).append(ns)
    out = {name: statistics.median(v) for name, v in singles.items()}
    out.update(medians)
    return out, doc.get("context", {})


def sil_figures(root):
    """(scenario, scalar, engine) -> list of real-time factors; engine "" for ODE, "reference"."""
    runs = {}
    try:
        entries = sorted(os.listdir(root))
    except OSError as e:
        raise InputError(f"{root}: cannot list: {e.strerror}") from e
    for entry in entries:
        m = re.fullmatch(r"(.+)\.(double|float|fixed)(?:\.(reference))?\.(\d+)", entry)
        if not m:
            continue
        path = os.path.join(root, entry, "metrics.json")
        doc = load_json(path)
        rtf = doc.get("real_time_factor") if isinstance(doc, dict) else None
        if not isinstance(rtf, (int, float)) or not math.isfinite(rtf) or rtf <= 0:
            raise InputError(f"{path}: real_time_factor missing or not a positive number")
        runs.setdefault((m.group(1), m.group(2), m.group(3) or ""), []).append(float(rtf))
    return runs


# Issue 8's target goals (figures made from make bench-target's runs).
TARGET_TICK_GOALS = {("rrr3", "computed_torque_full"): 3000, ("iiwa14", "os_id"): 40000}
TARGET_FLASH_MAX = 64 * 1024
TARGET_RAM_MAX = 16 * 1024  # static RAM + worst stack


def target_run_figures(doc, path):
    """Figures of tests/target/bench_target.py's target.json ({"runs": [...], "images": {...}})."""
    figs = []
    runs = {}
    for i, r in enumerate(doc.get("runs", [])):
        if not isinstance(r, dict) or "error" in r:
            continue
        try:
            key = (r["robot"], re.sub(r"[^A-Za-z0-9_+\-]", "_", r["controller"]), r["build"])
            runs[key] = r
        except KeyError as e:
            raise InputError(f"{path}: runs[{i}]: no {e}")
    for (robot, ctl, build), r in sorted(runs.items()):
        f = {"name": f"target.{robot}.{ctl}.{build}", "value": r["instructions_mean"], "unit": "instructions",
             "note": "instructions executed per control tick in QEMU (SysTick under -icount), not cycles"}
        goal = TARGET_TICK_GOALS.get((robot, ctl)) if build == "m3-fixed" else None
        if goal is not None:
            f["goal"] = {"on": "value", "max": goal}
            f["met"] = bool(f["value"] <= goal)
        figs.append(f)
        mps2 = runs.get((robot, ctl, "m3-fixed"))
        if build == "netduino2-m3-fixed" and mps2 is not None and mps2["instructions_mean"] > 0:
            x = round(abs(r["instructions_mean"] / mps2["instructions_mean"] - 1) * 100, 3)
            figs.append({"name": f"target.{robot}.{ctl}.netduino2_vs_mps2", "value": x, "unit": "%",
                         "note": "|netduino2 / mps2-an385 - 1| of the instructions per tick (the same code on both M3s)",
                         "goal": {"on": "value", "max": 5}, "met": bool(x <= 5)})
        soft = runs.get((robot, ctl, "m3-float"))
        if build == "m3-fixed" and soft is not None and r["instructions_mean"] > 0:
            x = round(soft["instructions_mean"] / r["instructions_mean"], 4)
            figs.append({"name": f"target.{robot}.{ctl}.soft_float_over_fixed", "value": x, "unit": "x",
                         "goal": {"on": "value", "min": 3}, "met": bool(x >= 3)})
    for robot, builds in sorted(doc.get("images", {}).items()):
        # The PIL image of each board: mps2-an385 ("pil") and netduino2 ("pil_netduino2").
        for key, bench_build in (("pil", "m3-fixed"), ("pil_netduino2", "netduino2-m3-fixed")):
            pil = builds.get(key) if isinstance(builds, dict) else None
            if not isinstance(pil, dict):
                continue
            stack = max((r.get("stack_bytes", 0) for (rb, _, b), r in runs.items() if rb == robot and b == bench_build),
                        default=0)
            figs.append({"name": f"target.{robot}.flash.{key}", "value": pil["flash_bytes"], "unit": "B",
                         "goal": {"on": "value", "max": TARGET_FLASH_MAX},
                         "met": bool(pil["flash_bytes"] <= TARGET_FLASH_MAX)})
            ram = pil["ram_static_bytes"] + stack
            figs.append({"name": f"target.{robot}.ram_with_stack.{key}", "value": ram, "unit": "B",
                         "note": "static RAM of the PIL image + worst stack high-water mark of its fixed bench runs",
                         "goal": {"on": "value", "max": TARGET_RAM_MAX}, "met": bool(ram <= TARGET_RAM_MAX)})
    return figs


def target_figures(path):
    doc = load_json(path)
    if isinstance(doc, dict) and "runs" in doc:
        doc = target_run_figures(doc, path)
    figs = doc.get("figures") if isinstance(doc, dict) else doc
    if not isinstance(figs, list):
        raise InputError(f"{path}: expected a JSON array of figures (or an object with 'figures')")
    for i, f in enumerate(figs):
        problem = figure_problem(f)
        if problem:
            raise InputError(f"{path}: [{i}]: {problem}")
    return figs


def with_goal(fig):
    goal = GOALS.get(fig["name"])
    if goal is None and fig["name"].startswith("sil.") and fig["unit"] == "x":
        robot = fig["name"].split(".")[1].split("_")[0]
        if robot in SIL_GOALS:
            goal = {"on": "value", "min": SIL_GOALS[robot]}
    if goal is not None and goal["on"] in fig:
        x = fig[goal["on"]]
        fig["goal"] = goal
        fig["met"] = bool(x <= goal["max"]) if "max" in goal else bool(x >= goal["min"])
    return fig


def build_figures(ns, sil_runs, loads, target):
    figs = []

    def add(name, value, unit, **extra):
        f = {"name": name, "value": round(value, 3 if unit != "ns" else 1), "unit": unit}
        f.update(extra)
        figs.append(with_goal(f))

    for name in sorted(ns):
        if name.endswith(".kdl"):
            continue
        kdl = name.rsplit(".", 1)[0] + ".kdl"
        if name.endswith(".double") and kdl in ns:
            add(name, ns[name], "ns", baseline=round(ns[kdl], 1), baseline_name=kdl, ratio=round(ns[name] / ns[kdl], 3))
        else:
            add(name, ns[name], "ns")
    for name in sorted(n for n in ns if n.endswith(".kdl")):
        add(name, ns[name], "ns")
    for (scenario, scalar, engine), rtfs in sorted(sil_runs.items()):
        plant = "the RK4 reference plant" if engine else "the ODE plant"
        add(f"sil.{scenario}.{scalar}" + (f".{engine}" if engine else ""), statistics.median(rtfs), "x", runs=len(rtfs),
            note=f"real-time factor of the tauq sil run loop at the scenario's rate, {plant} (median of the runs)")
    for i, text in enumerate(loads):
        m = re.search(r"load average:\s*([\d.]+)", text)
        if m:
            add(f"machine.load_1min.{'start' if i == 0 else 'end'}", float(m.group(1)), "load",
                note=text.strip())
    for f in target:
        figs.append(with_goal(dict(f)))
    return figs


def figure_problem(f):
    """Why f is not a valid figure (None when it is)."""
    if not isinstance(f, dict):
        return "a figure must be an object"
    for key, kind in (("name", str), ("unit", str)):
        if not isinstance(f.get(key), kind) or not f.get(key):
            return f"'{key}' must be a non-empty string"
    if not re.fullmatch(r"[A-Za-z0-9_+\-]+(\.[A-Za-z0-9_+\-]+)+", f["name"]):
        return f"name '{f['name']}' is not dotted words"
    for key in ("value", "baseline", "ratio"):
        if key in f and (isinstance(f[key], bool) or not isinstance(f[key], (int, float)) or not math.isfinite(f[key])):
            return f"{f['name']}: '{key}' must be a finite number"
    if "value" not in f:
        return f"{f['name']}: no 'value'"
    if ("baseline" in f) != ("ratio" in f):
        return f"{f['name']}: 'baseline' and 'ratio' go together"
    if "ratio" in f and f["baseline"] > 0 and abs(f["ratio"] - f["value"] / f["baseline"]) > 2e-3 * max(1, f["ratio"]):
        return f"{f['name']}: ratio {f['ratio']} is not value / baseline"
    if ("goal" in f) != ("met" in f):
        return f"{f['name']}: 'goal' and 'met' go together"
    if "goal" in f:
        g = f["goal"]
        if not isinstance(g, dict) or g.get("on") not in ("value", "ratio") or len(set(g) & {"max", "min"}) != 1:
            return f"{f['name']}: goal must be {{\"on\": \"value\"|\"ratio\", \"max\"|\"min\": number}}"
        if g["on"] not in f:
            return f"{f['name']}: goal on '{g['on']}', which the figure lacks"
        x = f[g["on"]]
        want = x <= g["max"] if "max" in g else x >= g["min"]
        if f["met"] is not want:
            return f"{f['name']}: met is {f['met']} but {g['on']} {x} vs goal {g}"
    return None


def validate(figs, where):
    if not isinstance(figs, list) or not figs:
        raise SchemaError(f"{where}: must be a non-empty JSON array of figures")
    seen = set()
    for i, f in enumerate(figs):
        problem = figure_problem(f)
        if problem:
            raise SchemaError(f"{where}: [{i}]: {problem}")
        if f["name"] in seen:
            raise SchemaError(f"{where}: [{i}]: duplicate name {f['name']}")
        seen.add(f["name"])


def write_atomic(path, text):
    tmp = path + ".tmp"
    try:
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(tmp, path)
    except OSError as e:
        raise InputError(f"{path}: cannot write: {e.strerror}") from e


# --- tables ------------------------------------------------------------------

def fmt_ns(x):
    if x is None:
        return "–"
    return f"{x:.0f}" if x >= 100 else f"{x:.1f}"


def value_text(f):
    v, unit = f["value"], f["unit"]
    if unit == "ns":
        return f"{fmt_ns(v)} ns"
    if unit == "x":
        return f"{v:.0f}×" if v >= 10 else f"{v:.2f}×"
    return f"{v:,.0f} {unit}"


def goal_text(f):
    g = f["goal"]
    what = "× KDL" if g["on"] == "ratio" else {"ns": "ns", "x": "×"}.get(f["unit"], f["unit"])
    return f"{'≤' if 'max' in g else '≥'} {g.get('max', g.get('min'))} {what}"


def tables(figs, context, loads):
    by = {f["name"]: f for f in figs}
    val = lambda n: by[n]["value"] if n in by else None  # noqa: E731
    t = {}

    rows = ["| figure | value | goal | met |", "|---|---|---|---|"]
    for f in figs:
        if "goal" in f:
            shown = f"{f['ratio']:.2f} × KDL ({fmt_ns(f['value'])} ns vs {fmt_ns(f['baseline'])} ns)" \
                if f["goal"]["on"] == "ratio" else value_text(f)
            rows.append(f"| `{f['name']}` | {shown} | {goal_text(f)} | {'yes' if f['met'] else '**no**'} |")
    t["goals"] = rows

    rows = ["| iiwa14, one call | tauq double (ns) | KDL (ns) | tauq / KDL | tauq float (ns) | tauq Q16.16 (ns) |",
            "|---|---|---|---|---|---|"]
    for algo, label in MODEL_ALGOS:
        d = by.get(f"iiwa14.{algo}.double")
        ratio = f"{d['ratio']:.2f}" if d and "ratio" in d else "–"
        rows.append(f"| {label} | {fmt_ns(val(f'iiwa14.{algo}.double'))} | {fmt_ns(val(f'iiwa14.{algo}.kdl'))} | "
                    f"{ratio} | {fmt_ns(val(f'iiwa14.{algo}.float'))} | {fmt_ns(val(f'iiwa14.{algo}.fixed'))} |")
    t["model"] = rows

    rows = ["| controller | " + " | ".join(f"{r} {s}" for r in ROBOTS for s in SCALARS) + " |",
            "|---|" + "---|" * (len(ROBOTS) * len(SCALARS))]
    for c in CONTROLLERS:
        cells = [fmt_ns(val(f"{r}.{c}.{s}")) for r in ROBOTS for s in SCALARS]
        if any(x != "–" for x in cells):
            rows.append(f"| {c} | " + " | ".join(cells) + " |")
    t["controllers"] = rows

    rows = ["| robot | controller | double (ns) | float (ns) | Q16.16 (ns) |", "|---|---|---|---|---|"]
    for r, c in APP_TICKS:
        rows.append(f"| {r} | {c} | " + " | ".join(fmt_ns(val(f"{r}.app_tick.{c}.{s}")) for s in SCALARS) + " |")
    t["app"] = rows

    # The two plant engines side by side (docs/scenario-format.md, plant.engine).
    rows = ["| scenario | scalar | real-time factor, ODE plant (median) | µs per tick | reference plant (median) | "
            "µs per tick | runs | goal | met (ODE / reference) |",
            "|---|---|---|---|---|---|---|---|---|"]
    sil = {}
    for f in figs:
        if f["name"].startswith("sil.") and f["unit"] == "x":
            parts = f["name"].split(".")
            sil.setdefault((parts[1], parts[2]), {})[parts[3] if len(parts) > 3 else "ode"] = f

    def cells(f):
        return [f"{f['value']:.0f}×", f"{1000 / f['value']:.1f}"] if f else ["", ""]

    def met(f):
        return ("yes" if f["met"] else "**no**") if f and "goal" in f else ""
    for (scenario, scalar), by in sorted(sil.items()):
        ode, ref = by.get("ode"), by.get("reference")
        any_f = ode or ref
        goal = goal_text(any_f) if "goal" in any_f else ""
        rows.append(f"| {scenario} | {scalar} | " + " | ".join(cells(ode) + cells(ref)) +
                    f" | {any_f.get('runs', '')} | {goal} | {met(ode)} / {met(ref)} |")
    t["sil"] = rows

    rows = ["| robot | ODE plant, 4 substeps | 2 substeps | 1 substep | firmware tick Q16.16 | firmware tick double "
            "| telemetry frame | tick sample (in the loop) | log record (after the loop) |", "|---|---|---|---|---|---|---|---|---|"]
    main_tick = {"rrr3": "computed_torque", "omni3": "pid", "iiwa14": "op_space_pose"}
    for r in ROBOTS:
        cells = [val(f"{r}.plant_tick.substeps{k}") for k in (4, 2, 1)]
        cells += [val(f"{r}.app_tick.{main_tick[r]}.fixed"), val(f"{r}.app_tick.{main_tick[r]}.double")]
        cells += [val(f"{r}.telemetry_frame"), val(f"{r}.tick_sample"), val(f"{r}.log_record")]
        rows.append(f"| {r} | " + " | ".join(fmt_ns(x) for x in cells) + " |")
    t["sil-parts"] = rows

    cpu = context.get("mhz_per_cpu")
    machine = [f"Measured {context.get('date', '')} on {context.get('num_cpus', '?')} CPUs"
               + (f" at {cpu} MHz" if cpu else "") + f"; {'; '.join(x.strip() for x in loads)}."]
    t["machine"] = machine
    return t


def update_doc(path, t):
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise InputError(f"{path}: cannot read: {e.strerror}") from e
    for name, rows in t.items():
        begin, end = f"<!-- bench:{name} begin -->", f"<!-- bench:{name} end -->"
        pattern = re.compile(re.escape(begin) + r".*?" + re.escape(end), re.S)
        if not pattern.search(text):
            continue  # the document does not show this table
        text = pattern.sub(lambda _: begin + "\n" + "\n".join(rows) + "\n" + end, text)
    write_atomic(path, text)


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("--gbench", help="Google Benchmark JSON output")
    ap.add_argument("--sil", help="directory of tauq sil runs (SCENARIO.SCALAR.RUN/metrics.json)")
    ap.add_argument("--target", help="target.json of make bench-target (skipped when absent)")
    ap.add_argument("--load", action="append", default=[], help="uptime output (start, then end)")
    ap.add_argument("--out", help="bench.json to write")
    ap.add_argument("--doc", help="markdown file whose bench tables to regenerate")
    ap.add_argument("--validate", metavar="FILE", help="only check FILE against the bench.json schema")
    a = ap.parse_args(argv)
    try:
        if a.validate:
            try:
                validate(load_json(a.validate), a.validate)
            except SchemaError as e:
                print(f"bench_report: {e}", file=sys.stderr)
                return 1
            print(f"{a.validate}: valid")
            return 0
        if not a.gbench or not a.out:
            ap.error("--gbench and --out are required (or --validate)")
        ns, context = gbench_figures(a.gbench)
        sil = sil_figures(a.sil) if a.sil else {}
        target = target_figures(a.target) if a.target and os.path.exists(a.target) else []
        figs = build_figures(ns, sil, a.load, target)
        validate(figs, "the figures made")
        write_atomic(a.out, json.dumps(figs, indent=1) + "\n")
        if a.doc:
            update_doc(a.doc, tables(figs, context, a.load))
    except InputError as e:
        print(f"bench_report: {e}", file=sys.stderr)
        return 2
    goals = [f for f in figs if "goal" in f]
    print(f"{len(figs)} figures -> {a.out}" + (f" (with {len(target)} target figures)" if target else ""))
    for f in goals:
        x = f[f["goal"]["on"]]
        print(f"  goal {'met   ' if f['met'] else 'MISSED'} {f['name']}: {f['goal']['on']} {x:g} "
              f"(goal {goal_text(f)})")
    print(f"{sum(f['met'] for f in goals)} of {len(goals)} goals met")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
