#include "stack_paint.hpp"

extern "C" uint32_t _estack;

namespace tauq::hal::cortex_m::stack_paint {

namespace {
constexpr uint32_t kPattern = 0xC0DEFACEu;
uint32_t* top() { return &_estack; }
uint32_t* bottom() { return top() - kSpanBytes / 4; }
}  // namespace

void paint() {
    uint32_t here = 0;
    // Leave the caller's frame (and this one) alone.
    uint32_t* const stop = reinterpret_cast<uint32_t*>(reinterpret_cast<uintptr_t>(&here) - 256u);
    for (volatile uint32_t* p = bottom(); p < stop; ++p) *p = kPattern;
}

uint32_t high_water_bytes() {
    const volatile uint32_t* p = bottom();
    while (p < top() && *p == kPattern) ++p;
    return static_cast<uint32_t>(reinterpret_cast<uintptr_t>(top()) - reinterpret_cast<uintptr_t>(p));
}

}  // namespace tauq::hal::cortex_m::stack_paint
