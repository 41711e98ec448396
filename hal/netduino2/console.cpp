// The fault path's console on the netduino2: USART1, the link's USART.
#include "cortex-m/console.hpp"

#include "usart.hpp"

namespace tauq::hal::cortex_m::console {

void enable() { netduino2::kUsart1.enable(netduino2::kUsart1Brr); }
void putc(uint8_t byte) { netduino2::kUsart1.putc(byte); }
void puts(const char* text) { netduino2::kUsart1.puts(text); }

}  // namespace tauq::hal::cortex_m::console
