#!/usr/bin/python3
"""Where the instructions of one control tick go on the target (QEMU).

Runs `tauq pil SCENARIO --image ELF --tick-cost` for a few ticks with QEMU
logging every translated block (`-d in_asm,exec,nochain`: with chaining off,
every execution of a block is logged), then counts, for the executions inside
`Application::tick()` (from its entry block until control is back in its
caller), the instructions of each block:

  --view self   instructions per tick by the function each block belongs to;
  --view tree   inclusive instructions per tick along call paths below tick()
                (a block ending in bl/blx pushes its return address, a block
                starting at a pushed return address pops), to --depth levels;
  --view line   instructions per tick by source line, inlined code counted
                at its innermost line (addr2line -i).

Debian's qemu-system-arm ships no TCG plugins, hence the log. Counts are
instructions executed (not cycles) and slightly below the SysTick figure of
`make bench-target` (blocks QEMU retranslates shorter under -icount are
counted at their last translated size); use this for the split, and
bench-target for the totals. The log is large (~100 MB per 30 ticks of a
20k-instruction tick): keep --duration short.

  tests/bench/target_profile.py --image build/target/bench/m3-fixed/rrr3/tauq-fw.elf \\
      host/scenarios/rrr3_js_full.yaml --view tree --depth 3
"""
import argparse
import collections
import os
import re
import subprocess
import sys
import tempfile

INSN = re.compile(r"0x([0-9a-f]{8}):\s+([0-9a-f]{4,8})\s+(?:([0-9a-f]{4})\s+)?(\S+)")
TRACE = re.compile(r"\[[0-9a-f]+/([0-9a-f]+)/[^\]]*\]\s*(\S*)")


def tick_address(nm, elf):
    out = subprocess.run([nm, "-C", elf], check=True, capture_output=True, text=True).stdout
    for line in out.splitlines():
        if re.search(r"Application<.*>::tick\([^)]*\)$", line):
            return int(line.split()[0], 16)
    sys.exit(f"{elf}: no Application<...>::tick() symbol")


