// The fault path's console on the MPS2 AN385: UART0, the link's UART.
#include "cortex-m/console.hpp"

#include "uart_cmsdk.hpp"

namespace tauq::hal::cortex_m::console {

void enable() { mps2::kUart0.enable(mps2::kUart0BaudDiv); }
void putc(uint8_t byte) { mps2::kUart0.putc(byte); }
void puts(const char* text) { mps2::kUart0.puts(text); }

}  // namespace tauq::hal::cortex_m::console
