#!/usr/bin/env bash
# make bench-traj-target: runs tests/target/traj_bench_main.cpp's image under
# QEMU -icount and prints its timer counts as instructions (counts * 40 / 2^S;
# instructions executed, not cycles) beside the budgets of issue 25:
# a 7-joint plan <= 30,000 in the worst case, sampling <= 1,000 per tick.
#
# FLOOR_ELF (tests/target/traj_floor_main.cpp): the cost floor, the
# rest-to-rest plan and the planner's primitives, each a worst and a mean.
#
#   bench_traj.sh ELF [FLOOR_ELF]
set -euo pipefail
[[ $# -eq 1 || $# -eq 2 ]] || { echo "usage: $0 ELF [FLOOR_ELF]" >&2; exit 2; }
shift_s=2
out=$(QEMU_EXTRA_ARGS="-icount shift=$shift_s" "$(dirname "$0")/run_qemu.sh" "$1" 600)
echo "$out" | head -1
echo "$out" | awk -v per=$((40 >> shift_s)) '
    /^plan: / || /^sample per tick: / || (/^phase / && !/^phase at/) {
        name = $0; sub(/:.*/, "", name)
        match($0, /worst [0-9]+/); worst = substr($0, RSTART + 6, RLENGTH - 6) * per
        match($0, /mean [0-9]+/); mean = substr($0, RSTART + 5, RLENGTH - 5) * per
        match($0, /\(at [0-9]+\)/); at = substr($0, RSTART + 4, RLENGTH - 5)
        match($0, /n [0-9]+$/); n = substr($0, RSTART + 2)
        budget = name == "plan" ? 30000 : 1000
        if (name ~ /^phase /)
            printf "  %-18s worst %10d instructions (move %s), mean %10d (7 joints)\n", name, worst, at, mean
        else
            printf "%-16s worst %10d instructions (%s %s), mean %10d, over %d; budget %d: %s\n", name, worst,
                   name == "plan" ? "move" : "tick", at, mean, n, budget, worst <= budget ? "met" : "NOT met"
    }
    /^phase at worst plan: / {
        n = split($0, f, /[ ,]+/); line = "  at the worst plan:"
        for (i = 1; i <= n; ++i) if (f[i] ~ /^[0-9]+$/) f[i] = f[i] * per
        for (i = 5; i <= n; ++i) line = line " " f[i]
        print line
    }
    /^failed plans: / { print }'
[[ $# -eq 2 ]] || exit 0
floor=$(QEMU_EXTRA_ARGS="-icount shift=$shift_s" "$(dirname "$0")/run_qemu.sh" "$2" 600)
echo "$floor" | awk -v per=$((40 >> shift_s)) '
    BEGIN { print "floor (instructions per call; means to ~1, worst cases to +-" per "):" }
    /^floor / {
        name = $0; sub(/^floor /, "", name); sub(/: worst.*/, "", name)
        match($0, /worst -?[0-9]+/); worst = substr($0, RSTART + 6, RLENGTH - 6) * per
        match($0, /mean16 -?[0-9]+/); mean = substr($0, RSTART + 7, RLENGTH - 7) * per / 16
        match($0, /n [0-9]+$/); n = substr($0, RSTART + 2)
        printf "  %-40s worst %8d, mean %9.1f, over %d\n", name, worst, mean, n
    }'
