#!/usr/bin/env python3
"""host/tools/bench_report.py on fixtures with known numbers (no timing).

Checks: medians taken from the median aggregates; tauq/KDL ratios; goals met
and missed on both sides of their thresholds; the SIL median over runs; the
target figures merged unchanged; the bench.json schema (and --validate
refusing broken files); docs tables replaced between markers, prose kept;
bad input exits 2 and writes nothing. Prints "N passed, M failed".
"""

import json
import os
import subprocess
import sys
import tempfile

REPORT = os.path.join(os.path.dirname(__file__), "..", "..", "host", "tools", "bench_report.py")
passed, failed = 0, 0


def check(what, ok, detail=""):
    global passed, failed
    if ok:
        passed += 1
    else:
        failed += 1
        print(f"FAIL {what} {detail}")


def run(*args):
    return subprocess.run([sys.executable, REPORT, *args], capture_output=True, text=True)


def gbench_entry(name, cpu_ns, aggregate=None, unit="ns"):
    e = {"name": name + (f"_{aggregate}" if aggregate else ""), "run_name": name,
         "run_type": "aggregate" if aggregate else "iteration", "cpu_time": cpu_ns, "real_time": cpu_ns * 1.1,
         "time_unit": unit}
    if aggregate:
        e["aggregate_name"] = aggregate
    return e


def write(path, obj):
    with open(path, "w", encoding="utf-8") as f:
        f.write(obj if isinstance(obj, str) else json.dumps(obj))


