#!/usr/bin/env bash
# Runs a firmware image on a QEMU board (mps2-an385 unless QEMU_MACHINE says
# otherwise, e.g. netduino2) and exits with its status.
#
#   run_qemu.sh ELF [TIMEOUT_SECONDS]    (default timeout: 30 s)
#
# The first UART's output (UART0; USART1 on netduino2) goes to stdout. The image ends the run through semihosting
# (SYS_EXIT_EXTENDED), whose status becomes ours. On timeout: exit 124.
# Environment: QEMU (default qemu-system-arm); QEMU_MACHINE (default
# mps2-an385); QEMU_EXTRA_ARGS, split on
# whitespace and appended (e.g. "-icount shift=4" for benchmarks).
set -euo pipefail

usage() {
    echo "usage: $0 ELF [TIMEOUT_SECONDS]" >&2
    exit 2
}

[[ $# -ge 1 && $# -le 2 ]] || usage
elf=$1
timeout_s=${2:-30}
qemu=${QEMU:-qemu-system-arm}
machine=${QEMU_MACHINE:-mps2-an385}

[[ -f $elf ]] || { echo "run_qemu.sh: no such image: $elf" >&2; exit 2; }
[[ $timeout_s =~ ^[1-9][0-9]*$ ]] || { echo "run_qemu.sh: bad timeout: $timeout_s" >&2; usage; }
command -v "$qemu" >/dev/null 2>&1 || {
    echo "run_qemu.sh: $qemu not found (install the qemu-system-arm package)" >&2
    exit 127
}
command -v timeout >/dev/null 2>&1 || { echo "run_qemu.sh: timeout(1) not found (coreutils)" >&2; exit 127; }

read -r -a extra <<<"${QEMU_EXTRA_ARGS:-}"

# -nographic -monitor none -serial stdio: UART0 is the only thing on stdio.
# </dev/null: nothing waits for input, and QEMU leaves the terminal alone.
start=$SECONDS
rc=0
timeout --kill-after=5 "$timeout_s" "$qemu" \
    -M "$machine" -nographic -monitor none -serial stdio \
    -semihosting-config enable=on,target=native \
    "${extra[@]}" -kernel "$elf" </dev/null || rc=$?

# 124 (TERM) or 137 (KILL) from timeout; the elapsed time tells them apart
# from an image that happened to exit with that status.
if [[ ( $rc -eq 124 || $rc -eq 137 ) && $((SECONDS - start)) -ge $timeout_s ]]; then
    echo "qemu: $elf timed out after $timeout_s s" >&2
    exit 124
fi
exit "$rc"
