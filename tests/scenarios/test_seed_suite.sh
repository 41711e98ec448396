#!/usr/bin/env bash
# The seed experiments, end to end (issue 7): the whole host/scenarios suite
# runs in SIL with the real firmware on the ODE plant, in fixed point (every
# expect: bound must hold), the seeds' claims are checked against its
# metrics (tests/scenarios/seed_claims.py), and the suite again in double
# must give the same metrics within the tolerances of compare_scalars.py.
set -euo pipefail
NAME=test_seed_suite
source "$(dirname "$0")/../cli/cli_lib.sh"
here=$root/tests/scenarios

check_suite "suite in fixed point" "$root/host/scenarios" "$tmp/fixed" --scalar fixed
if [ -f "$tmp/fixed/rrr3_js_full/metrics.json" ]; then
    check_cmd "seed claims" "$py" "$here/seed_claims.py" "$tmp/fixed" --tauq "$tauq"
fi

run suite "$root/host/scenarios" -o "$tmp/double" --scalar double
if [ -d "$tmp/double/rrr3_js_full" ]; then
    check_cmd "fixed vs double" "$py" "$here/compare_scalars.py" "$tmp/fixed" "$tmp/double"
else
    fail "suite in double did not run: exit $rc" "$(tail -5 "$tmp/err")"
fi

finish
