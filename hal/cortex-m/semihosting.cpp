#include "semihosting.hpp"

namespace tauq::hal::cortex_m::semihosting {

uint32_t call(uint32_t op, const void* arg) {
    register uint32_t r0 asm("r0") = op;
    register const void* r1 asm("r1") = arg;
    // "memory": the host reads the argument block and may write buffers.
    asm volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

void write0(const char* text) { call(kSysWrite0, text); }

void exit(int status) {
    // A host exit code is 8 bits; 256 would read as success, so anything out
    // of range becomes 255.
    const uint32_t code = (status >= 0 && status <= 255) ? uint32_t(status) : 255u;
    // SYS_EXIT_EXTENDED, unlike SYS_EXIT on A32/T32, carries the status.
    const uint32_t block[2] = {kAdpStoppedApplicationExit, code};
    call(kSysExitExtended, block);
    // Only reached if the host ignored the request.
    for (;;) {
        asm volatile("wfi");
    }
}

}  // namespace tauq::hal::cortex_m::semihosting