def profile(log, tick, depth):
    blocks = {}  # block start -> (instructions, last mnemonic, last address, last length)
    block_addrs = collections.defaultdict(list)  # block start -> its instruction addresses
    insn_counts = collections.Counter()  # instruction address -> executions inside tick()
    start = None
    count = 0
    self_counts = collections.Counter()
    paths = collections.Counter()
    stack, inside, ticks, name_next = [], False, 0, False
    prev_sym = caller = None
    with open(log, errors="replace") as f:
        for line in f:
            if line.startswith("IN:"):
                start, count = None, 0
                continue
            m = INSN.match(line)
            if m:
                addr = int(m.group(1), 16)
                start = addr if start is None else start
                count += 1
                if count == 1:
                    block_addrs[start] = []
                block_addrs[start].append(addr)
                blocks[start] = (count, m.group(4), addr, len(m.group(2)) // 2 + (2 if m.group(3) else 0))
                continue
            if not line.startswith("Trace"):
                continue
            start = None
            m = TRACE.search(line)
            pc, sym = int(m.group(1), 16), m.group(2)
            if not inside:
                if pc != tick:
                    continue
                inside, ticks, name_next = True, ticks + 1, False
                stack = [[sym, None]]
                caller = prev_sym
            elif sym in (caller, "main"):  # back in the caller (or main, after a tail call)
                inside = False
                prev_sym = sym
                continue
            for k in range(len(stack) - 1, 0, -1):
                if stack[k][1] == pc:
                    del stack[k:]
                    name_next = False
                    break
            if name_next:
                stack[-1][0], name_next = sym, False
            n, mnemonic, last, length = blocks.get(pc, (0, "", 0, 2))
            self_counts[sym] += n
            for addr in block_addrs.get(pc, [])[:n]:
                insn_counts[addr] += 1
            paths[tuple(s for s, _ in stack[:depth])] += n
            if mnemonic.startswith("bl"):
                stack.append(["?", last + length])
                name_next = True
            prev_sym = sym
            continue
    return ticks, self_counts, paths, insn_counts


def by_line(addr2line, elf, insn_counts):
    addrs = sorted(insn_counts)
    out = subprocess.run([addr2line, "-a", "-i", "-f", "-C", "-e", elf], input="\n".join(hex(a) for a in addrs),
                         capture_output=True, text=True, check=True).stdout.splitlines()
    lines = collections.Counter()
    k = 0
    for addr in addrs:  # each answer: the address, then (function, file:line) pairs, innermost first
        while k < len(out) and not out[k].startswith("0x"):
            k += 1
        k += 1
        func, where = (out[k], out[k + 1]) if k + 1 < len(out) else ("?", "?")
        where = re.sub(r" \(discriminator \d+\)", "", where)
        lines[f"{os.path.relpath(where) if where.startswith('/') else where}  {re.sub(r'[(<].*', '', func)}"] += insn_counts[addr]
    return lines


def demangle(names):
    try:
        out = subprocess.run(["c++filt"], input="\n".join(names), capture_output=True, text=True, check=True).stdout
        return [re.sub(r"\(.*", "", s) for s in out.splitlines()]
    except (OSError, subprocess.CalledProcessError):
        return names


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("scenario")
    ap.add_argument("--image", required=True)
    ap.add_argument("--tauq", default="build/host/bin/tauq")
    ap.add_argument("--machine", default="mps2-an385")
    ap.add_argument("--nm", default="arm-none-eabi-nm")
    ap.add_argument("--duration", type=float, default=0.03)
    ap.add_argument("--addr2line", default="arm-none-eabi-addr2line")
    ap.add_argument("--view", choices=["self", "tree", "line"], default="tree")
    ap.add_argument("--depth", type=int, default=3)
    ap.add_argument("--top", type=int, default=30)
    a = ap.parse_args()
    tick = tick_address(a.nm, a.image)
    with tempfile.TemporaryDirectory() as tmp:
        log = os.path.join(tmp, "exec.log")
        wrapper = os.path.join(tmp, "qemu")
        with open(wrapper, "w") as f:
            f.write(f'#!/bin/sh\nexec qemu-system-arm "$@" -d in_asm,exec,nochain -D {log}\n')
        os.chmod(wrapper, 0o755)
        cmd = [a.tauq, "pil", a.scenario, "--image", a.image, "--machine", a.machine, "--tick-cost",
               "--icount-shift", "2", "--duration", str(a.duration), "--timeout", "120", "--qemu", wrapper,
               "-o", os.path.join(tmp, "out")]
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode >= 2:
            sys.exit(f"{' '.join(cmd)} failed ({p.returncode}):\n{p.stderr}")
        ticks, self_counts, paths, insn_counts = profile(log, tick, a.depth)
    if ticks == 0:
        sys.exit("no tick executed")
    total = sum(self_counts.values())
    print(f"{ticks} ticks, {total / ticks:.0f} instructions per tick (QEMU block log; instructions, not cycles)")
    if a.view == "line":
        for where, n in by_line(a.addr2line, a.image, insn_counts).most_common(a.top):
            print(f"{n / ticks:9.0f} {100 * n / total:5.1f}%  {where[:140]}")
        return
    if a.view == "self":
        top = self_counts.most_common(a.top)
        for (name, n), pretty in zip(top, demangle([k for k, _ in top])):
            print(f"{n / ticks:9.0f} {100 * n / total:5.1f}%  {pretty}")
        return
    inclusive = collections.Counter()
    for path, n in paths.items():
        for d in range(1, len(path) + 1):
            inclusive[path[:d]] += n
    order = sorted(inclusive, key=lambda k: [-inclusive[k[:d]] for d in range(1, len(k) + 1)])
    order = [k for k in order if inclusive[k] / ticks >= 50][: a.top]
    for path, pretty in zip(order, demangle([k[-1] for k in order])):
        print(f"{inclusive[path] / ticks:9.0f}  {'  ' * (len(path) - 1)}{pretty[:110]}")


if __name__ == "__main__":
    main()
