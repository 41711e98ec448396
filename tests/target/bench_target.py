#!/usr/bin/python3
"""make bench-target: instructions per control tick of the control image in QEMU.

For every (robot, controller) pair the scenarios in host/scenarios use, and
every bench build (m3-fixed: Q16.16 on the Cortex-M3; m3-float: float, soft
float on the M3; m4f-float: float, hard float on the Cortex-M4F of
mps2-an386; netduino2-m3-fixed: Q16.16 on the Cortex-M3 of the netduino2, the
STM32F205), runs `tauq pil --tick-cost` for the first --duration seconds of
the first such scenario and reads DIR/target_cost.json. The image brackets
each tick (estimate + reference + controller + limits + telemetry frame
build) with reads of the board timer (mps2-an385: CMSDK APB Timer0 at 25 MHz,
hal/mps2-an385/apb_timer.hpp; netduino2: SysTick at 120 MHz); under -icount
shift=S one instruction takes 2^S ns, so instructions = counts * 10^9 /
(timer rate * 2^S): 40 / 2^S per count on mps2-an385, 25 / (3 * 2^S) on netduino2.
These are instructions executed, not cycles. Also records flash/RAM of the
PIL images (arm-none-eabi-size) and the stack high-water mark of the bench
images (stack painting). Writes --out (JSON) and prints a Markdown table.
"""
import argparse
import glob
import json
import os
import re
import subprocess
import sys
import tempfile

BUILDS = {  # build: (board, QEMU machine, what)
    "m3-fixed": ("mps2-an385", "mps2-an385", "Cortex-M3, Q16.16"),
    "m3-float": ("mps2-an385", "mps2-an385", "Cortex-M3, float (soft float)"),
    "m4f-float": ("mps2-an385", "mps2-an386", "Cortex-M4F, float (hard float)"),
    "netduino2-m3-fixed": ("netduino2", "netduino2", "netduino2 (STM32F205) Cortex-M3, Q16.16"),
}
# 10 instructions per timer count on mps2-an385 (the 16-bit report holds 655k),
# 2.1 on netduino2 (136k: the fixed-point ticks only).
SHIFT = 2


def scenario_pairs(robots):
    """(robot, controller label) -> first scenario file, in file order."""
    pairs = {}
    for path in sorted(glob.glob("host/scenarios/*.yaml")):
        text = open(path).read()
        robot = re.search(r"^robot:\s*(\S+)", text, re.M).group(1)
        if robot not in robots:
            continue
        ctrl = re.search(r"^controller:\s*\n((?:[ \t]+.*\n)+)", text, re.M).group(1)
        kind = re.search(r"kind:\s*(\S+)", ctrl).group(1)
        variant = re.search(r"variant:\s*(\S+)", ctrl)
        label = kind + ("/" + variant.group(1) if variant else "")
        pairs.setdefault((robot, label), path)
    return pairs


