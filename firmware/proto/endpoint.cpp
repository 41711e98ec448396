#include "proto/endpoint.hpp"

namespace tauq::proto {

Endpoint::Endpoint() : decoder_(rx_buf_, sizeof rx_buf_) {}

void Endpoint::count_error(Error e) {
    ++counters_.rx_rejected;
    switch (e) {
        case Error::kOverrun: ++counters_.rx_overrun; break;
        case Error::kCobsCode:
        case Error::kCobsZero:
        case Error::kNonCanonical: ++counters_.rx_cobs; break;
        case Error::kTruncated: ++counters_.rx_truncated; break;
        case Error::kBadCrc: ++counters_.rx_bad_crc; break;
        case Error::kWrongVersion: ++counters_.rx_wrong_version; break;
        case Error::kWrongLength: ++counters_.rx_wrong_length; break;
        case Error::kUnknownType: ++counters_.rx_unknown_type; break;
        default: ++counters_.rx_bad_payload; break;
    }
}

RxEvent Endpoint::on_frame(Message* out) {
    const Error e = decode_message(decoder_.frame(), decoder_.size(), out);
    if (e != Error::kNone) {
        rx_error_ = e;
        // The header (and its seq) is trustworthy once the CRC passed.
        rx_seq_valid_ = e != Error::kTruncated && e != Error::kBadCrc;
        count_error(e);
        return RxEvent::kRejected;
    }
    if (out->type == MsgType::kHello) rx_seq_.restart();
    seq_event_ = rx_seq_.observe(out->seq);
    if (seq_event_ == SeqEvent::kDuplicate || seq_event_ == SeqEvent::kStale) return RxEvent::kRepeat;
    ++counters_.rx_messages;
    return RxEvent::kMessage;
}

std::size_t Endpoint::encode_next(Message* m) {
    m->seq = tx_seq_;
    const std::size_t n = encode_message(*m, tx_buf_, sizeof tx_buf_);
    if (n == 0) {
        ++counters_.tx_failed;
        return 0;
    }
    ++tx_seq_;  // a numbered frame that then fails on the link shows as a gap at the peer
    return n;
}

}  // namespace tauq::proto
