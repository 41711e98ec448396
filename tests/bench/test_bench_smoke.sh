#!/usr/bin/env bash
# make test's look at the benchmark binary (no timing asserted, ~1 s): one
# tiny case of each kind runs, its Google Benchmark JSON goes through
# host/tools/bench_report.py, and the bench.json it makes passes --validate
# with the tauq / KDL ratio present.
set -euo pipefail
BENCH=${BENCH:?path of build/bench/tauq_bench}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$BENCH" --benchmark_filter='^(rrr3\.pd\.fixed|iiwa14\.rnea\.(double|kdl)|rrr3\.app_tick\.computed_torque\.fixed|rrr3\.plant_tick\.substeps1|rrr3\.telemetry_frame)$' \
    --benchmark_min_time=0.001 --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
    --benchmark_out="$tmp/gbench.json" --benchmark_out_format=json > "$tmp/stdout.txt"
python3 host/tools/bench_report.py --gbench "$tmp/gbench.json" --out "$tmp/bench.json" > "$tmp/report.txt"
python3 host/tools/bench_report.py --validate "$tmp/bench.json"
python3 - "$tmp/bench.json" <<'PY'
import json, sys
figs = {f["name"]: f for f in json.load(open(sys.argv[1]))}
want = ["rrr3.pd.fixed", "iiwa14.rnea.double", "iiwa14.rnea.kdl", "rrr3.app_tick.computed_torque.fixed",
        "rrr3.plant_tick.substeps1", "rrr3.telemetry_frame"]
missing = [n for n in want if n not in figs]
assert not missing, f"figures missing: {missing}"
assert all(figs[n]["value"] > 0 for n in want), "a case took no time: optimised away?"
assert "ratio" in figs["iiwa14.rnea.double"] and "met" in figs["iiwa14.rnea.double"], "no KDL comparison"
print("bench smoke: " + ", ".join(f"{n} {figs[n]['value']:g} ns" for n in want))
PY
