// ARM semihosting: requests to the debugger/emulator via `bkpt 0xAB`.
// QEMU must run with `-semihosting-config enable=on,target=native`; without
// it the breakpoint faults instead.
#pragma once

#include <cstdint>

namespace tauq::hal::cortex_m::semihosting {

// Operation numbers (ARM semihosting spec v2).
constexpr uint32_t kSysWrite0 = 0x04;
constexpr uint32_t kSysExitExtended = 0x20;
// Reason code meaning "the application exited"; its subcode is the status.
constexpr uint32_t kAdpStoppedApplicationExit = 0x20026;

// Raw call: op in r0, argument block pointer in r1; returns r0.
uint32_t call(uint32_t op, const void* arg);

// Writes a NUL-terminated string to the host's stdout (debug only).
void write0(const char* text);

// Ends the emulation; the host process exits with `status`.
[[noreturn]] void exit(int status);

}  // namespace tauq::hal::cortex_m::semihosting
