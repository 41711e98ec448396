// A byte ring between one interrupt handler (the producer: a UART's receive
// interrupt) and the main loop (the consumer), for a single-core Cortex-M:
// each index has one writer, and the release/acquire pair orders the byte
// before the index that publishes it. A byte that finds the ring full is
// dropped and counted (the frame it belonged to then fails its CRC).
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>

namespace tauq::hal::netduino2 {

class RxRing {
public:
    static constexpr uint32_t kSize = 512;  // two of the largest frames (proto::kMaxWireFrame)

    // Interrupt side: false (and counted) when full.
    bool push(uint8_t byte) {
        const uint32_t head = head_.load(std::memory_order_relaxed);
        if (head - tail_.load(std::memory_order_acquire) == kSize) {
            dropped_.store(dropped_.load(std::memory_order_relaxed) + 1u, std::memory_order_relaxed);
            return false;
        }
        bytes_[head & (kSize - 1)] = byte;
        head_.store(head + 1u, std::memory_order_release);  // the byte before the index
        return true;
    }

    // Main-loop side: up to cap bytes, oldest first; the number copied.
    std::size_t pop(uint8_t* buf, std::size_t cap) {
        const uint32_t tail = tail_.load(std::memory_order_relaxed);
        const uint32_t available = head_.load(std::memory_order_acquire) - tail;
        const std::size_t n = available < cap ? available : cap;
        for (std::size_t i = 0; i < n; ++i) buf[i] = bytes_[(tail + i) & (kSize - 1)];
        tail_.store(tail + static_cast<uint32_t>(n), std::memory_order_release);  // the slots free after the copy
        return n;
    }

    // Main-loop side: nothing to pop.
    bool empty() const { return head_.load(std::memory_order_acquire) == tail_.load(std::memory_order_relaxed); }

    uint32_t dropped() const { return dropped_.load(std::memory_order_relaxed); }

private:
    static_assert((kSize & (kSize - 1)) == 0, "indices wrap by masking");
    uint8_t bytes_[kSize] = {};
    std::atomic<uint32_t> head_{0};  // written by push (the interrupt)
    std::atomic<uint32_t> tail_{0};  // written by pop (the main loop)
    std::atomic<uint32_t> dropped_{0};
};

}  // namespace tauq::hal::netduino2
