#!/usr/bin/python3
# A stand-in for qemu-system-arm in tests of `tauq pil`: connects to the UART
# socket given as -chardev socket,...,path=SOCK and misbehaves as
# FAKE_QEMU_MODE says: "silent" (never answers), "garbage" (answers with a
# frame whose CRC is wrong), "exit" (exits at once, never connects).
# Writes its pid to $FAKE_QEMU_PIDFILE so the test can check it was reaped.
import os
import socket
import sys
import time

def cobs(raw):
    out, block = bytearray(), bytearray()
    for b in raw:
        if b == 0:
            out += bytes([len(block) + 1]) + block
            block = bytearray()
        else:
            block.append(b)
    return bytes(out + bytes([len(block) + 1]) + block)


mode = os.environ.get("FAKE_QEMU_MODE", "silent")
pidfile = os.environ.get("FAKE_QEMU_PIDFILE")
if pidfile:
    with open(pidfile, "w") as f:
        f.write(str(os.getpid()))
if mode == "exit":
    sys.exit(3)
args = sys.argv[1:]
spec = args[args.index("-chardev") + 1]
path = [p.split("=", 1)[1] for p in spec.split(",") if p.startswith("path=")][0]
s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
s.connect(path)
if mode == "garbage":
    s.recv(256)  # the HELLO
    # An ACK frame (version byte 1, type 0x20, seq 0, length 2, acked seq 0) with a wrong CRC.
    s.sendall(cobs(bytes([0x01, 0x20, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0xAB, 0xCD])) + b"\0")
time.sleep(600)
