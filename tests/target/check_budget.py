#!/usr/bin/python3
"""The target images against the board budget: 64 KiB flash, 16 KiB RAM.

  check_budget.py --size arm-none-eabi-size ELF...

For each image (its linker map ELF.map beside it, its objects compiled with
-fcallgraph-info=su so each has a .ci call graph beside it):

  flash = text + data                      (arm-none-eabi-size; data is loaded from flash)
  RAM   = data + bss + stack reserve       (the reserve: the linker symbol _min_stack_size)
  stack = the worst case from the call graph: the deepest path from any
          thread-mode root (Reset_Handler, main, the static constructors) plus,
          for every exception handler in the image, its deepest path and the
          32 B the core stacks on entry (all of them nesting: an upper bound)

and fails, naming the image and the figure, if flash > 65536, RAM > 16384
or stack > the reserve (the reserve would not hold the program). Run it
where the images were linked (the repository root: the map's object paths
are relative to it). The call graph
must be complete: recursion, an indirect call or a callee with no stack figure
(other than the C library's leaf routines below) fails too. Exit 0 all within,
1 over budget, 2 bad input.
"""
import argparse
import os
import re
import subprocess
import sys

FLASH_BUDGET = 64 * 1024
RAM_BUDGET = 16 * 1024
EXCEPTION_FRAME = 32  # r0-r3, r12, lr, pc, xPSR (Cortex-M3, no FPU)
# newlib-nano / libgcc routines the firmware calls: leaves (they call nothing
# of ours); the bound is their push plus locals, read off their disassembly.
LIBRARY_LEAF_BYTES = 64
LIBRARY_LEAVES = re.compile(r"(memcpy|memset|memmove|memcmp|strlen|__aeabi_\w+|__udivmoddi4|__(u)?div(mod)?[sd]i\d)$")

ASM_BRANCH_TARGETS = {"tauq_cortex_m_report_exception"}  # hal/cortex-m/fault.cpp
NODE = re.compile(r'node: \{ title: "([^"]+)" label: "([^"]*)"')
EDGE = re.compile(r'edge: \{ sourcename: "([^"]+)" targetname: "([^"]+)"')
FRAME = re.compile(r"\\n(\d+) bytes \(([a-z,]+)\)")


def fail(msg, code=2):
    print(f"check_budget: {msg}", file=sys.stderr)
    sys.exit(code)


def objects_of(elf):
    mapfile = os.path.splitext(elf)[0] + ".map"
    if not os.path.exists(mapfile):
        fail(f"{elf}: no linker map {mapfile}")
    objs = [l.split(None, 1)[1].strip() for l in open(mapfile) if l.startswith("LOAD ") and l.strip().endswith(".o")]
    if not objs:
        fail(f"{mapfile}: no objects listed")
    return objs


def call_graph(elf):
    """frames: name -> bytes; calls: name -> callee names; for every function of the image's objects."""
    frames, calls = {}, {}
    for obj in objects_of(elf):
        ci = os.path.splitext(obj)[0] + ".ci"
        if not os.path.exists(ci):
            fail(f"{elf}: no call graph {ci} (compile with -fcallgraph-info=su)")
        text = open(ci).read()
        for title, label in NODE.findall(text):
            m = FRAME.search(label)
            if not m:
                continue  # a callee declared here, defined elsewhere
            if "dynamic" in m.group(2):
                fail(f"{elf}: {title} has a dynamic stack frame ({m.group(2)})")
            name = title.split(":")[-1].lstrip("*")  # file:name for internal linkage, *name for an asm name
            frames[name] = max(frames.get(name, 0), int(m.group(1)))
            calls.setdefault(name, set())
        for src, dst in EDGE.findall(text):
            calls.setdefault(src.split(":")[-1].lstrip("*"), set()).add(dst.split(":")[-1].lstrip("*"))
    return frames, calls


