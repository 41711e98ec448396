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

run suite "$root/host/scenarios" -o "$tmp/fixed" --scalar fixed
summary=$(tail -1 "$tmp/out")
if [ "$rc" -eq 0 ]; then
    pass "suite in fixed point: $summary"
else
    fail "suite in fixed point: exit $rc: $summary" "$(sed -n '/^## Failures/,$p' "$tmp/fixed/summary.md" | head -40; tail -5 "$tmp/err")"
fi

if [ -f "$tmp/fixed/rrr3_js_full/metrics.json" ]; then
    set +e
    "$py" "$here/seed_claims.py" "$tmp/fixed" --tauq "$tauq" >"$tmp/claims" 2>&1
    rc=$?
    set -e
    if [ "$rc" -eq 0 ]; then
        pass "seed claims: $(tail -1 "$tmp/claims")"
    else
        fail "seed claims: exit $rc" "$(grep -v '^PASS' "$tmp/claims")"
    fi
fi

run suite "$root/host/scenarios" -o "$tmp/double" --scalar double
if [ -d "$tmp/double/rrr3_js_full" ]; then
    set +e
    "$py" "$here/compare_scalars.py" "$tmp/fixed" "$tmp/double" >"$tmp/cmp" 2>&1
    rc=$?
    set -e
    if [ "$rc" -eq 0 ]; then
        pass "fixed vs double: $(tail -1 "$tmp/cmp")"
    else
        fail "fixed vs double: exit $rc" "$(grep -v '^PASS\|^skip' "$tmp/cmp")"
    fi
else
    fail "suite in double did not run: exit $rc" "$(tail -5 "$tmp/err")"
fi

finish
