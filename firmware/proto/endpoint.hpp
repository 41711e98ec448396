// One end of the wire protocol: received bytes go through the COBS decoder,
// the frame check and the payload parse, and come out as whole messages;
// outgoing messages get this end's sequence numbers. Fixed buffers, no heap.
// The core (feed, encode_next; endpoint.cpp) needs no HAL, so a host program
// (the PIL runner on a socket) can use it; poll/send bind it to
// hal::link_read/link_write (endpoint_hal.cpp).
//
// Receive policy: a HELLO restarts sequence tracking (the peer may have
// restarted); duplicates and stale repeats are counted and not delivered;
// gaps are counted and the message is delivered. Every refused frame is
// counted by its error code, and reported to the caller (to NACK it).
#pragma once

#include <cstddef>
#include <cstdint>

#include "proto/cobs.hpp"
#include "proto/messages.hpp"
#include "proto/seq.hpp"

namespace tauq::proto {

enum class RxEvent : uint8_t {
    kNone,      // no whole message (yet)
    kMessage,   // *out holds a message just decoded; seq_event() says how its number fit
    kRejected,  // a frame was refused: rx_error(); *out->seq valid if rx_seq_valid()
    kRepeat,    // a duplicate or stale frame, dropped (counted)
};

struct EndpointCounters {
    uint32_t rx_messages = 0;
    uint32_t rx_empty = 0;      // lone 0x00 delimiters (idle fill)
    uint32_t rx_rejected = 0;   // sum of the error counts below
    uint32_t rx_overrun = 0;
    uint32_t rx_cobs = 0;       // kCobsCode, kCobsZero, kNonCanonical
    uint32_t rx_truncated = 0;
    uint32_t rx_bad_crc = 0;
    uint32_t rx_wrong_version = 0;
    uint32_t rx_wrong_length = 0;
    uint32_t rx_unknown_type = 0;
    uint32_t rx_bad_payload = 0;
    uint32_t tx_frames = 0;
    uint32_t tx_failed = 0;  // did not fit, or the link took it only in part
};

class Endpoint {
public:
    Endpoint();

    // Feeds one received byte (any transport).
    RxEvent feed(uint8_t byte, Message* out);
    // Stamps m->seq with the next sequence number and encodes the wire frame
    // into the transmit buffer (tx_data()); returns its length, or 0 (counted
    // in tx_failed, number not spent) if m cannot be encoded.
    std::size_t encode_next(Message* m);
    const uint8_t* tx_data() const { return tx_buf_; }

    // HAL binding (endpoint_hal.cpp).
    // Reads hal::link_read until a frame event or the link runs dry; bytes
    // after a completed frame are kept for the next call.
    RxEvent poll(Message* out);
    // encode_next, then hal::link_write until the frame is written whole;
    // false (counted) if it could not be encoded or the link refused bytes.
    bool send(Message* m);

    const EndpointCounters& counters() const { return counters_; }
    const SeqTracker& rx_seq() const { return rx_seq_; }
    SeqEvent seq_event() const { return seq_event_; }
    Error rx_error() const { return rx_error_; }
    bool rx_seq_valid() const { return rx_seq_valid_; }
    uint16_t next_tx_seq() const { return tx_seq_; }

private:
    RxEvent on_frame(Message* out);
    void count_error(Error e);

    uint8_t rx_buf_[kMaxRawFrame] = {};  // zeroed once: nothing stale is ever readable
    CobsDecoder decoder_;
    uint8_t chunk_[32] = {};
    std::size_t chunk_len_ = 0;
    std::size_t chunk_pos_ = 0;
    uint8_t tx_buf_[kMaxWireFrame] = {};
    uint16_t tx_seq_ = 0;
    SeqTracker rx_seq_;
    SeqEvent seq_event_ = SeqEvent::kFirst;
    Error rx_error_ = Error::kNone;
    bool rx_seq_valid_ = false;
    EndpointCounters counters_;
};

// Inline: every byte of every frame comes through here.
inline RxEvent Endpoint::feed(uint8_t byte, Message* out) {
    switch (decoder_.push(byte)) {
        case CobsDecoder::Event::kNone: return RxEvent::kNone;
        case CobsDecoder::Event::kEmpty: ++counters_.rx_empty; return RxEvent::kNone;
        case CobsDecoder::Event::kError:
            rx_error_ = decoder_.error();
            rx_seq_valid_ = false;
            count_error(rx_error_);
            return RxEvent::kRejected;
        case CobsDecoder::Event::kFrame: return on_frame(out);
    }
    return RxEvent::kNone;
}

}  // namespace tauq::proto
