#include "proto/cobs.hpp"

namespace tauq::proto {

CobsEncoder::CobsEncoder(uint8_t* out, std::size_t cap) : out_(out), cap_(cap) {}

void CobsEncoder::put(const uint8_t* data, std::size_t len) {
    for (std::size_t i = 0; i < len; ++i) put(data[i]);
}

std::size_t CobsEncoder::finish() {
    if (!after_full_) write(code_pos_, code_);
    return overflow_ ? 0 : pos_;
}

std::size_t cobs_encode(const uint8_t* in, std::size_t len, uint8_t* out, std::size_t cap) {
    CobsEncoder enc(out, cap);
    enc.put(in, len);
    return enc.finish();
}

CobsDecoder::CobsDecoder(uint8_t* buf, std::size_t cap) : buf_(buf), cap_(cap) {}

void CobsDecoder::reset() {
    len_ = 0;
    remaining_ = 0;
    last_code_ = prev_code_ = 0;
    zero_pending_ = false;
    started_ = false;
    pending_ = Error::kNone;
}

Error cobs_decode(const uint8_t* in, std::size_t len, uint8_t* out, std::size_t cap, std::size_t* out_len) {
    *out_len = 0;
    if (len == 0) return Error::kTruncated;
    CobsDecoder dec(out, cap);
    for (std::size_t i = 0; i < len; ++i) {
        if (in[i] == 0) return Error::kCobsZero;
        dec.push(in[i]);
    }
    if (dec.push(0) != CobsDecoder::Event::kFrame) return dec.error();
    *out_len = dec.size();
    return Error::kNone;
}

}  // namespace tauq::proto
