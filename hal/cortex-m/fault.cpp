#include "fault.hpp"

#include <cstdint>

#include "console.hpp"
#include "semihosting.hpp"

namespace tauq::hal::cortex_m {

namespace {

volatile uint32_t& scs(uintptr_t address) {
    return *reinterpret_cast<volatile uint32_t*>(address);
}
constexpr uintptr_t kCfsr = 0xE000ED28u;  // configurable fault status
constexpr uintptr_t kHfsr = 0xE000ED2Cu;  // hard fault status

// Exception frame the core pushes on entry: r0-r3, r12, lr, pc, xpsr.
constexpr unsigned kFramePc = 6;

const char* exception_name(uint32_t number) {
    switch (number) {
        case 2: return "NMI";
        case 3: return "HardFault";
        case 4: return "MemManage";
        case 5: return "BusFault";
        case 6: return "UsageFault";
        case 11: return "SVCall";
        case 12: return "DebugMonitor";
        case 14: return "PendSV";
        default: return number >= 16 ? "unexpected IRQ" : "unexpected exception";
    }
}

void put_hex(uint32_t value) {
    console::puts("0x");
    for (int shift = 28; shift >= 0; shift -= 4) {
        console::putc(static_cast<uint8_t>("0123456789abcdef"[(value >> shift) & 0xFu]));
    }
}

void put_dec(uint32_t value) {
    char digits[10];
    unsigned n = 0;
    do {
        digits[n++] = static_cast<char>('0' + value % 10u);
        value /= 10u;
    } while (value != 0);
    while (n > 0) {
        console::putc(static_cast<uint8_t>(digits[--n]));
    }
}

}  // namespace

void fail(const char* why) {
    console::enable();  // the fault may precede hal::init()
    console::puts("\n*** ");
    console::puts(why);
    console::puts("\n");
    semihosting::exit(kFaultExitStatus);
}

}  // namespace tauq::hal::cortex_m

// Called by Default_Handler with the stacked exception frame.
extern "C" [[noreturn]] void tauq_cortex_m_report_exception(const uint32_t* frame) {
    using namespace tauq::hal::cortex_m;
    uint32_t ipsr;
    asm volatile("mrs %0, ipsr" : "=r"(ipsr));
    const uint32_t number = ipsr & 0x1FFu;

    console::enable();
    console::puts("\n*** ");
    console::puts(exception_name(number));
    console::puts(" (exception ");
    put_dec(number);
    console::puts(") pc=");
    put_hex(frame[kFramePc]);
    console::puts(" cfsr=");
    put_hex(scs(kCfsr));
    console::puts(" hfsr=");
    put_hex(scs(kHfsr));
    console::puts("\n");
    semihosting::exit(kFaultExitStatus);
}

// Naked so no prologue moves the stack before we find the frame: bit 2 of
// EXC_RETURN in lr says whether it was pushed on MSP or PSP.
extern "C" __attribute__((naked)) void Default_Handler() {
    asm volatile(
        "tst lr, #4\n"
        "ite eq\n"
        "mrseq r0, msp\n"
        "mrsne r0, psp\n"
        "b tauq_cortex_m_report_exception\n");
}
