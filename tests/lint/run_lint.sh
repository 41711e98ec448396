#!/usr/bin/env bash
# Static analysis of the firmware (firmware/, hal/): cppcheck with
# tests/lint/cppcheck-suppressions.txt, then clang-tidy with the repository's
# .clang-tidy on every firmware and HAL translation unit, plus
# tests/lint/firmware_headers.cpp (the header-only code, templates
# instantiated). The Cortex-M3 board code is analysed for its own target.
# Zero findings passes; any finding prints file:line and fails.
#   tests/lint/run_lint.sh GEN_DIR      (GEN_DIR: build/gen, the generated headers)
set -uo pipefail
gen=${1:-build/gen}
cd "$(dirname "$0")/../.."
status=0
fw_rules="-fno-exceptions -fno-rtti -DEIGEN_NO_MALLOC -DEIGEN_DONT_VECTORIZE"
includes="-Ifirmware -Ihal/include -Ihal -I. -I$gen -isystem /usr/include/eigen3"

echo "== cppcheck $(cppcheck --version | cut -d' ' -f2): firmware/ hal/"
if ! cppcheck --std=c++17 --language=c++ --enable=warning,style,performance,portability --inline-suppr \
    --error-exitcode=1 -q --suppressions-list=tests/lint/cppcheck-suppressions.txt \
    --template='{file}:{line}: {severity}({id}): {message}' \
    -Ifirmware -Ihal/include -Ihal -I"$gen" -DEIGEN_NO_MALLOC -DEIGEN_DONT_VECTORIZE -DTAUQ_ROBOT=rrr3 \
    '-DTAUQ_BOARD_HEADER="app/boards/mps2_an385.hpp"' firmware hal tests/lint/firmware_headers.cpp; then
    status=1
fi

# control_main.cpp is the image's main, built once per robot and board: analysed for the target, for rrr3, on each board.
host_units=(tests/lint/firmware_headers.cpp $(ls firmware/*/*.cpp | grep -v '/control_main\.cpp$') hal/sil/*.cpp hal/mock/*.cpp)
arm_units=(hal/cortex-m/*.cpp hal/mps2-an385/*.cpp hal/netduino2/*.cpp)
arm_inc=/usr/lib/arm-none-eabi/include
arm_ver=$(arm-none-eabi-gcc -dumpversion)
arm_flags="--target=arm-none-eabi -mcpu=cortex-m3 -mthumb -nostdinc++ -isystem $arm_inc/c++/$arm_ver \
-isystem $arm_inc/c++/$arm_ver/arm-none-eabi/thumb/v7-m/nofp -isystem $arm_inc -DTAUQ_TARGET -DEIGEN_MAX_STATIC_ALIGN_BYTES=0"
echo "== clang-tidy $(clang-tidy --version | grep -o 'version [0-9.]*' | cut -d' ' -f2): ${#host_units[@]} host units, ${#arm_units[@]} Cortex-M3 units"
tidy() {  # unit, extra flags...
    local unit=$1
    shift
    local out
    out=$(clang-tidy --quiet "$unit" -- -std=c++17 $includes $fw_rules -Itests "$@" 2>&1)
    local rc=$?
    out=$(grep -v 'warnings generated\.$' <<<"$out")
    if [ "$rc" -ne 0 ] || grep -q 'warning:\|error:' <<<"$out"; then
        echo "-- $unit"
        echo "$out"
        return 1
    fi
}
for u in "${host_units[@]}"; do tidy "$u" || status=1; done
for u in "${arm_units[@]}"; do tidy "$u" $arm_flags || status=1; done
for board in mps2_an385 netduino2; do
    tidy firmware/app/control_main.cpp $arm_flags -DTAUQ_ROBOT=rrr3 "-DTAUQ_BOARD_HEADER=\"app/boards/$board.hpp\"" || status=1
done

if [ "$status" -eq 0 ]; then echo "lint: 0 findings"; else echo "lint: findings above"; fi
exit "$status"