def worst_stack(elf, nm):
    frames, calls = call_graph(elf)
    linked = set(subprocess.run([nm, elf], check=True, capture_output=True, text=True).stdout.split())
    depth, via = {}, {}

    def deepest(f, path):
        if f in depth:
            return depth[f]
        if f in path:
            fail(f"{elf}: recursion through {f}: no static stack bound")
        if f not in frames and re.search(r"[CD]1[EI]", f):
            f = re.sub(r"([CD])1([EI])", r"\g<1>2\g<2>", f)  # the complete-object ctor/dtor: an alias of the base one
        if f == "__indirect_call" and path[-1:] == ["Reset_Handler"]:
            # Its only indirect calls: the static constructors of the init arrays.
            return max((deepest(g, path) for g in frames if g in linked and g.startswith("_GLOBAL__sub_I_")), default=0)
        if f not in frames:
            if f == "__indirect_call":
                fail(f"{elf}: an indirect call in {path[-1]}: no static stack bound")
            if LIBRARY_LEAVES.match(f):
                return LIBRARY_LEAF_BYTES
            fail(f"{elf}: no stack figure for {f} (called from {path[-1]})")
        best = max(calls.get(f, ()), key=lambda g: deepest(g, path + [f]), default=None)
        d = frames[f] + (deepest(best, path + [f]) if best else 0)
        depth[f], via[f] = d, best
        return d

    def chain(f):
        out = []
        while f:
            out.append((f, frames.get(f, LIBRARY_LEAF_BYTES)))
            f = via.get(f)
        return out

    called = {g for f in frames if f in linked for g in calls.get(f, ())}
    roots = [f for f in frames if f in linked and f not in called and not f.startswith("_GLOBAL__sub_I_")]
    # Exception entries: the vector table's handlers, and the fault report the
    # naked Default_Handler branches to (in asm, so no edge in the graph).
    handlers = [f for f in roots if (f.endswith("_Handler") and f != "Reset_Handler") or f in ASM_BRANCH_TARGETS]
    top = max((f for f in roots if f not in handlers), key=lambda f: deepest(f, []))
    entry = {h: 0 if h in ASM_BRANCH_TARGETS else EXCEPTION_FRAME for h in handlers}  # a branch stacks nothing
    total = deepest(top, []) + sum(deepest(h, []) + entry[h] for h in handlers)
    return total, chain(top) + [(f"{h} (+{entry[h]} B entry)", deepest(h, [])) for h in handlers]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size", default="arm-none-eabi-size")
    ap.add_argument("--nm", default="arm-none-eabi-nm")
    ap.add_argument("--why", action="store_true", help="print the deepest call path (frame per function)")
    ap.add_argument("images", nargs="+")
    a = ap.parse_args()
    over = []
    print(f"{'image':<44} {'flash':>14} {'RAM (+stack reserve)':>26} {'worst stack':>18}")
    for elf in a.images:
        if not os.path.exists(elf):
            fail(f"{elf}: no such image")
        berkeley = subprocess.run([a.size, elf], check=True, capture_output=True, text=True).stdout.splitlines()[1].split()
        text, data, bss = int(berkeley[0]), int(berkeley[1]), int(berkeley[2])
        syms = subprocess.run([a.nm, elf], check=True, capture_output=True, text=True).stdout
        m = re.search(r"^([0-9a-f]+) [aA] _min_stack_size$", syms, re.M)
        if not m:
            fail(f"{elf}: no _min_stack_size symbol (the linker script's stack reserve)")
        reserve = int(m.group(1), 16)
        stack, path = worst_stack(elf, a.nm)
        if a.why:
            names = subprocess.run(["c++filt"], input="\n".join(f for f, _ in path), capture_output=True,
                                   text=True).stdout.splitlines()
            for (_, b), n in zip(path, names):
                print(f"    {b:>6} B  {n[:150]}")
        flash, ram = text + data, data + bss + reserve
        print(f"{elf:<44} {flash:>7} / {FLASH_BUDGET} {ram:>8} ({reserve:>5}) / {RAM_BUDGET} {stack:>7} / {reserve:>5}")
        if flash > FLASH_BUDGET:
            over.append(f"{elf}: flash {flash} B (text {text} + data {data}) over {FLASH_BUDGET} B")
        if ram > RAM_BUDGET:
            over.append(f"{elf}: RAM {ram} B (data {data} + bss {bss} + stack reserve {reserve}) over {RAM_BUDGET} B")
        if stack > reserve:
            over.append(f"{elf}: worst-case stack {stack} B over its reserve {reserve} B (_min_stack_size)")
    for o in over:
        print(o, file=sys.stderr)
    sys.exit(1 if over else 0)


if __name__ == "__main__":
    main()
