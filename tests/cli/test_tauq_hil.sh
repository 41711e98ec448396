#!/usr/bin/env bash
# Tests of `tauq hil` (host/cli/hil_command.cpp, host/runner/hil_runner.cpp,
# the free-running control loop in firmware/app/control_loop.hpp) through the
# built binary and the rrr3 control image in QEMU mps2-an385 (and netduino2) without -icount,
# its UART on a pty (docs/hil.md): a short run in wall-clock time logs every
# tick, its timing.json counts every frame consistently and its link budget has
# the frame sizes the protocol implies; a link budget that
# does not fit is refused (exit 2) with what would fit; a cut link (the pty
# closed, QEMU stopped) latches comm_loss and a category-1 stop while the
# plant runs on; a firmware that stays silent ends the run after --give-up;
# QEMU is reaped every time.
#   TAUQ=/path/to/tauq tests/cli/test_tauq_hil.sh
set -euo pipefail

NAME=test_tauq_hil
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"

scen=$root/host/scenarios
# QEMU through a wrapper that leaves its pid, to check it is gone afterwards.
cat >"$tmp/qemu" <<WRAP
#!/bin/sh
echo \$\$ >"$tmp/qemu.pid"
exec qemu-system-arm "\$@"
WRAP
chmod +x "$tmp/qemu"
reaped() {
    local pid
    pid=$(cat "$tmp/qemu.pid" 2>/dev/null || echo "")
    if [ -n "$pid" ] && kill -0 "$pid" 2>/dev/null; then fail "$1: QEMU pid $pid still running"; else pass "$1: QEMU reaped"; fi
    rm -f "$tmp/qemu.pid"
}

# The scenario at 100 Hz: an s-curve joint move under PD + gravity (gentle
# enough for one period of latency), frames small against the baud, and a
# rate a loaded 2-core CI machine sustains (docs/hil.md has the 1 kHz figures).
# Its comm timeout is 80 ms: QEMU under load delays frames by tens of ms (the
# 2-tick default at 100 Hz would trip without a cut), and the cut is 200 ms.
sed -e "s/^robot: rrr3/robot: rrr3\nrate_hz: 100/" -e "s/cutoff_hz: 200/cutoff_hz: 20/" \
    "$scen/rrr3_js_move_scurve.yaml" >"$tmp/scurve.yaml"
printf 'supervisor:\n  comm_timeout_s: 0.08\n' >>"$tmp/scurve.yaml"

# 1. A short run: 1 s.
run hil "$tmp/scurve.yaml" --qemu-board mps2-an385 --qemu "$tmp/qemu" --duration 1 -o "$tmp/hil"
if [ "$rc" -le 1 ] && [ -s "$tmp/hil/timing.json" ]; then
    pass "rrr3 s-curve hil 1 s: exit $rc, $(head -c 240 "$tmp/out" | tr '\n' ' ')"
    check_py "HIL log, timing.json and link budget" '
