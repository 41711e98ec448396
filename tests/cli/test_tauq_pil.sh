#!/usr/bin/env bash
# Tests of `tauq pil` (host/cli/pil_command.cpp, host/runner/pil_runner.cpp)
# through the built binary and the built control images: a short run of seed
# 001's step in QEMU writes complete log.csv/metrics.json and its tau_raw
# equals tauq sil's on every tick; a QEMU that never answers, answers with a
# bad CRC or exits fails the run (exit 2, a dump of the last frames, nothing
# written) and is reaped; an image of another robot fails the HELLO check;
# an image of the other board never says it listens (netduino2's ready
# byte); bad options (an unknown --board) exit 2 naming the problem.
#   TAUQ=/path/to/tauq tests/cli/test_tauq_pil.sh
set -euo pipefail

NAME=test_tauq_pil
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"

scen=$root/host/scenarios
fake=$root/tests/cli/fake_qemu.py
images=${TAUQ_TARGET_DIR:-$root/build/target}/mps2-an385

if expect_ok "rrr3_js_full 0.3 s" pil "$scen/rrr3_js_full.yaml" --duration 0.3 -o "$tmp/pil"; then
    if grep -q "rrr3_js_full: rrr3 computed_torque/full fixed, 0.300 s (300 ticks)" "$tmp/out" &&
        [ -s "$tmp/pil/log.csv" ] && [ -s "$tmp/pil/metrics.json" ] && ! ls "$tmp/pil"/*.tmp >/dev/null 2>&1; then
        pass "rrr3_js_full pil: $(head -c 200 "$tmp/out")"
    else
        fail "rrr3_js_full pil: summary or files" "$(cat "$tmp/out")"
    fi
fi
if expect_ok "rrr3_js_full sil" sil "$scen/rrr3_js_full.yaml" -o "$tmp/sil"; then
    check_py "tau_raw PIL == SIL, 300 ticks" '
import csv, sys
sil = list(csv.DictReader(open(sys.argv[1]))); pil = list(csv.DictReader(open(sys.argv[2])))
assert len(pil) == 300, len(pil)
cols = [c for c in pil[0] if c.startswith("tau_raw")]
assert len(cols) == 3, cols
moving = 0
for k, (a, b) in enumerate(zip(sil, pil)):
    for c in cols:
        assert a[c] == b[c], (k, c, a[c], b[c])
    moving += any(int(b[c]) != 0 for c in cols)
assert moving > 250, moving  # the comparison is not of zeros
print("%d ticks x %d joints identical, %d with nonzero torque" % (len(pil), len(cols), moving))' \
        "$tmp/sil/log.csv" "$tmp/pil/log.csv"
fi

# A misbehaving QEMU: the run fails within the timeout and the process is gone.
for mode in silent garbage exit; do
    case $mode in
        silent) pattern="no reply from the firmware within 1" ;;
        garbage) pattern="corrupt frame.*bad CRC" ;;
        exit) pattern="did not connect|closed the UART" ;;
    esac
    export FAKE_QEMU_MODE=$mode FAKE_QEMU_PIDFILE=$tmp/fake.pid
    rm -f "$FAKE_QEMU_PIDFILE"
    expect_error "fake QEMU $mode" "$pattern" pil "$scen/rrr3_js_full.yaml" --qemu "$fake" --timeout 1 -o "$tmp/bad_$mode"
    if [ -e "$tmp/bad_$mode" ]; then fail "fake QEMU $mode: wrote $tmp/bad_$mode"; else pass "fake QEMU $mode: nothing written"; fi
    if [ "$mode" != exit ]; then
        if grep -q "last frames" "$tmp/err" && grep -q -- "-> HELLO" "$tmp/err"; then
            pass "fake QEMU $mode: frame dump"
        else
            fail "fake QEMU $mode: no frame dump" "$(cat "$tmp/err")"
        fi
    fi
    pid=$(cat "$FAKE_QEMU_PIDFILE" 2>/dev/null || echo "")
    if [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null; then fail "fake QEMU $mode: pid $pid still running"; else pass "fake QEMU $mode: reaped"; fi
    unset FAKE_QEMU_MODE FAKE_QEMU_PIDFILE
done

expect_error "image of another robot" "HELLO.*does not match" pil "$scen/rrr3_js_full.yaml" \
    --image "$images/planar2/tauq-fw.elf" -o "$tmp/wrong"
# The netduino2 host waits for the image's ready byte: an mps2 image there never sends it (it locks up).
expect_error "mps2 image on netduino2" "no ready byte \(0x00\) from the image|QEMU closed the UART" pil "$scen/rrr3_js_full.yaml" \
    --board netduino2 --image "$images/rrr3/tauq-fw.elf" -o "$tmp/wrong_board"
FAKE_QEMU_MODE=silent FAKE_QEMU_PIDFILE=$tmp/fake.pid expect_error "netduino2: no ready byte" \
    "no ready byte \(0x00\) from the image within 5" pil "$scen/rrr3_js_full.yaml" --board netduino2 --qemu "$fake" -o "$tmp/none"
expect_error "missing image" "no control image" pil "$scen/rrr3_js_full.yaml" --image "$tmp/none.elf" -o "$tmp/none"
expect_error "unknown board" "--board: no board stm32 \(boards: mps2-an385, netduino2\)" pil "$scen/rrr3_js_full.yaml" \
    --board stm32 -o "$tmp/none"
expect_error "bad timeout" "--timeout" pil "$scen/rrr3_js_full.yaml" --timeout 0 -o "$tmp/none"
expect_error "missing scenario" "no_such|cannot|not found|exist" pil "$tmp/no_such.yaml"
if [ -e "$tmp/none" ]; then fail "bad input wrote $tmp/none"; else pass "bad input: nothing written"; fi

if expect_ok "help" pil --help && grep -q -- "--image" "$tmp/out" && grep -q -- "--board" "$tmp/out" &&
    grep -qi "radians" "$tmp/out"; then
    pass "help: options and units"
fi

finish
