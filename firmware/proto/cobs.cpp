#include "proto/cobs.hpp"

namespace tauq::proto {

CobsEncoder::CobsEncoder(uint8_t* out, std::size_t cap) : out_(out), cap_(cap) {}

void CobsEncoder::write(std::size_t pos, uint8_t byte) {
    if (pos < cap_)
        out_[pos] = byte;
    else
        overflow_ = true;
}

void CobsEncoder::put(uint8_t byte) {
    if (after_full_) {  // open the block that follows a full one
        code_pos_ = pos_++;
        code_ = 1;
        after_full_ = false;
    }
    if (byte == 0) {
        write(code_pos_, code_);
        code_pos_ = pos_++;
        code_ = 1;
        return;
    }
    write(pos_++, byte);
    if (++code_ == 0xFF) {
        write(code_pos_, code_);
        after_full_ = true;
    }
}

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

bool CobsDecoder::emit(uint8_t byte) {
    if (len_ >= cap_) {
        pending_ = Error::kOverrun;
        return false;
    }
    buf_[len_++] = byte;
    return true;
}

CobsDecoder::Event CobsDecoder::push(uint8_t byte) {
    if (byte == 0) {
        Event ev = Event::kFrame;
        error_ = pending_;
        if (!started_) {
            ev = Event::kEmpty;
        } else if (error_ == Error::kNone && remaining_ != 0) {
            error_ = Error::kCobsCode;  // the last code promised more bytes
        } else if (error_ == Error::kNone && last_code_ == 0x01 && prev_code_ == 0xFF) {
            error_ = Error::kNonCanonical;
        }
        if (ev == Event::kFrame && error_ != Error::kNone) ev = Event::kError;
        frame_len_ = ev == Event::kFrame ? len_ : 0;
        reset();
        return ev;
    }
    started_ = true;
    if (pending_ != Error::kNone) return Event::kNone;  // discard to the delimiter
    if (remaining_ == 0) {  // a code byte
        if (zero_pending_ && !emit(0)) return Event::kNone;
        prev_code_ = last_code_;
        last_code_ = byte;
        remaining_ = static_cast<uint8_t>(byte - 1);
        zero_pending_ = byte != 0xFF;
        return Event::kNone;
    }
    if (emit(byte)) --remaining_;
    return Event::kNone;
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
