#!/usr/bin/env python3
"""make qemu-uart-rate (docs/hil.md, "What QEMU's UART carries").

How many bytes per second QEMU's UART model takes from the host, the
ceiling of any host -> firmware stream in `tauq hil --qemu-board`. QEMU
runs BOARD's IMAGE as `tauq hil` starts it (no -icount, single-threaded
TCG, the UART on a pty: host/runner/qemu_process.cpp); the host writes
zero bytes (COBS frame delimiters: empty frames the firmware drops) as fast
as the pty takes them; once the pty is full it takes exactly what QEMU
drains, and the bytes written over the next SECONDS are the rate. Prints
one line; exits non-zero if QEMU does not start.

  tests/target/qemu_uart_rate.py IMAGE [--board mps2-an385|netduino2] [--seconds S] [--normal]

QEMU runs at SCHED_FIFO 70 where allowed, as under `tauq hil`; --normal runs
it at the normal policy (as `tauq hil --no-fifo`).
"""
import os
import re
import select
import subprocess
import sys
import time
import tty

# As `tauq hil` runs QEMU (host/runner/hil_runner.cpp's kQemuPriority): SCHED_FIFO
# where allowed, else the normal policy (--normal forces it).
QEMU_PRIORITY = 70


def realtime(allowed):
    """preexec_fn: QEMU at SCHED_FIFO QEMU_PRIORITY if allowed and permitted."""
    def apply():
        if allowed:
            try:
                os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(QEMU_PRIORITY))
            except PermissionError:
                pass
    return apply


def fifo_permitted():
    try:
        os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(QEMU_PRIORITY))
        os.sched_setscheduler(0, os.SCHED_OTHER, os.sched_param(0))
        return True
    except PermissionError:
        return False


def measure(image, board, seconds, fifo=True):
    qemu = subprocess.Popen(["qemu-system-arm", "-M", board, "-nographic", "-semihosting-config",
                             "enable=on,target=native", "-accel", "tcg,thread=single", "-serial", "pty",
                             "-monitor", "none", "-kernel", image],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            preexec_fn=realtime(fifo))
    try:
        m = re.search(r"(/dev/pts/\d+)", qemu.stdout.readline())
        if not m:
            sys.exit("qemu_uart_rate: QEMU did not report its pty")
        fd = os.open(m.group(1), os.O_RDWR | os.O_NONBLOCK | os.O_NOCTTY)
        tty.setraw(fd)
        time.sleep(1.0)  # the image's start-up: bytes before it enables receive are dropped
        block = b"\0" * 256
        counting, sent, start = False, 0, time.monotonic()
        while not counting or time.monotonic() - start < seconds:
            readable, writable, _ = select.select([fd], [fd], [], 0.1)
            if readable:
                try:
                    os.read(fd, 4096)  # whatever the firmware says, so its writes never block
                except BlockingIOError:
                    pass
            full = not writable
            if writable:
                try:
                    n = os.write(fd, block)
                    sent += n if counting else 0
                    full = n < len(block)
                except BlockingIOError:
                    full = True
            if full and not counting:
                # The pty is full: from here on it takes exactly what QEMU drains.
                counting, start = True, time.monotonic()
            elif not counting and time.monotonic() - start > 10:
                sys.exit("qemu_uart_rate: the pty never filled in 10 s: QEMU took every byte at once "
                         "(its UART drops bytes while the guest has receive disabled)")
        return sent / (time.monotonic() - start)
    finally:
        qemu.kill()
        qemu.wait()


def main():
    if len(sys.argv) < 2 or sys.argv[1].startswith("-"):
        sys.exit(__doc__)
    def option(name, default):
        return sys.argv[sys.argv.index(name) + 1] if name in sys.argv else default
    image = sys.argv[1]
    board = option("--board", "mps2-an385")
    seconds = float(option("--seconds", "5"))
    if not os.path.exists(image):
        sys.exit("qemu_uart_rate: %s: no such image (make %s)" % (image, image))
    fifo = "--normal" not in sys.argv and fifo_permitted()
    rate = measure(image, board, seconds, fifo)
    load = open("/proc/loadavg").read().split()[0]
    print("QEMU %s UART, host -> firmware: %.1f kB/s (%.0f us a byte; %g s with the pty full, QEMU at %s, "
          "load %s on %d CPUs)" % (board, rate / 1000, 1e6 / rate if rate else 0, seconds,
                                   "SCHED_FIFO %d" % QEMU_PRIORITY if fifo else "the normal policy", load,
                                   os.cpu_count()))


if __name__ == "__main__":
    main()
