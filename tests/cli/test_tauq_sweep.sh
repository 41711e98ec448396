#!/usr/bin/env bash
# Tests of `tauq sweep` (host/cli/sweep_command.cpp, host/sweep/; docs/sweeps.md) on a
# tiny sweep of short rrr3 runs (0.2 s each): deterministic planning (same file and
# seed, the same bytes; another seed, other draws), values drawn inside their
# ranges, each bad sweep file exits 2 with FILE:LINE and writes nothing, one index
# from --index / $SLURM_ARRAY_TASK_ID / $PARALLEL_SEQ (GNU Parallel's {#}), a
# finished index is not rerun, the local pool, GNU Parallel for real (joblog,
# resume), the Slurm script, and the report's pass rate and Wilson interval
# against an independent computation.
#   TAUQ=/path/to/tauq tests/cli/test_tauq_sweep.sh
set -euo pipefail

NAME=test_tauq_sweep
. "$(dirname "${BASH_SOURCE[0]}")/cli_lib.sh"

cp "$root/tests/cli/sweep_short_rrr3.yaml" "$tmp/base.yaml"
cat >"$tmp/tiny.yaml" <<'YAML'
name: tiny
base: base.yaml
seed: 7
samples: 3
set:
  plant.perturb.mass_scale: [1, 1, 1]
parameters:
  - path: controller.kd
    values: [60, 400]
  - path: plant.perturb.mass_scale[*]
    uniform: [0.8, 1.2]
  - path: plant.payload_kg
    log_uniform: [0.01, 1]
expect:
  rms_joint_error_rad: {max: 0.028}
  peak_torque_nm: {max: 1000}
YAML

# --- plan: deterministic, 2 grid points x 3 samples
if expect_ok "plan" sweep plan "$tmp/tiny.yaml" -o "$tmp/a"; then pass "plan: $(cat "$tmp/out")"; fi
expect_ok "plan again" sweep plan "$tmp/tiny.yaml" -o "$tmp/b" && true
if diff -r "$tmp/a" "$tmp/b" >/dev/null; then pass "same file and seed: identical plans"; else fail "two plans differ"; fi
expect_ok "plan into the same directory" sweep plan "$tmp/tiny.yaml" -o "$tmp/a" &&
    grep -q "already planned" "$tmp/out" && pass "re-planning into the same directory changes nothing"
sed 's/seed: 7/seed: 8/' "$tmp/tiny.yaml" >"$tmp/tiny8.yaml"
expect_ok "plan seed 8" sweep plan "$tmp/tiny8.yaml" -o "$tmp/c" && true
check_py "manifest: 6 runs, grid slowest, common random numbers, ranges; seed 8 draws others" '
import json, sys
a = json.load(open(sys.argv[1] + "/a/manifest.json")); c = json.load(open(sys.argv[1] + "/c/manifest.json"))
assert a["runs"] == 6 and a["grid_points"] == 2 and a["samples"] == 3, a
cols = a["columns"]
assert cols == ["controller.kd", "plant.perturb.mass_scale[0]", "plant.perturb.mass_scale[1]",
                "plant.perturb.mass_scale[2]", "plant.payload_kg"], cols
v = a["values"]
assert [r[0] for r in v] == [60, 60, 60, 400, 400, 400]
for s in range(3):
    assert v[s][1:] == v[3 + s][1:], "sample %d differs between grid points" % s
for r in v:
    assert all(0.8 <= x <= 1.2 for x in r[1:4]) and 0.01 <= r[4] <= 1, r
assert len({tuple(r[1:]) for r in v}) == 3
assert [r[1:] for r in c["values"]] != [r[1:] for r in v]
print("kd grid %s; masses %s" % ([r[0] for r in v], [round(x, 4) for x in v[0][1:4]]))' "$tmp"
grep -q "kd: 400" "$tmp/a/runs/4.yaml" && grep -q "peak_torque_nm" "$tmp/a/runs/4.yaml" &&
    ! grep -q "peak_torque_nm" "$tmp/base.yaml" &&
    pass "run file: the grid value, the sweep's expect: replaces the scenario's" || fail "runs/4.yaml" "$(cat "$tmp/a/runs/4.yaml")"
expect_ok "a run file is a scenario" scenario check "$tmp/a/runs/5.yaml" && pass "tauq scenario check runs/5.yaml"

