#!/usr/bin/env python3
"""Nothing lost silently: for every PIL run under OUT (OUT/NAME/link.json,
written by `tauq pil`), what the image counted (its STATUS report) must match
what the host's link faults did to the SENSOR frames:

    refused frames          = corrupted
    lost in sequence gaps   = dropped + corrupted   (a lost frame spent its number)
    ticks without a sample  = dropped + corrupted   (frame_delay: the frames lost behind the late one)
    repeats dropped         = duplicated
    stale samples           = 0

    tests/safety/check_link_counts.py OUT
Exits 1 on a mismatch or when OUT has no run.
"""
import glob
import json
import os
import sys


def main():
    if len(sys.argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    paths = sorted(glob.glob(os.path.join(sys.argv[1], "*", "link.json")))
    bad = 0
    for path in paths:
        d = json.load(open(path))
        i, f = d["injected"], d["firmware"]
        lost = i["dropped"] + i["corrupted"]
        checks = [("refused", f["rx_rejected"], i["corrupted"]), ("seq lost", f["seq_lost"], lost),
                  ("ticks without a sample", f["samples_lost"], lost),
                  ("repeats", f["seq_duplicates"], i["duplicated"]), ("stale", f["samples_stale"], 0)]
        wrong = ["%s %d, expected %d" % (n, got, want) for n, got, want in checks if got != want]
        name = os.path.basename(os.path.dirname(path))
        if wrong:
            bad += 1
            print("FAIL %s: %s" % (name, "; ".join(wrong)))
        else:
            print("ok   %s: %d dropped, %d corrupted, %d delayed, %d duplicated; the image: %d refused, %d lost, "
                  "%d repeats, %d samples" % (name, i["dropped"], i["corrupted"], i["delayed"], i["duplicated"],
                                              f["rx_rejected"], f["seq_lost"], f["seq_duplicates"], f["samples"]))
    if not paths:
        print("no link.json under " + sys.argv[1], file=sys.stderr)
        return 1
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
