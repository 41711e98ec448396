#include "usart.hpp"

#include "cortex-m/nvic.hpp"

namespace tauq::hal::netduino2 {

namespace {
constexpr uint32_t kSrRxne = 1u << 5;
constexpr uint32_t kSrTxe = 1u << 7;
constexpr uint32_t kCr1Ue = 1u << 13;
constexpr uint32_t kCr1Rxneie = 1u << 5;
constexpr uint32_t kCr1Te = 1u << 3;
constexpr uint32_t kCr1Re = 1u << 2;
}  // namespace

void Usart::enable(uint32_t brr) const {
    reg(kBrr) = brr;
    reg(kCr1) = (reg(kCr1) & kCr1Rxneie) | kCr1Ue | kCr1Te | kCr1Re;
}

void Usart::enable_rx_interrupt() const {
    reg(kCr1) = reg(kCr1) | kCr1Rxneie;
    cortex_m::nvic::enable_irq(irq_);
}

void Usart::putc(uint8_t byte) const {
    while ((reg(kSr) & kSrTxe) == 0) {
    }
    reg(kDr) = byte;
}

void Usart::puts(const char* text) const {
    while (*text != '\0') {
        putc(static_cast<uint8_t>(*text++));
    }
}

void Usart::on_interrupt(RxRing& ring) const {
    // Reading DR clears RXNE (and, on the chip, a pending overrun).
    while ((reg(kSr) & kSrRxne) != 0) {
        ring.push(static_cast<uint8_t>(reg(kDr)));
    }
}

namespace {
RxRing g_usart1_rx;
}  // namespace

RxRing& usart1_rx() { return g_usart1_rx; }

}  // namespace tauq::hal::netduino2

extern "C" void USART1_IRQHandler() {
    using namespace tauq::hal::netduino2;
    kUsart1.on_interrupt(usart1_rx());
}
