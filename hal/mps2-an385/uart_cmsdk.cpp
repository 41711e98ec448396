#include "uart_cmsdk.hpp"

namespace tauq::hal::mps2 {

namespace {
constexpr uint32_t kStateTxFull = 1u << 0;
constexpr uint32_t kStateRxFull = 1u << 1;
constexpr uint32_t kCtrlTxEnable = 1u << 0;
constexpr uint32_t kCtrlRxEnable = 1u << 1;
constexpr uint32_t kCtrlRxIntEnable = 1u << 3;
constexpr uint32_t kIntRx = 1u << 1;  // INTSTATUS / INTCLEAR
}  // namespace

void CmsdkUart::enable(uint32_t bauddiv) const {
    reg(kBaudDiv) = bauddiv;
    // Interrupts stay off: the console is polled.
    reg(kCtrl) = kCtrlTxEnable | kCtrlRxEnable;
}

void CmsdkUart::putc(uint8_t byte) const {
    while (reg(kState) & kStateTxFull) {
    }
    reg(kData) = byte;
}

void CmsdkUart::puts(const char* text) const {
    while (*text != '\0') {
        putc(static_cast<uint8_t>(*text++));
    }
}

bool CmsdkUart::rx_ready() const { return (reg(kState) & kStateRxFull) != 0; }

void CmsdkUart::enable_rx_interrupt() const { reg(kCtrl) = reg(kCtrl) | kCtrlRxIntEnable; }

void CmsdkUart::clear_rx_interrupt() const { reg(kIntStatus) = kIntRx; }

bool CmsdkUart::getc(uint8_t& byte) const {
    if ((reg(kState) & kStateRxFull) == 0) {
        return false;
    }
    byte = static_cast<uint8_t>(reg(kData));
    return true;
}

}  // namespace tauq::hal::mps2
