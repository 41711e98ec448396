// UART0's receive interrupt as a wake-up source for the free-running loop's
// sleep (cortex-m/idle.hpp): the link stays polled (getc), the interrupt
// only ends a WFI.
#pragma once

namespace tauq::hal::mps2::uart0_wakeup {

// The RX interrupt on, in UART0 and the NVIC (AN385 IRQ 0).
void start();
// A byte is waiting in UART0.
bool pending();

}  // namespace tauq::hal::mps2::uart0_wakeup

// Vector-table entry (vector_table.cpp): UART0 RX, IRQ 0.
extern "C" void Uart0Rx_Handler();
