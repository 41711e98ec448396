// What a Cortex-M board does when something goes wrong: say so on its
// console UART (console.hpp) and end the QEMU run with a failure status, so a
// trap never hangs a test.
#pragma once

namespace tauq::hal::cortex_m {

// Exit status of any fault, unexpected interrupt or runtime failure.
constexpr int kFaultExitStatus = 3;

// Prints "*** <why>" on the console and exits with kFaultExitStatus.
[[noreturn]] void fail(const char* why);

}  // namespace tauq::hal::cortex_m

// Vector-table entry for every exception and IRQ without its own handler
// (faults, NMI, SVC, PendSV, all IRQs). Reports which one fired and where.
extern "C" void Default_Handler();
