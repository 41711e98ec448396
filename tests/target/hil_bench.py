#!/usr/bin/env python3
"""make hil-bench (docs/hil.md): HIL figures CI does not run.

rrr3_js_full and iiwa14_os_circle_trap, whole duration, through `tauq hil
--qemu-board BOARD` (default mps2-an385; netduino2) at 1000, 500 and 250 Hz, and `tauq sil` at the same
rates; writes OUT/report.md: lost frames, deadline faults, host period error
and round trip (p50/p99/max), the firmware's counters, HIL vs SIL metrics side
by side (what the one period of latency costs), the link budget per joint
count and rate, and the machine's load while it ran.

  tests/target/hil_bench.py TAUQ OUT [--baud B] [--board B] [--rates R,R] [--scenarios S,S]
"""
import json
import os
import re
import subprocess
import sys

import qemu_uart_rate

SCENARIOS = ["rrr3_js_full", "iiwa14_os_circle_trap"]
RATES = [1000, 500, 250]
METRICS = ["error", "overshoot", "settling", "torque"]


def load(path):
    with open(path) as f:
        return json.load(f)


def flat(d, prefix=""):
    out = {}
    for k, v in d.items():
        if isinstance(v, dict):
            out.update(flat(v, prefix + k + "."))
        elif isinstance(v, list):
            for i, x in enumerate(v):
                if isinstance(x, (int, float)) and not isinstance(x, bool):
                    out["%s%s[%d]" % (prefix, k, i)] = x
        elif isinstance(v, (int, float)) and not isinstance(v, bool):
            out[prefix + k] = v
    return out


def run(cmd, log):
    with open(log, "w") as f:
        return subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT).returncode


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    tauq, out = sys.argv[1], sys.argv[2]
    def option(name, default):
        return sys.argv[sys.argv.index(name) + 1] if name in sys.argv else default
    baud = option("--baud", "3000000")
    board = option("--board", "mps2-an385")
    rates = [int(r) for r in option("--rates", ",".join(map(str, RATES))).split(",")]
    scenarios = option("--scenarios", ",".join(SCENARIOS)).split(",")
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    os.makedirs(out, exist_ok=True)
    load_before = open("/proc/loadavg").read().split()[:3]
    image = os.path.join(root, "build", "target", board, "rrr3", "tauq-fw.elf")
    try:
        uart_rate = qemu_uart_rate.measure(image, board, 5, qemu_uart_rate.fifo_permitted())
    except SystemExit as e:  # the probe's own message, and the bench goes on
        print(e, file=sys.stderr)
        uart_rate = float("nan")
    rows, side, budgets = [], [], {}
    for name in scenarios:
        text = open(os.path.join(root, "host", "scenarios", name + ".yaml")).read()
        for rate in rates:
            tag = "%s_%d" % (name, rate)
            scen = os.path.join(out, tag + ".yaml")
            body = re.sub(r"^rate_hz: .*$", "rate_hz: %d" % rate, text, flags=re.M)
            if not re.search(r"^rate_hz:", body, flags=re.M):
                body = body.replace("\nduration_s:", "\nrate_hz: %d\nduration_s:" % rate, 1)
            body = re.sub(r"^name: .*$", "name: " + tag, body, flags=re.M)
            open(scen, "w").write(body)
            print("hil-bench: %s at %d Hz ..." % (name, rate), file=sys.stderr, flush=True)
            hil_dir, sil_dir = os.path.join(out, tag, "hil"), os.path.join(out, tag, "sil")
            hrc = run([tauq, "hil", scen, "--qemu-board", board, "--baud", baud, "-o", hil_dir],
                      os.path.join(out, tag + ".hil.log"))
            src = run([tauq, "sil", scen, "-o", sil_dir], os.path.join(out, tag + ".sil.log"))
            if not os.path.exists(os.path.join(hil_dir, "timing.json")):
                rows.append("| %s | %d | exit %d: see %s.hil.log |" % (name, rate, hrc, tag))
                continue
            t = load(os.path.join(hil_dir, "timing.json"))
            fw, tx, rx = t["firmware"], t["to_firmware"], t["to_host"]
            deadline = "deadline" in t["faults_seen"]
            rows.append("| %s | %d | %d | %d / %d | %d / %d / %d | %d | %s | %.0f / %.0f / %.0f | %.0f / %.0f / %.0f |"
                        " %d / %d / %d | %s |" % (
                            name, rate, hrc, tx["unanswered"] + tx["refused"] + tx["cut"], rx["lost"] + rx["rejected"],
                            fw["periods_missed"], fw["ticks_late"], fw["samples_missing"], rx["late"],
                            "yes" if deadline else "no",
                            t["host_period_error"]["p50_us"], t["host_period_error"]["p99_us"],
                            t["host_period_error"]["max_us"], t["round_trip"]["p50_us"], t["round_trip"]["p99_us"],
                            t["round_trip"]["max_us"], fw["samples"], fw["samples_superseded"], rx["stale"],
                            ", ".join(t["faults_seen"]) or "-"))
            b = t["link_budget"]
            budgets[(b["dof"], rate)] = b
            hm = flat(load(os.path.join(hil_dir, "metrics.json")))
            sm = flat(load(os.path.join(sil_dir, "metrics.json"))) if src <= 1 else {}
            keys = [k for k in hm if any(m in k for m in METRICS)]
            for k in sorted(keys):
                s = sm.get(k)
                side.append("| %s | %d | %s | %.6g | %s | %s |" % (
                    name, rate, k, hm[k], "%.6g" % s if s is not None else "-",
                    "%+.3g" % (hm[k] - s) if s is not None else "-"))
    load_after = open("/proc/loadavg").read().split()[:3]
    lines = ["# HIL bench (make hil-bench)", "",
             "QEMU %s without -icount, UART on a pty, host-paced at %s baud. Load average before %s, "
             "after %s (%d CPUs). QEMU's UART took %.1f kB/s from the host before the runs "
             "(tests/target/qemu_uart_rate.py, rrr3's image): a SENSOR stream above that queues in the pty." % (
                 board, baud, " ".join(load_before), " ".join(load_after), os.cpu_count(), uart_rate / 1000), "",
             "| scenario | Hz | exit | frames lost to fw / to host | periods missed / ticks late / ticks without a "
             "new sample | ACTUATOR late | deadline fault | host period error p50/p99/max µs | round trip "
             "p50/p99/max µs | samples ticked / superseded / stale answers | faults |",
             "|---|---|---|---|---|---|---|---|---|---|---|"] + rows
    lines += ["", "## HIL vs SIL metrics", "", "| scenario | Hz | metric | HIL | SIL | HIL - SIL |",
              "|---|---|---|---|---|---|"] + side
    lines += ["", "## Link budget (worst-case wire bytes per control period)", "",
              "| joints | Hz | SENSOR B | ACTUATOR + TELEMETRY B | baud needed | capacity at %s baud B "
              "| SENSOR stream kB/s | QEMU's UART kB/s |" % baud,
              "|---|---|---|---|---|---|---|---|"]
    for (dof, rate), b in sorted(budgets.items()):
        lines.append("| %d | %d | %d | %d | %d | %.1f | %.1f | %.1f |" % (
            dof, rate, b["to_firmware_bytes_per_tick"], b["to_host_bytes_per_tick"], b["baud_needed"],
            b["capacity_bytes_per_tick"], b["to_firmware_bytes_per_tick"] * rate / 1000, uart_rate / 1000))
    open(os.path.join(out, "report.md"), "w").write("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
