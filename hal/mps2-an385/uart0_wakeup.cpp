#include "uart0_wakeup.hpp"

#include "cortex-m/nvic.hpp"
#include "uart_cmsdk.hpp"

namespace tauq::hal::mps2::uart0_wakeup {

void start() {
    kUart0.enable_rx_interrupt();
    cortex_m::nvic::enable_irq(kUart0RxIrq);
}

bool pending() { return kUart0.rx_ready(); }

}  // namespace tauq::hal::mps2::uart0_wakeup

// The byte stays in the UART for the main loop's getc: only the interrupt is cleared.
extern "C" void Uart0Rx_Handler() { tauq::hal::mps2::kUart0.clear_rx_interrupt(); }
