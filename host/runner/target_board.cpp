#include "host/runner/target_board.hpp"

namespace tauq::runner {

namespace {

// The timers: the MPS2's CMSDK APB Timer0 at 25 MHz (hal/mps2-an385/clock.hpp);
// the netduino2's SysTick at its 120 MHz core clock (hal/netduino2/clock.hpp).
constexpr TargetBoard kBoards[] = {
    {"mps2-an385", "mps2-an385", 25'000'000u, false},
    {"netduino2", "netduino2", 120'000'000u, true},
};

}  // namespace

const TargetBoard* find_target_board(const std::string& name) {
    for (const TargetBoard& b : kBoards)
        if (name == b.name) return &b;
    return nullptr;
}

std::string target_board_names() {
    std::string names;
    for (const TargetBoard& b : kBoards) names += (names.empty() ? "" : ", ") + std::string(b.name);
    return names;
}

}  // namespace tauq::runner