def size_of(size_tool, elf):
    out = subprocess.run([size_tool, elf], check=True, capture_output=True, text=True).stdout.splitlines()[1].split()
    text, data, bss = int(out[0]), int(out[1]), int(out[2])
    return {"flash_bytes": text + data, "ram_static_bytes": data + bss}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--tauq", required=True)
    ap.add_argument("--bench-dir", required=True)
    ap.add_argument("--images", required=True, help="build/target: the PIL images are IMAGES/<board>/<robot>/tauq-fw.elf")
    ap.add_argument("--size", default="arm-none-eabi-size")
    ap.add_argument("--robots", required=True)
    ap.add_argument("--duration", type=float, default=0.3)
    ap.add_argument("--builds", default=",".join(BUILDS), help="comma-separated subset of " + ", ".join(BUILDS))
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    robots = a.robots.split()
    builds = {b: BUILDS[b] for b in a.builds.split(",") if b in BUILDS}
    if len(builds) != len(a.builds.split(",")):
        ap.error(f"--builds: one of {', '.join(BUILDS)} each")
    runs = []
    with tempfile.TemporaryDirectory() as tmp:
        for (robot, label), scenario in sorted(scenario_pairs(robots).items()):
            for build, (board, machine, _) in builds.items():
                elf = os.path.join(a.bench_dir, build, robot, "tauq-fw.elf")
                out = os.path.join(tmp, f"{robot}-{label.replace('/', '_')}-{build}")
                cmd = [a.tauq, "pil", scenario, "--image", elf, "--board", board, "--machine", machine, "--tick-cost",
                       "--icount-shift", str(SHIFT), "--duration", str(a.duration), "--timeout", "20", "-o", out]
                p = subprocess.run(cmd, capture_output=True, text=True)
                cost_file = os.path.join(out, "target_cost.json")
                if p.returncode >= 2 or not os.path.exists(cost_file):
                    print(f"FAILED {robot} {label} {build}: {' '.join(cmd)}\n{p.stderr}", file=sys.stderr)
                    runs.append({"robot": robot, "controller": label, "build": build, "error": p.stderr.strip()[-400:]})
                    continue
                cost = json.load(open(cost_file))
                runs.append({"robot": robot, "controller": label, "build": build, "scenario": os.path.basename(scenario),
                             **cost})
                print(f"  {robot:8} {label:28} {build:10} {cost['instructions_mean']:9.0f} mean "
                      f"{cost['instructions_max']:9.0f} max instructions, stack {cost['stack_bytes']} B", file=sys.stderr)
    images = {}
    for robot in sorted(set(robots)):
        images[robot] = {"pil": size_of(a.size, os.path.join(a.images, "mps2-an385", robot, "tauq-fw.elf")),
                         "pil_netduino2": size_of(a.size, os.path.join(a.images, "netduino2", robot, "tauq-fw.elf"))}
        for build in builds:
            images[robot][build] = size_of(a.size, os.path.join(a.bench_dir, build, robot, "tauq-fw.elf"))
    result = {
        "unit": "instructions executed per control tick (QEMU -icount, the board's timer), not cycles",
        "icount_shift": SHIFT,
        "duration_s": a.duration,
        "builds": {k: v[2] for k, v in builds.items()},
        "runs": runs,
        "images": images,
    }
    os.makedirs(os.path.dirname(a.out) or ".", exist_ok=True)
    with open(a.out + ".tmp", "w") as f:
        json.dump(result, f, indent=1)
    os.replace(a.out + ".tmp", a.out)

    # Markdown table: one row per (robot, controller).
    by = {(r["robot"], r["controller"], r["build"]): r for r in runs}
    print("| robot | controller | M3 Q16.16 mean / max | M3 soft float mean | M4F hard float mean | soft float / fixed | stack (fixed) "
          "| netduino2 Q16.16 mean / max | netduino2 / mps2 |")
    print("|---|---|---|---|---|---|---|---|---|")
    for robot, label in sorted({(r["robot"], r["controller"]) for r in runs}):
        f, s, h, n2 = (by.get((robot, label, b), {}) for b in BUILDS)
        def m(x, key="instructions_mean"):
            return f"{x[key]:,.0f}" if key in x else "failed"
        ratio = f"{s['instructions_mean'] / f['instructions_mean']:.1f}x" if "instructions_mean" in f and "instructions_mean" in s else "-"
        board_ratio = (f"{n2['instructions_mean'] / f['instructions_mean']:.4f}"
                       if "instructions_mean" in f and "instructions_mean" in n2 else "-")
        print(f"| {robot} | {label} | {m(f)} / {m(f, 'instructions_max')} | {m(s)} | {m(h)} | {ratio} | "
              f"{f.get('stack_bytes', '-')} B | {m(n2)} / {m(n2, 'instructions_max')} | {board_ratio} |")
    print()
    print("| robot | board | PIL image flash | PIL image static RAM | + stack (worst bench run) |")
    print("|---|---|---|---|---|")
    for robot, im in images.items():
        for key, board, build in (("pil", "mps2-an385", "m3-fixed"), ("pil_netduino2", "netduino2", "netduino2-m3-fixed")):
            stack = max([r.get("stack_bytes", 0) for r in runs if r["robot"] == robot and r["build"] == build] or [0])
            print(f"| {robot} | {board} | {im[key]['flash_bytes']:,} B | {im[key]['ram_static_bytes']:,} B | "
                  f"{im[key]['ram_static_bytes'] + stack:,} B |")
    return 1 if any("error" in r for r in runs) else 0


if __name__ == "__main__":
    sys.exit(main())