import csv, json, sys
hil = list(csv.DictReader(open(sys.argv[1] + "/log.csv")))
t = json.load(open(sys.argv[1] + "/timing.json")); json.load(open(sys.argv[1] + "/metrics.json"))
assert len(hil) == 100, len(hil)
tx, rx, fw, b = t["to_firmware"], t["to_host"], t["firmware"], t["link_budget"]
assert tx["sent"] + tx["refused"] == 100 and tx["cut"] == 0, tx
# A pty neither drops nor corrupts: every firmware frame arrives, in order.
assert rx["lost"] == 0 and rx["rejected"] == 0 and rx["nack"] == 0 and rx["other"] == 0, rx
assert rx["actuator"] >= 30 and abs(rx["telemetry"] - rx["actuator"]) <= 1, rx
assert fw["periods"] >= 30 and 30 <= fw["samples"] <= tx["sent"] + 1, fw
assert tx["unanswered"] <= tx["sent"], tx
assert t["round_trip"]["n"] == rx["actuator"] - rx["stale"] and t["round_trip"]["p50_us"] > 0, t["round_trip"]
# 3 joints: SENSOR payload 4+4+1+12+12 = 33 B, ACTUATOR 9+12 = 21, TELEMETRY 12+5*12 = 72; a frame is
# COBS(6 + payload + 2) (one overhead byte below 254) and its 0x00.
assert (b["sensor_bytes"], b["actuator_bytes"], b["telemetry_bytes"]) == (33 + 10, 21 + 10, 72 + 10), b
assert b["to_host_bytes_per_tick"] == 31 + 82 and abs(b["capacity_bytes_per_tick"] - 3000.0) < 1e-9, b
assert b["baud_needed"] == 113 * 10 * 100 and b["max_rate_hz"] == 3000000 // 10 // 113, b
# The plant moved under the firmware torques (q1 starts at 0, the move goes to pi/2; a fault on a
# loaded machine may stop it anywhere). Without -icount QEMU keeps host time, so on a loaded
# machine a tick can overrun its period even at SCHED_FIFO (CI saw one at the first tick, TCG still
# translating): then the firmware must have counted it and stopped on its deadline monitor.
late = fw["ticks_late"] + fw["periods_missed"]
if late == 0:
    assert abs(float(hil[-1]["q1"])) > 0.05, hil[-1]["q1"]
else:
    assert "deadline" in t["faults_seen"], (late, t["faults_seen"])
print("100 ticks, %d answered, round trip p50 %.1f ms p99 %.1f ms, firmware %d periods, %d without a new sample%s" %
      (rx["actuator"] - rx["stale"], t["round_trip"]["p50_us"] / 1e3, t["round_trip"]["p99_us"] / 1e3,
       fw["periods"], fw["samples_missing"], ", %d late: deadline stop" % late if late else ""))' "$tmp/hil"
else
    fail "rrr3 s-curve hil: exit $rc" "$(cat "$tmp/out" "$tmp/err")"
fi
reaped "short run"

# 1b. The same on netduino2: QEMU halted until the pty is open, then the image's ready byte, then both
# timing modes on its SysTick (the shared Cortex-M board code).
run hil "$tmp/scurve.yaml" --qemu-board netduino2 --qemu "$tmp/qemu" --duration 1 -o "$tmp/hil-nd2"
if [ "$rc" -le 1 ] && [ -s "$tmp/hil-nd2/timing.json" ]; then
    check_py "netduino2: HIL log and timing.json" '
import csv, json, sys
hil = list(csv.DictReader(open(sys.argv[1] + "/log.csv")))
t = json.load(open(sys.argv[1] + "/timing.json"))
tx, rx, fw = t["to_firmware"], t["to_host"], t["firmware"]
assert len(hil) == 100 and tx["sent"] + tx["refused"] == 100, (len(hil), tx)
assert rx["lost"] == 0 and rx["rejected"] == 0 and rx["nack"] == 0, rx
assert rx["actuator"] >= 30 and fw["periods"] >= 30 and fw["samples"] >= 30, (rx, fw)
print("netduino2: 100 ticks, firmware %d periods, %d samples, round trip p50 %.1f ms" %
      (fw["periods"], fw["samples"], t["round_trip"]["p50_us"] / 1e3))' "$tmp/hil-nd2"
else
    fail "netduino2 hil: exit $rc" "$(cat "$tmp/out" "$tmp/err")"
fi
reaped "netduino2 run"

# 2. The link budget: 7 joints at 1 kHz do not fit 921600 baud.
expect_error "budget refused" "does not fit.*fits at [0-9]+ Hz.*from [0-9]+ baud" hil "$scen/iiwa14_os_circle_trap.yaml" \
    --qemu-board mps2-an385 --baud 921600 -o "$tmp/refused"
