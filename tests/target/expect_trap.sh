#!/usr/bin/env bash
# Runs an image that must fault: passes only if QEMU exits with status 3 and
# the fault report reached UART0.
set -uo pipefail
out=$(tests/target/run_qemu.sh "$1" 30)
rc=$?
echo "$out"
[ "$rc" -eq 3 ] && grep -q 'Fault' <<<"$out" && exit 0
echo "expected fault exit 3 with a fault report, got exit $rc" >&2
exit 1
