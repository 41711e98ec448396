#!/usr/bin/env bash
# Runs an image that must fault: passes only if QEMU exits with status 3 and
# its report is in the output: a "Fault" line, or each PATTERN given (fixed
# strings).
#   expect_trap.sh ELF [PATTERN...]
set -uo pipefail
elf=$1
shift
# semihosting output is on stderr; tr: the netduino2 image announces its USART with a 0x00
out=$(tests/target/run_qemu.sh "$elf" 30 2>&1 | tr -d '\000')
rc=$?
echo "$out"
ok=1
[ "$rc" -eq 3 ] || ok=0
[ $# -gt 0 ] || grep -q 'Fault' <<<"$out" || ok=0
for p in "$@"; do
    grep -qF -- "$p" <<<"$out" || { echo "missing in the output: $p" >&2; ok=0; }
done
[ $ok -eq 1 ] && exit 0
echo "expected fault exit 3 with a fault report, got exit $rc" >&2
exit 1
