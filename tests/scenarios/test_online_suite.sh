#!/usr/bin/env bash
# Issue 25's scenarios (host/scenarios/online): three target changes in a
# move, a jog in velocity mode, a jerk-limited category-1 stop from full
# speed, each replanned in RUN from the scenario's `commands:`. The suite
# runs them in SIL in fixed point and in double (every expect: bound must
# hold), and host/plot/traj_jerk_figure.py checks the reference's jerk of
# the two moves against their jmax (10 rad/s^3, within 2 LSB of q̇_des per
# tick squared) and draws the figures into the run directories.
#   TAUQ=/path/to/tauq tests/scenarios/test_online_suite.sh
set -euo pipefail
NAME=test_online_suite
source "$(dirname "$0")/../cli/cli_lib.sh"
dir=$root/host/scenarios/online

for scalar in fixed double; do
    check_suite "online scenarios in $scalar" "$dir" "$tmp/$scalar" --scalar "$scalar"
done

marks_retarget=0.6,1.3,2.0
marks_jog=0.5,1.5,2.0,3.5
for s in retarget jog; do
    log=$tmp/fixed/rrr3_online_$s/log.csv
    marks=marks_$s
    if [ ! -f "$log" ]; then
        fail "jerk of rrr3_online_$s: no log" ""
        continue
    fi
    check_cmd "jerk of rrr3_online_$s" "$py" "$root/host/plot/traj_jerk_figure.py" "$log" \
        "$tmp/fixed/rrr3_online_$s/jerk.png" --jmax 10 --mark "${!marks}" \
        --title "rrr3_online_$s (SIL, Q16.16): the reference"
done

finish