# --- bad sweep files: FILE:LINE, exit 2, nothing written
bad() {  # NAME PATTERN SED-EXPRESSION
    sed "$3" "$tmp/tiny.yaml" >"$tmp/bad.yaml"
    expect_error "$1" "$2" sweep plan "$tmp/bad.yaml" -o "$tmp/bad_out"
    [ ! -e "$tmp/bad_out" ] || { fail "$1: wrote $tmp/bad_out"; rm -rf "$tmp/bad_out"; }
    ls -a "$tmp" | grep -q '^\.bad_out' && fail "$1: left a temporary directory" || true
}
bad "unknown distribution" "bad.yaml:11:5: field .parameters\[1\].gaussian.: unknown field for a sweep parameter" 's/    uniform: \[0.8, 1.2\]/    gaussian: [1, 0.1]/'
bad "empty range" "bad.yaml:11:14: .*low < high" 's/uniform: \[0.8, 1.2\]/uniform: [1.2, 0.8]/'
bad "log-uniform through 0" "bad.yaml:13:18: .*above 0" 's/log_uniform: \[0.01, 1\]/log_uniform: [0, 1]/'
bad "no such field in the scenario" "bad.yaml:10:.*parameter 'plant.perturb.mass_scale\[5\]'.*3 entries; index 5" 's/mass_scale\[\*\]/mass_scale[5]/'
bad "an invalid run" "bad.yaml:8:.*run 0 .*kd = \"?-1\"?.*not a valid scenario.*runs/0.yaml:[0-9]+:[0-9]+: field 'controller.kd'" 's/values: \[60, 400\]/values: [-1, 400]/'
bad "unknown field" "bad.yaml:3:1: field 'sede': unknown field" 's/^seed:/sede:/'
bad "bad path" "bad.yaml:10:11: .*not a scenario field path" 's/mass_scale\[\*\]/mass_scale[x]/'
bad "missing base" "bad.yaml:2:7: field 'base': no scenario file" 's/base: base.yaml/base: nosuch.yaml/'
bad "samples without randomness" "bad.yaml:4:10: .*samples > 1 needs a random parameter" '/uniform\|log_uniform\|mass_scale\[\*\]\|payload_kg$/d'
expect_error "plan into another plan" "holds another plan" sweep plan "$tmp/tiny8.yaml" -o "$tmp/a"

# --- one index: --index, $SLURM_ARRAY_TASK_ID, $PARALLEL_SEQ - 1; not rerun
expect_ok "run --index 0" sweep run "$tmp/a" --index 0 && [ -s "$tmp/a/results/0/result.json" ] &&
    [ -s "$tmp/a/results/0/metrics.json" ] && [ ! -e "$tmp/a/results/0/log.csv" ] && pass "run --index 0: $(head -1 "$tmp/out")"
before=$(stat -c %Y.%i "$tmp/a/results/0/result.json")
expect_ok "run --index 0 again" sweep run "$tmp/a" --index 0 && grep -q "already finished" "$tmp/out" &&
    [ "$(stat -c %Y.%i "$tmp/a/results/0/result.json")" = "$before" ] && pass "a finished index is not rerun: $(cat "$tmp/out")"
run() {  # cli_lib's, with $run_env in the environment
    set +e
    (cd "$tmp" && env $run_env "$tauq" "$@") >"$tmp/out" 2>"$tmp/err"
    rc=$?
    set -e
}
run_env=SLURM_ARRAY_TASK_ID=1
expect_ok "SLURM_ARRAY_TASK_ID=1" sweep run "$tmp/a" && [ -s "$tmp/a/results/1/result.json" ] &&
    pass "\$SLURM_ARRAY_TASK_ID=1 ran index 1"
run_env=PARALLEL_SEQ=3
expect_ok "PARALLEL_SEQ=3" sweep run "$tmp/a" && [ -s "$tmp/a/results/2/result.json" ] &&
    pass "\$PARALLEL_SEQ=3 (GNU Parallel's {#}) ran index 2"
run_env=SLURM_ARRAY_TASK_ID=6
expect_error "index out of range" "SLURM_ARRAY_TASK_ID: run 6 is not in the sweep \(0..5\)" sweep run "$tmp/a"
run_env=
expect_error "no index" "no run index" sweep run "$tmp/a"

# --- the local pool: the rest
if expect_done "run --local -j 2" sweep run "$tmp/a" --local -j 2; then
    [ "$(ls "$tmp/a/results" | grep -c '^[0-9]')" = 6 ] && grep -q "3 finished before; running 3," "$tmp/err" &&
        pass "--local ran the 3 unfinished runs: $(cat "$tmp/out")" || fail "--local" "$(cat "$tmp/err" "$tmp/out")"
fi

# --- GNU Parallel for real, on the second plan; then again (all finished: nothing rerun)
if expect_done "parallel" sweep parallel "$tmp/b" -j 2 -- --line-buffer; then
    n=$(tail -n +2 "$tmp/b/parallel.joblog" | awk -F'\t' '$7 == 0' | wc -l)
    [ "$n" = 6 ] && [ "$(ls "$tmp/b/results" | grep -c '^[0-9]')" = 6 ] &&
        pass "GNU Parallel: 6 tasks exit 0 in the joblog, 6 results" || fail "parallel" "$(cat "$tmp/b/parallel.joblog")"
