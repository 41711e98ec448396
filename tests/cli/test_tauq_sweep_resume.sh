#!/usr/bin/env bash
# Kill-and-resume of `tauq sweep run --local` (docs/sweeps.md "Resuming"): a 40-run
# sweep of short rrr3 runs is killed half-way, twice -- once with SIGTERM to the
# engine (it kills its runs and exits), once with SIGKILL to its whole process group
# (as a crash would, leaving half-written temporaries) -- and resumed. Afterwards
# every run has its result, the results finished before the kill are untouched
# (same inode, same bytes), the resumed engine ran exactly the runs that were
# missing, and the results equal those of an uninterrupted sweep.
#   TAUQ=/path/to/tauq tests/cli/test_tauq_sweep_resume.sh
set -euo pipefail

NAME=test_tauq_sweep_resume
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"

cp "$root/tests/cli/sweep_short_rrr3.yaml" "$tmp/base.yaml"
cat >"$tmp/resume.yaml" <<'YAML'
name: resume
base: base.yaml
seed: 3
samples: 40
parameters:
  - path: plant.payload_kg
    uniform: [0, 5]
YAML
N=40

results() { ls "$1/results" | grep -c '^[0-9]*$' || true; }
snapshot() { for r in "$1"/results/[0-9]*; do [ -d "$r" ] && echo "$(basename "$r") $(stat -c %i "$r/result.json") $(md5sum <"$r/result.json" | cut -c1-32)"; done | sort; }

# Starts the engine in its own process group, waits for about half the results, kills it.
kill_half_way() {  # DIR SIGNAL TARGET(engine|group)
    local dir=$1 sig=$2 target=$3
    (cd "$tmp" && exec setsid "$tauq" sweep run "$dir" --local -j 2) >"$tmp/engine.out" 2>"$tmp/engine.err" &
    local pid=$!
    local waited=0
    while [ "$(results "$dir")" -lt $((N / 2)) ] && [ $waited -lt 600 ]; do sleep 0.05; waited=$((waited + 1)); done
    if [ "$target" = group ]; then kill -"$sig" -- -"$pid"; else kill -"$sig" "$pid"; fi
    wait "$pid" 2>/dev/null || true
    # No run of this engine may outlive it.
    local left=0
    for _ in $(seq 50); do
        left=$(ps -eo pgid=,args= | awk -v g="$pid" '$1 == g' | grep -c "sweep run" || true)
        [ "$left" = 0 ] && break
        sleep 0.05
    done
    echo "$left"
}

expect_ok "plan" sweep plan "$tmp/resume.yaml" -o "$tmp/ref" && expect_ok "plan" sweep plan "$tmp/resume.yaml" -o "$tmp/t" &&
    expect_ok "plan" sweep plan "$tmp/resume.yaml" -o "$tmp/k" && pass "three identical plans of $N runs"
expect_done "uninterrupted" sweep run "$tmp/ref" --local -j 2 && pass "uninterrupted sweep: $(cat "$tmp/out")"

for case in "t TERM engine" "k KILL group"; do
    set -- $case
    dir=$tmp/$1
    left=$(kill_half_way "$dir" "$2" "$3")
    k=$(results "$dir")
    ls -a "$dir/results" >"$tmp/listing"
    snapshot "$dir" >"$tmp/before"
    stale=$(ls -a "$dir/results" | grep -c '^\.tmp-' || true)
    if [ "$k" -gt 0 ] && [ "$k" -lt "$N" ] && [ "$left" = 0 ]; then
        pass "SIG$2 to the $3 half-way: $k of $N finished, no run left running, $stale half-written temporaries"
    else
        fail "SIG$2 to the $3: $k of $N finished, $left runs left running (expected 0 < k < $N, none running)" "$(cat "$tmp/engine.err")"
    fi
    if expect_done "resume after SIG$2" sweep run "$dir" --local -j 2; then
        ran=$(grep -o "running [0-9]*" "$tmp/err" | head -1 | cut -d' ' -f2)
        snapshot "$dir" >"$tmp/after"
        kept=$(join "$tmp/before" "$tmp/after" | awk '$2 == $4 && $3 == $5' | wc -l)
        [ "$(results "$dir")" = "$N" ] && [ "$ran" = $((N - k)) ] && [ "$kept" = "$k" ] &&
            [ "$(ls -a "$dir/results" | grep -c '^\.tmp-' || true)" = 0 ] &&
            pass "resumed: ran $ran = $N - $k, the $k earlier results untouched, all $N present, temporaries cleared" ||
            fail "resume after SIG$2: $(results "$dir") results, ran $ran (expected $((N - k))), kept $kept of $k" "$(cat "$tmp/err")"
    fi
    check_py "SIG$2: results equal the uninterrupted sweep's" '
import json, sys
for i in range(40):
    a = json.load(open("%s/results/%d/metrics.json" % (sys.argv[1], i)))
    b = json.load(open("%s/results/%d/metrics.json" % (sys.argv[2], i)))
    assert a["rms_joint_error_rad"] == b["rms_joint_error_rad"] and a["peak_torque_nm"] == b["peak_torque_nm"], i
    assert json.load(open("%s/results/%d/result.json" % (sys.argv[1], i)))["verdict"] == json.load(open("%s/results/%d/result.json" % (sys.argv[2], i)))["verdict"]
print("40 runs: metrics and verdicts identical")' "$dir" "$tmp/ref"
done

finish
