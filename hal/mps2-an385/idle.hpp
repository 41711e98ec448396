// Sleeping between passes of the main loop: WFI until the next interrupt
// (SysTick, or a byte on UART0 once its RX interrupt is on), so the core does
// not spin on the UART. Under QEMU without -icount (HIL) a spinning guest
// takes a host CPU from QEMU's own I/O thread, which hands the UART its bytes
// one at a time. Only the free-running loop sleeps: under -icount (PIL) a
// sleeping core lets virtual time run at the host's pace (the watchdog would
// see a slow host), while a spinning one advances it by instructions.
#pragma once

#include <cstdint>

namespace tauq::hal::mps2::idle {

// UART0's RX interrupt on (AN385 IRQ 0): a received byte wakes the core.
void start();
// Sleeps until an interrupt, unless a byte is waiting or SysTick has counted
// past seen_ticks (both checked with interrupts masked, so none is missed).
void wait(uint32_t seen_ticks);

}  // namespace tauq::hal::mps2::idle

// Vector-table entry (startup.cpp): UART0 RX, IRQ 0.
extern "C" void Uart0Rx_Handler();
