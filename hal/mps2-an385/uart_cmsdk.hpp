// Driver for the ARM CMSDK APB UART (the MPS2's UART0..4).
#pragma once

#include <cstdint>

namespace tauq::hal::mps2 {

class CmsdkUart {
public:
    explicit constexpr CmsdkUart(uintptr_t base) : base_(base) {}

    // Sets the divisor (PCLK / baud, must be >= 16) and enables TX and RX.
    // Idempotent, so fault handlers may call it again.
    void enable(uint32_t bauddiv) const;
    // Blocks while the TX buffer is full.
    void putc(uint8_t byte) const;
    void puts(const char* text) const;
    // Non-blocking: false if no byte has arrived.
    bool getc(uint8_t& byte) const;
    // A byte is waiting (getc would return it).
    bool rx_ready() const;
    // The RX interrupt (a wake-up source, idle.hpp); the byte is still read by getc.
    void enable_rx_interrupt() const;
    void clear_rx_interrupt() const;

private:
    static constexpr uint32_t kData = 0x00;
    static constexpr uint32_t kState = 0x04;  // bit0 TX full, bit1 RX full
    static constexpr uint32_t kCtrl = 0x08;   // bit0 TX enable, bit1 RX enable
    static constexpr uint32_t kIntStatus = 0x0C;
    static constexpr uint32_t kBaudDiv = 0x10;

    volatile uint32_t& reg(uint32_t offset) const {
        return *reinterpret_cast<volatile uint32_t*>(base_ + offset);
    }

    uintptr_t base_;
};

// UART0 is the console: QEMU connects it to the first -serial backend.
inline constexpr CmsdkUart kUart0{0x40004000u};
// Its receive interrupt (AN385 IRQ 0; uart0_wakeup.hpp).
constexpr unsigned kUart0RxIrq = 0;
// PCLK 25 MHz / 115200 baud. QEMU ignores the rate but rejects divisors < 16.
constexpr uint32_t kUart0BaudDiv = 25'000'000u / 115'200u;

}  // namespace tauq::hal::mps2
