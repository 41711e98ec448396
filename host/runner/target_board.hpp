// The boards a control image is built for (hal/<board>/, build/target/<board>/):
// what the host needs to run one under PIL -- its QEMU machine and the rate
// of the timer that times the image's ticks (ACTUATOR.tick_cost counts it).
#pragma once

#include <cstdint>
#include <string>

namespace tauq::runner {

struct TargetBoard {
    const char* name;      // build/target/<name>/<robot>/tauq-fw.elf
    const char* machine;   // qemu-system-arm -M
    uint32_t tick_timer_hz;  // counts per second of the timer tick_cost counts
    // The image sends one 0x00 when its UART receives, and the host must wait
    // for it: QEMU's netduino2 USART drops bytes that arrive before that.
    bool announces_ready;
};

// The board called `name`, or null.
const TargetBoard* find_target_board(const std::string& name);
// "mps2-an385, netduino2": for messages and help.
std::string target_board_names();

}  // namespace tauq::runner
