#!/usr/bin/env python3
"""Rewrites the protocol version of the raw seeds of fuzz_command and fuzz_frame.

Usage: raw_seed_version.py VERSION [SEED...]   (default: corpus/command/raw_*, corpus/frame/*)

A raw seed of fuzz_command is its mode byte (odd: raw link bytes), then COBS
frames ending in 0x00 (firmware/proto/frame.hpp); one of fuzz_frame (in a
directory named frame) is the frames alone. A frame of another version
is refused at its header, so after a version bump the raw seeds reach
nothing past it: each frame gets VERSION and its CRC-16/IBM-3740 again.
A frame whose CRC does not check is left as it is (it is meant to be bad).
"""
import glob
import os
import sys


def crc16(data):  # CRC-16/IBM-3740: polynomial 0x1021, initial 0xFFFF
    c = 0xFFFF
    for b in data:
        c ^= b << 8
        for _ in range(8):
            c = ((c << 1) ^ 0x1021) & 0xFFFF if c & 0x8000 else (c << 1) & 0xFFFF
    return c


def cobs_decode(b):
    out, i = bytearray(), 0
    while i < len(b):
        code = b[i]
        out += b[i + 1 : i + code]
        i += code
        if code < 0xFF and i < len(b):
            out.append(0)
    return bytes(out)


def cobs_encode(d):
    out, block = bytearray(), bytearray()
    for x in d:
        if x == 0:
            out += bytes([len(block) + 1]) + block
            block = bytearray()
            continue
        block.append(x)
        if len(block) == 254:
            out += b"\xff" + block
            block = bytearray()
    return bytes(out + bytes([len(block) + 1]) + block)


def main():
    if len(sys.argv) < 2 or not sys.argv[1].isdigit():
        print(__doc__.split("\n")[2], file=sys.stderr)
        return 2
    version = int(sys.argv[1])
    here = os.path.dirname(os.path.abspath(__file__))
    seeds = sys.argv[2:] or sorted(glob.glob(os.path.join(here, "corpus", "command", "raw_*")) +
                                   glob.glob(os.path.join(here, "corpus", "frame", "*")))
    for path in seeds:
        data = open(path, "rb").read()
        mode = 0 if os.path.basename(os.path.dirname(os.path.abspath(path))) == "frame" else 1
        *frames, tail = data[mode:].split(b"\0")
        out, changed = bytearray(data[:mode]), 0
        for f in frames:
            d = cobs_decode(f)
            if len(d) >= 8 and crc16(d[:-2]) == int.from_bytes(d[-2:], "little") and d[0] != version:
                d = bytes([version]) + d[1:-2]
                d += crc16(d).to_bytes(2, "little")
                changed += 1
            out += cobs_encode(d) + b"\0"
        out += tail
        with open(path, "wb") as fh:
            fh.write(bytes(out))
        print("%s: %d of %d frames now version %d" % (os.path.basename(path), changed, len(frames), version))
    return 0


if __name__ == "__main__":
    sys.exit(main())