with tempfile.TemporaryDirectory() as tmp:
    g = os.path.join(tmp, "gbench.json")
    write(g, {"context": {"num_cpus": 2, "mhz_per_cpu": 2400, "date": "today"}, "benchmarks": [
        gbench_entry("iiwa14.rnea.double", 900, "mean"),
        gbench_entry("iiwa14.rnea.double", 1000, "median"),   # the median is the figure
        gbench_entry("iiwa14.rnea.kdl", 2500, "median"),      # ratio 0.4: met
        gbench_entry("iiwa14.mass_matrix.double", 1.2, "median", unit="us"),
        gbench_entry("iiwa14.mass_matrix.kdl", 2000, "median"),  # ratio 0.6: missed
        gbench_entry("iiwa14.op_space_pose.fixed", 20000, "median"),  # at the bound: met
        gbench_entry("iiwa14.app_tick.op_space_pose.fixed", 20001, "median"),  # just over: missed
        gbench_entry("rrr3.pd.fixed", 30),
        gbench_entry("rrr3.pd.fixed", 10),
        gbench_entry("rrr3.pd.fixed", 20),  # plain runs: their median, 20
    ]})
    sil = os.path.join(tmp, "sil")
    for i, rtf in enumerate((150, 250, 210)):
        os.makedirs(os.path.join(sil, f"rrr3_js_full.fixed.{i + 1}"))
        write(os.path.join(sil, f"rrr3_js_full.fixed.{i + 1}", "metrics.json"), {"real_time_factor": rtf})
    for i, rtf in enumerate((400, 300)):  # the reference plant's runs of the same scenario
        os.makedirs(os.path.join(sil, f"rrr3_js_full.fixed.reference.{i + 1}"))
        write(os.path.join(sil, f"rrr3_js_full.fixed.reference.{i + 1}", "metrics.json"), {"real_time_factor": rtf})
    os.makedirs(os.path.join(sil, "iiwa14_os_circle_trap.double.1"))
    write(os.path.join(sil, "iiwa14_os_circle_trap.double.1", "metrics.json"), {"real_time_factor": 19.5})
    target = os.path.join(tmp, "target.json")
    write(target, [{"name": "rrr3.target_tick.computed_torque.fixed_m3", "value": 2900, "unit": "instructions"}])
    doc = os.path.join(tmp, "perf.md")
    write(doc, "# P\n\nprose before\n<!-- bench:goals begin -->\nold table\n<!-- bench:goals end -->\n"
               "## Target cost\nother engineer's text\n")
    out = os.path.join(tmp, "bench.json")

    r = run("--gbench", g, "--sil", sil, "--target", target, "--load", "up 1:00, load average: 0.50, 0.40, 0.30",
            "--out", out, "--doc", doc)
    check("generator exits 0", r.returncode == 0, r.stderr)
    figs = {f["name"]: f for f in json.load(open(out))}
    rnea, mass = figs["iiwa14.rnea.double"], figs["iiwa14.mass_matrix.double"]
    check("median aggregate taken", rnea["value"] == 1000, rnea)
    check("us converted to ns", mass["value"] == 1200, mass)
    check("ratio = tauq / KDL", abs(rnea["ratio"] - 0.4) < 1e-9 and rnea["baseline"] == 2500, rnea)
    check("RNEA goal met at 0.4", rnea["met"] is True and rnea["goal"] == {"on": "ratio", "max": 0.5}, rnea)
    check("mass matrix goal missed at 0.6", mass["met"] is False and abs(mass["ratio"] - 0.6) < 1e-9, mass)
    check("20 us bound inclusive", figs["iiwa14.op_space_pose.fixed"]["met"] is True)
    check("20.001 us misses", figs["iiwa14.app_tick.op_space_pose.fixed"]["met"] is False)
    check("median of plain runs", figs["rrr3.pd.fixed"]["value"] == 20 and "goal" not in figs["rrr3.pd.fixed"])
    s = figs["sil.rrr3_js_full.fixed"]
    check("SIL median of 3 runs", s["value"] == 210 and s["runs"] == 3 and s["unit"] == "x", s)
    check("rrr3 SIL goal >= 200 met", s["met"] is True and s["goal"] == {"on": "value", "min": 200}, s)
    check("iiwa14 SIL goal >= 20 missed at 19.5", figs["sil.iiwa14_os_circle_trap.double"]["met"] is False)
    ref = figs["sil.rrr3_js_full.fixed.reference"]
    check("reference plant: its own figure, median of 2", ref["value"] == 350 and ref["runs"] == 2 and ref["met"] is True, ref)
    check("target figure merged", figs["rrr3.target_tick.computed_torque.fixed_m3"]["value"] == 2900)
    check("load recorded", figs["machine.load_1min.start"]["value"] == 0.5)
    check("prints the goal count", "4 of 7 goals met" in r.stdout, r.stdout)
    r = run("--validate", out)
    check("its own output validates", r.returncode == 0, r.stderr)
    text = open(doc).read()
    check("doc table replaced", "old table" not in text and "| `iiwa14.rnea.double` | 0.40 × KDL" in text, text)
    check("doc prose and other sections kept", "prose before" in text and "other engineer's text" in text)

    # --validate refuses what breaks the schema.
    good = json.load(open(out))
    for what, mutate in (
        ("wrong ratio", lambda f: f[0].update(ratio=f[0]["ratio"] * 2)),
        ("met contradicts goal", lambda f: f[0].update(met=not f[0]["met"])),
        ("missing unit", lambda f: f[0].pop("unit")),
        ("undotted name", lambda f: f[0].update(name="rnea")),
        ("duplicate name", lambda f: f.append(dict(f[0]))),
        ("baseline without ratio", lambda f: f[0].pop("ratio")),
        ("NaN value", lambda f: f[0].update(value=float("nan"))),
    ):
        broken = json.loads(json.dumps(good))
        rnea_first = sorted(broken, key=lambda f: f["name"] != "iiwa14.rnea.double")
        mutate(rnea_first)
        bad = os.path.join(tmp, "bad.json")
        write(bad, json.dumps(rnea_first))
        r = run("--validate", bad)
        check(f"--validate refuses {what}", r.returncode == 1 and "bad.json" in r.stderr, (r.returncode, r.stderr))

    # make bench-target's own format (tests/target/bench_target.py): runs and images become
    # figures with issue 8's goals.
    g2 = os.path.join(tmp, "gbench2.json")
    write(g2, {"benchmarks": [gbench_entry("rrr3.pd.fixed", 20, "median")]})
    tj = os.path.join(tmp, "target_runs.json")
    run_of = lambda robot, ctl, build, n, stack=1000: {  # noqa: E731
        "robot": robot, "controller": ctl, "build": build, "instructions_mean": n, "stack_bytes": stack}
    write(tj, {"unit": "instructions", "runs": [
        run_of("rrr3", "computed_torque/full", "m3-fixed", 3000, 1500),   # at the bound: met
        run_of("rrr3", "computed_torque/full", "m3-float", 8999),         # 2.9997x: missed
        run_of("iiwa14", "os_id", "m3-fixed", 40001, 6000),               # just over: missed
        run_of("iiwa14", "os_id", "m3-float", 120003),                    # 3.0x: met
        {"robot": "iiwa14", "controller": "clik", "build": "m3-fixed", "error": "timeout"},  # skipped
        run_of("rrr3", "computed_torque/full", "netduino2-m3-fixed", 3150, 1600),   # +5 %: met
        run_of("iiwa14", "os_id", "netduino2-m3-fixed", 37999, 6000),               # -5.005 %: missed
    ], "images": {"rrr3": {"pil": {"flash_bytes": 65536, "ram_static_bytes": 14884},    # 14884 + 1500 = 16384: met
                           "pil_netduino2": {"flash_bytes": 65000, "ram_static_bytes": 14785}},  # + 1600 = 16385: missed
                  "iiwa14": {"pil": {"flash_bytes": 65537, "ram_static_bytes": 10385}}}})  # 16385: missed
    out3 = os.path.join(tmp, "bench3.json")
    r = run("--gbench", g2, "--target", tj, "--out", out3)
    check("target runs: exit 0", r.returncode == 0, r.stderr)
    f3 = {f["name"]: f for f in json.load(open(out3))} if r.returncode == 0 else {}
    want = {"target.rrr3.computed_torque_full.m3-fixed": (3000, True),
            "target.rrr3.computed_torque_full.soft_float_over_fixed": (2.9997, False),
            "target.iiwa14.os_id.m3-fixed": (40001, False),
            "target.iiwa14.os_id.soft_float_over_fixed": (3.0, True),
            "target.rrr3.flash.pil": (65536, True), "target.iiwa14.flash.pil": (65537, False),
            "target.rrr3.ram_with_stack.pil": (16384, True), "target.iiwa14.ram_with_stack.pil": (16385, False),
            "target.rrr3.computed_torque_full.netduino2_vs_mps2": (5.0, True),
            "target.iiwa14.os_id.netduino2_vs_mps2": (5.005, False),
            "target.rrr3.flash.pil_netduino2": (65000, True), "target.rrr3.ram_with_stack.pil_netduino2": (16385, False)}
    for name, (value, met) in want.items():
        f = f3.get(name, {})
        check(f"target figure {name}", abs(f.get("value", -1) - value) < 1e-3 and f.get("met") is met, f)
    check("failed target run left out", not any("clik" in n for n in f3))
    check("float runs carry no goal", "goal" not in f3.get("target.rrr3.computed_torque_full.m3-float", {"goal": 1}))

    # Bad input: exit 2, a message naming the file, nothing written.
    out2 = os.path.join(tmp, "none.json")
    write(g, '{"benchmarks": [{"name": "x.y"}]}')
    r = run("--gbench", g, "--out", out2)
    check("malformed benchmark entry exits 2", r.returncode == 2 and "gbench.json" in r.stderr, r.stderr)
    check("nothing written", not os.path.exists(out2) and not os.path.exists(out2 + ".tmp"))
    write(g, "{not json")
    r = run("--gbench", g, "--out", out2)
    check("not JSON exits 2 with the line", r.returncode == 2 and "gbench.json:1" in r.stderr, r.stderr)

print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)