fi
expect_done "parallel again" sweep parallel "$tmp/b" -j 2 && [ "$(tail -n +2 "$tmp/b/parallel.joblog" | wc -l)" = 6 ] &&
    pass "parallel again: --resume-failed reran nothing"
# GNU Parallel's own {#} (1-based, as $PARALLEL_SEQ) picks the index when none is given.
set +e
(cd "$tmp" && parallel -j 2 -N0 "$tauq" sweep run "$tmp/c" ::: $(seq 6)) >"$tmp/out" 2>"$tmp/err"
prc=$?
set -e
[ "$prc" = 0 ] && [ "$(ls "$tmp/c/results" | grep -c '^[0-9]')" = 6 ] && [ "$(grep -c '^run [0-5]: ' "$tmp/out")" = 6 ] &&
    pass "parallel -N0 ... sweep run DIR ::: 1..6: {#} ran indices 0..5" || fail "parallel with {#}" "$(cat "$tmp/out" "$tmp/err")"
check_py "parallel and local give the same metrics" '
import json, sys
for i in range(6):
    a = json.load(open(sys.argv[1] + "/a/results/%d/metrics.json" % i)); b = json.load(open(sys.argv[1] + "/b/results/%d/metrics.json" % i))
    for k in ("rms_joint_error_rad", "max_joint_error_rad", "peak_torque_nm"):
        assert a[k] == b[k], (i, k)
print("6 runs: identical metrics from --local and GNU Parallel")' "$tmp"

# --- Slurm script (the daemons: tests/cli/test_tauq_sweep_slurm.sh)
expect_error "slurm with every run finished" "every run is finished; nothing to submit" sweep slurm "$tmp/a"
rm -rf "$tmp/a/results/3" "$tmp/a/results/4"
if expect_ok "slurm script (2 unfinished)" sweep slurm "$tmp/a" --max-running 2 --partition debug; then
    s="$tmp/a/sweep.sbatch"
    grep -qx "#SBATCH --array=3-4%2" "$s" && grep -qx "#SBATCH --partition=debug" "$s" &&
        grep -q "^#SBATCH --output=.*/slurm/%A_%a.out$" "$s" && grep -q "^exec .*tauq sweep run .*" "$s" && [ -x "$s" ] &&
        pass "sweep.sbatch: --array=3-4%2 for the unfinished runs, output per task" || fail "sweep.sbatch" "$(cat "$s")"
fi
expect_done "local again" sweep run "$tmp/a" --local -j 2 && true

# --- report
if expect_ok "report" sweep report "$tmp/a"; then pass "report: $(cat "$tmp/out")"; fi
check_py "summary.json: counts, Wilson interval, worst runs, figures" '
import json, math, os, sys
d = sys.argv[1] + "/a"
s = json.load(open(d + "/report/summary.json"))
verdicts = [json.load(open(d + "/results/%d/result.json" % i))["verdict"] for i in range(6)]
k = verdicts.count("pass")
assert s["finished"] == 6 and s["pass"] == k and s["fail"] == verdicts.count("fail"), (s, verdicts)
z = 1.959963984540054; n = 6.0; p = k / n
lo = (p + z*z/(2*n) - z*math.sqrt(p*(1-p)/n + z*z/(4*n*n))) / (1 + z*z/n)
hi = (p + z*z/(2*n) + z*math.sqrt(p*(1-p)/n + z*z/(4*n*n))) / (1 + z*z/n)
assert abs(s["pass_rate_wilson95"][0] - max(0, lo)) < 1e-12 and abs(s["pass_rate_wilson95"][1] - min(1, hi)) < 1e-12
assert [g["label"] for g in s["groups"]] == ["controller.kd = 60", "controller.kd = 400"], s["groups"]
assert k == 2, verdicts  # runs 3 and 5 (the tiny sweep is deterministic)
assert s["worst_by"] == "rms_joint_error_rad" and os.path.isfile(s["worst"][0]["run_file"])
w = [x["rms_joint_error_rad"] for x in s["worst"] if x["verdict"] != "error"]
assert w == sorted(w, reverse=True)
figs = sorted(os.listdir(d + "/report/figures"))
assert "rms_joint_error_rad.png" in figs, figs
html = open(d + "/report/index.html").read()
assert "figures/rms_joint_error_rad.png" in html and "95 % Wilson" in html
print("%d of 6 pass, Wilson [%.3f, %.3f]; figures %s" % (k, s["pass_rate_wilson95"][0], s["pass_rate_wilson95"][1], figs))' "$tmp"

finish