if [ -e "$tmp/refused" ]; then fail "budget refused: wrote $tmp/refused"; else pass "budget refused: nothing written"; fi
expect_error "no port" "one of --port" hil "$scen/rrr3_js_full.yaml" -o "$tmp/none"
expect_error "bad board" "not one of mps2-an385, netduino2" hil "$scen/rrr3_js_full.yaml" --qemu-board nosuch -o "$tmp/none"
expect_error "bad baud" "not a termios rate" hil "$scen/rrr3_js_full.yaml" --port /dev/null --baud 1234567 -o "$tmp/none"

# 3. A cut link, both ways: 200 ms at 0.3 s into a 1 s run.
for how in close sigstop; do
    start=$(date +%s.%N)
    run hil "$tmp/scurve.yaml" --qemu-board mps2-an385 --qemu "$tmp/qemu" --duration 1 \
        --cut-at 0.3 --cut-ms 200 --cut-how "$how" -o "$tmp/cut_$how"
    took=$(echo "$(date +%s.%N) - $start" | bc)
    if [ "$rc" -le 1 ] && [ -s "$tmp/cut_$how/timing.json" ] && [ -s "$tmp/cut_$how/log.csv" ]; then
        check_py "cut link ($how): comm_loss, category-1 stop, plant ran on (${took} s)" '
import csv, json, sys
t = json.load(open(sys.argv[1] + "/timing.json")); log = list(csv.DictReader(open(sys.argv[1] + "/log.csv")))
assert "comm_loss" in t["faults_seen"], t["faults_seen"]
c = t["cut_link"]
assert c["how"] == sys.argv[2] and abs(c["at_s"] - 0.3) < 1e-9 and abs(c["duration_s"] - 0.2) < 1e-9, c
# Category 1: the firmware decelerates under control (STOPPING) before torque off.
s = t["states_seen"]
assert "stopping" in s and (("fault" not in s) or s.index("stopping") < s.index("fault")), s
assert len(log) == 100 and t["to_firmware"]["cut"] == 20, (len(log), t["to_firmware"])
# The plant ran on through the cut: every tick logged. (first_fault_s is not held to the cut:
# a loaded machine may delay frames past the timeout before it.)
print("states %s, first fault at %.2f s, %d SENSOR not sent, firmware: %d ticks without a new sample" %
      (s, t["first_fault_s"], t["to_firmware"]["cut"], t["firmware"]["samples_missing"]))' "$tmp/cut_$how" "$how"
    else
        fail "cut link ($how): exit $rc" "$(cat "$tmp/out" "$tmp/err")"
    fi
    reaped "cut link ($how)"
done

# 4. The firmware frozen for longer than --give-up: the run ends, recorded, exit 1.
start=$(date +%s)
run hil "$tmp/scurve.yaml" --qemu-board mps2-an385 --qemu "$tmp/qemu" --duration 3 \
    --cut-at 0.2 --cut-ms 5000 --cut-how sigstop --give-up 0.3 -o "$tmp/gaveup"
took=$(($(date +%s) - start))
if [ "$rc" -eq 1 ] && [ "$took" -le 4 ] &&
    "$py" -c 'import json,sys; t=json.load(open(sys.argv[1])); assert t["gave_up"] and 0.4 <= t["gave_up_at_s"] <= 1.0, t' \
        "$tmp/gaveup/timing.json" 2>"$tmp/py.err"; then
    pass "gave up after 0.3 s of silence: exit 1 in ${took} s, $(grep -o '"gave_up_at_s": [0-9.]*' "$tmp/gaveup/timing.json")"
else
    fail "give up: exit $rc in ${took} s" "$(cat "$tmp/out" "$tmp/err" "$tmp/py.err" 2>/dev/null)"
fi
reaped "give up"

if expect_ok "help" hil --help && grep -q -- "--qemu-board" "$tmp/out" && grep -q -- "--baud" "$tmp/out"; then
    pass "help: options"
fi

finish
