// Driver for an STM32F2 USART (RM0033, section 25) in the role of the
// board's link: transmit polled, receive by the RXNE interrupt into a ring
// buffer.
//
// Why an interrupt for receive: the USART holds one received byte. At
// 921600 baud the next one arrives 11 us later, and a control tick takes
// longer than that, so a polled receiver on a real board loses bytes while
// the firmware ticks (and, free-running, SENSOR frames arrive during ticks).
// The interrupt empties the data register within a byte time and the main
// loop drains the ring at its leisure. (QEMU's model never overruns: it
// holds the sender back until the byte is read.) Transmit stays polled: the
// firmware sends its answer after the tick, with nothing else to do.
#pragma once

#include <cstddef>
#include <cstdint>

#include "rx_ring.hpp"

namespace tauq::hal::netduino2 {

class Usart {
public:
    // base: the register block; irq: its NVIC interrupt number.
    constexpr Usart(uintptr_t base, unsigned irq) : base_(base), irq_(irq) {}
    constexpr unsigned irq() const { return irq_; }

    // 8N1 at PCLK / brr, transmitter and receiver on. Idempotent (a fault
    // handler may call it again); enable_rx_interrupt() is separate so a
    // fault report never turns interrupts on.
    void enable(uint32_t brr) const;
    // RXNE interrupt on (in the USART and the NVIC): received bytes go to the ring.
    void enable_rx_interrupt() const;
    // Blocks until the transmit data register is empty, then writes.
    void putc(uint8_t byte) const;
    void puts(const char* text) const;

    // The interrupt handler's work: moves the received byte into the ring
    // (dropped and counted when the ring is full).
    void on_interrupt(RxRing& ring) const;

private:
    static constexpr uintptr_t kSr = 0x00;   // status: RXNE bit 5, TXE bit 7, ORE bit 3
    static constexpr uintptr_t kDr = 0x04;   // data
    static constexpr uintptr_t kBrr = 0x08;  // baud rate divisor
    static constexpr uintptr_t kCr1 = 0x0C;  // UE bit 13, RXNEIE bit 5, TE bit 3, RE bit 2

    volatile uint32_t& reg(uintptr_t offset) const {
        return *reinterpret_cast<volatile uint32_t*>(base_ + offset);
    }

    uintptr_t base_;
    unsigned irq_;
};

// USART1 (0x40011000, IRQ 37) is the link and the console: QEMU connects it
// to the first -serial backend; on the chip it is PA9 (TX) and PA10 (RX).
inline constexpr Usart kUsart1{0x40011000u, 37u};
// 115200 baud from the 60 MHz APB2 clock: 60e6 / 115200 = 520.83, mantissa
// 32, fraction 9/16 (RM0033 25.3.4). QEMU stores BRR and ignores it.
constexpr uint32_t kUsart1Brr = (32u << 4) | 9u;

// Sent once by hal::init() when USART1 receives (a COBS frame delimiter:
// an empty frame, ignored by any peer's decoder).
constexpr uint8_t kReadyByte = 0x00;

// The bytes USART1 has received and the link has not yet read.
RxRing& usart1_rx();

}  // namespace tauq::hal::netduino2

// Vector-table entry (vector_table.cpp).
extern "C" void USART1_IRQHandler();
