// Consistent Overhead Byte Stuffing (Cheshire & Baker, 1999): removes every
// 0x00 from a frame so that 0x00 can delimit frames on a byte stream.
//
// Encoded form: blocks, each a code byte c (1..255) and c-1 non-zero data
// bytes; a block with c < 255 that is not the last implies a 0x00 after its
// data. Overhead: at most one byte per 254 bytes, plus one.
//
// Canonical form (the one the encoder writes, as in the paper and Wikipedia):
// when the data ends exactly after a full 0xFF block, no empty final block
// (code 0x01) follows. The decoder rejects that alternative spelling
// (Error::kNonCanonical), so every accepted frame re-encodes to the same bytes.
#pragma once

#include <cstddef>
#include <cstdint>

#include "proto/error.hpp"

namespace tauq::proto {

// Largest encoding of n data bytes (without the 0x00 delimiter).
constexpr std::size_t cobs_max_encoded(std::size_t n) { return n + n / 254 + 1; }

// Encodes byte by byte into a caller-provided buffer (no delimiter written).
class CobsEncoder {
public:
    CobsEncoder(uint8_t* out, std::size_t cap);
    void put(uint8_t byte);
    void put(const uint8_t* data, std::size_t len);
    // Closes the last block; returns the encoded length, or 0 if `cap` was too small.
    std::size_t finish();

private:
    void write(std::size_t pos, uint8_t byte);

    uint8_t* out_;
    std::size_t cap_;
    std::size_t pos_ = 1;       // next data position
    std::size_t code_pos_ = 0;  // position of the open block's code byte
    uint8_t code_ = 1;          // code of the open block (1 + data bytes so far)
    bool after_full_ = false;   // a 0xFF block just closed; next byte opens a block
    bool overflow_ = false;
};

// Whole-buffer encode; returns the encoded length, 0 if `cap` is too small.
std::size_t cobs_encode(const uint8_t* in, std::size_t len, uint8_t* out, std::size_t cap);

// Streaming decoder: push one received byte at a time. A 0x00 ends a frame.
// After an error the rest of the frame is discarded and the error is reported
// at its delimiter: the decoder resynchronises on every 0x00. The decoded
// frame (frame(), size()) stays valid until the next push().
class CobsDecoder {
public:
    enum class Event : uint8_t {
        kNone,   // byte consumed, frame not complete
        kFrame,  // a whole frame is in frame()/size()
        kEmpty,  // a 0x00 with nothing before it (idle fill, flush): ignore
        kError,  // the frame just ended was malformed: see error()
    };

    CobsDecoder(uint8_t* buf, std::size_t cap);
    Event push(uint8_t byte);
    void reset();

    const uint8_t* frame() const { return buf_; }
    std::size_t size() const { return frame_len_; }
    Error error() const { return error_; }

private:
    bool emit(uint8_t byte);

    uint8_t* buf_;
    std::size_t cap_;
    std::size_t len_ = 0;
    std::size_t frame_len_ = 0;
    uint8_t remaining_ = 0;  // data bytes left in the current block
    uint8_t last_code_ = 0;
    uint8_t prev_code_ = 0;
    bool zero_pending_ = false;  // the previous block implies a 0x00 if another follows
    bool started_ = false;       // any byte since the last delimiter
    Error pending_ = Error::kNone;
    Error error_ = Error::kNone;
};

// Whole-buffer decode of one encoded frame without its delimiter: a 0x00
// inside is Error::kCobsZero, an empty input Error::kTruncated.
Error cobs_decode(const uint8_t* in, std::size_t len, uint8_t* out, std::size_t cap, std::size_t* out_len);

// The per-byte steps, inline: every frame of every tick goes through them.
inline void CobsEncoder::write(std::size_t pos, uint8_t byte) {
    if (pos < cap_)
        out_[pos] = byte;
    else
        overflow_ = true;
}

inline void CobsEncoder::put(uint8_t byte) {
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

inline bool CobsDecoder::emit(uint8_t byte) {
    if (len_ >= cap_) {
        pending_ = Error::kOverrun;
        return false;
    }
    buf_[len_++] = byte;
    return true;
}

inline CobsDecoder::Event CobsDecoder::push(uint8_t byte) {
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

}  // namespace tauq::proto
