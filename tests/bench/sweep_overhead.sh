#!/usr/bin/env bash
# The sweep engine's overhead and memory (issue 23's goals; `make sweep-overhead`, not in
# make test): RUNS iiwa14 runs of host/sweeps/iiwa14_os_circle_masses.yaml (seed 000's
# operational-space circle, 7 s, +-10 % masses, 0-2 kg payload) through
# `tauq sweep run --local -j J`, then
#   overhead = wall time of the whole sweep / (sum of single-run times / J)
# where a single-run time is one `tauq sweep run DIR --index I` process, spawn to reap
# (DIR/logs/engine-*.tsv), so the ratio is what the engine adds: scheduling gaps,
# polling, its own start. Goal <= 1.1. Memory: the peak RSS of every run (getrusage
# in the run, result.json) and of the engine itself (it prints its own at the end).
#   tests/bench/sweep_overhead.sh TAUQ OUT_DIR RUNS J
set -euo pipefail
tauq=$1 out=$2 runs=$3 jobs=$4
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
rm -rf "$out" && mkdir -p "$out"
sed -e "s|^base: ../scenarios/|base: $root/host/scenarios/|" -e "s|^samples: .*|samples: $runs|" \
    -e "s|^name: .*|name: iiwa14_overhead|" "$root/host/sweeps/iiwa14_os_circle_masses.yaml" >"$out/sweep.yaml"
"$tauq" sweep plan "$out/sweep.yaml" -o "$out/dir"
uptime | tee "$out/load-start.txt"
start=$(date +%s.%N)
"$tauq" sweep run "$out/dir" --local -j "$jobs" 2>"$out/progress.txt" || true
end=$(date +%s.%N)
uptime | tee "$out/load-end.txt"
/usr/bin/python3 - "$out" "$start" "$end" "$jobs" <<'PY'
import glob, json, os, sys
out, start, end, jobs = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
wall = end - start
child = []
for f in glob.glob(os.path.join(out, "dir", "logs", "engine-*.tsv")):
    for line in open(f).read().splitlines()[1:]:
        child.append(float(line.split("\t")[1]))
results = [json.load(open(p)) for p in glob.glob(os.path.join(out, "dir", "results", "*", "result.json"))]
rss = [r["max_rss_kb"] for r in results]
sil = sum(r["sil_wall_s"] for r in results)
engine_rss = int([l for l in open(os.path.join(out, "progress.txt")) if "engine peak RSS" in l][-1].split()[-2])
s = {"runs": len(results), "jobs": jobs, "wall_s": wall, "sum_single_run_s": sum(child),
     "sum_sil_loop_s": sil, "overhead": wall / (sum(child) / jobs),
     "max_run_rss_kb": max(rss), "min_run_rss_kb": min(rss), "engine_rss_kb": engine_rss,
     "passed": sum(r["verdict"] == "pass" for r in results)}
json.dump(s, open(os.path.join(out, "overhead.json"), "w"), indent=2)
print("%d runs, -j %d: wall %.1f s; sum of single-run times %.1f s (SIL loops %.1f s); "
      "overhead = wall / (sum / %d) = %.3f (goal <= 1.1); peak RSS per run %d..%d KiB, engine %d KiB"
      % (s["runs"], jobs, wall, sum(child), sil, jobs, s["overhead"], s["min_run_rss_kb"], s["max_run_rss_kb"], engine_rss))
PY
