// Endpoint bound to the HAL byte link.
#include "proto/endpoint.hpp"
#include "tauq/hal/hal.hpp"

namespace tauq::proto {

RxEvent Endpoint::poll(Message* out) {
    for (;;) {
        if (chunk_pos_ == chunk_len_) {
            chunk_len_ = hal::link_read(chunk_, sizeof chunk_);
            chunk_pos_ = 0;
            if (chunk_len_ == 0) return RxEvent::kNone;
        }
        while (chunk_pos_ < chunk_len_) {
            const RxEvent ev = feed(chunk_[chunk_pos_++], out);
            if (ev != RxEvent::kNone) return ev;
        }
    }
}

bool Endpoint::send(Message* m) {
    const std::size_t n = encode_next(m);
    if (n == 0) return false;
    std::size_t done = 0;
    while (done < n) {
        const std::size_t k = hal::link_write(tx_buf_ + done, n - done);
        if (k == 0) {
            ++counters_.tx_failed;
            return false;
        }
        done += k;
    }
    ++counters_.tx_frames;
    return true;
}

}  // namespace tauq::proto
