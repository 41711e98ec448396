#include "proto/messages.hpp"

#include <cstring>
#include <initializer_list>

#include "proto/bytes.hpp"

namespace tauq::proto {

namespace {

// One field list per message serves both directions: fields() below runs with
// a Writer over a const message or a Reader over a mutable one, so the
// serializer and the parser cannot disagree on the layout.
class Writer {
public:
    Writer(uint8_t* p, std::size_t cap) : p_(p), cap_(cap) {}
    void u8(const uint8_t& v) {
        if (room(1)) p_[pos_++] = v;
    }
    void u16(const uint16_t& v) {
        if (room(2)) put_u16(p_ + pos_, v), pos_ += 2;
    }
    void u32(const uint32_t& v) {
        if (room(4)) put_u32(p_ + pos_, v), pos_ += 4;
    }
    void i32(const int32_t& v) {
        if (room(4)) put_i32(p_ + pos_, v), pos_ += 4;
    }
    void i32s(const int32_t* v, unsigned n) {
        for (unsigned i = 0; i < n; ++i) i32(v[i]);
    }
    // A count field: must lie in [lo, hi].
    void count(const uint8_t& n, unsigned lo, unsigned hi) {
        if (n < lo || n > hi) ok_ = false;
        u8(n);
    }
    bool ok() const { return ok_; }
    std::size_t size() const { return pos_; }

private:
    bool room(std::size_t n) {
        if (pos_ + n > cap_) ok_ = false;
        return ok_;
    }
    uint8_t* p_;
    std::size_t cap_;
    std::size_t pos_ = 0;
    bool ok_ = true;
};

class Reader {
public:
    Reader(const uint8_t* p, std::size_t len) : p_(p), len_(len) {}
    void u8(uint8_t& v) {
        if (have(1)) v = p_[pos_++];
    }
    void u16(uint16_t& v) {
        if (have(2)) v = get_u16(p_ + pos_), pos_ += 2;
    }
    void u32(uint32_t& v) {
        if (have(4)) v = get_u32(p_ + pos_), pos_ += 4;
    }
    void i32(int32_t& v) {
        if (have(4)) v = get_i32(p_ + pos_), pos_ += 4;
    }
    void i32s(int32_t* v, unsigned n) {
        for (unsigned i = 0; i < n; ++i) i32(v[i]);
    }
    void count(uint8_t& n, unsigned lo, unsigned hi) {
        u8(n);
        if (n < lo || n > hi) ok_ = false, n = 0;  // n sizes the arrays that follow
    }
    // Every byte consumed, none missing.
    bool complete() const { return ok_ && pos_ == len_; }

private:
    bool have(std::size_t n) {
        if (pos_ + n > len_) ok_ = false;
        return ok_;
    }
    const uint8_t* p_;
    std::size_t len_;
    std::size_t pos_ = 0;
    bool ok_ = true;
};

template <class IO, class T>
void hello_fields(IO& io, T& m) {
    io.u8(m.protocol_version);
    io.u8(m.dof);
    io.u32(m.tick_hz);
    io.u32(m.robot_id);
}

template <class IO, class T>
void param_fields(IO& io, T& m) {
    io.u8(m.kind);
    io.count(m.count, 0, kMaxParams);
    io.i32s(m.values, m.count);
}

template <class IO, class T>
void sensor_fields(IO& io, T& m) {
    io.u32(m.tick);
    io.u32(m.status);
    io.count(m.n, 1, kMaxJoints);
    io.i32s(m.counts, m.n);
    if ((m.status & kSensorHasRates) != 0) io.i32s(m.rates, m.n);
}

template <class IO, class T>
void actuator_fields(IO& io, T& m) {
    io.u16(m.echoed_seq);
    io.u16(m.fault);
    io.u8(m.state);
    io.u8(m.flags);
    io.u16(m.tick_cost);
    io.count(m.n, 1, kMaxJoints);
    io.i32s(m.tau, m.n);
}

template <class IO, class T>
void telemetry_fields(IO& io, T& m) {
    io.u32(m.tick);
    io.i32(m.e_norm);
    io.u16(m.fault);
    io.u8(m.state);
    io.count(m.n, 1, kMaxJoints);
    io.i32s(m.q, m.n);
    io.i32s(m.qd, m.n);
    io.i32s(m.q_des, m.n);
    io.i32s(m.qd_des, m.n);
    io.i32s(m.tau, m.n);
}

template <class IO, class T>
void status_fields(IO& io, T& m) {
    for (auto* v : {&m.acked, &m.bad_payload, &m.bad_state, &m.bad_value, &m.busy, &m.unknown_kind, &m.rx_messages,
                    &m.rx_rejected, &m.rx_overrun, &m.rx_cobs, &m.rx_truncated, &m.rx_bad_crc, &m.rx_wrong_version,
                    &m.rx_wrong_length, &m.rx_unknown_type, &m.rx_bad_payload, &m.seq_gaps, &m.seq_lost,
                    &m.seq_duplicates, &m.seq_stale, &m.samples, &m.samples_lost, &m.samples_stale, &m.stack_bytes})
        io.u32(*v);
}

// Returns false for a type without a layout.
template <class IO, class M>
bool message_fields(IO& io, M& m) {
    switch (m.type) {
        case MsgType::kHello: hello_fields(io, m.hello); return true;
        case MsgType::kConfigure: param_fields(io, m.configure.params); return true;
        case MsgType::kTrajectory: param_fields(io, m.trajectory.params); return true;
        case MsgType::kStart:
        case MsgType::kReset:
        case MsgType::kStatus: return true;
        case MsgType::kStop: io.u8(m.stop.category); return true;
        case MsgType::kSensor: sensor_fields(io, m.sensor); return true;
        case MsgType::kActuator: actuator_fields(io, m.actuator); return true;
        case MsgType::kTelemetry: telemetry_fields(io, m.telemetry); return true;
        case MsgType::kAck: io.u16(m.ack.acked_seq); return true;
        case MsgType::kNack:
            io.u16(m.nack.acked_seq);
            io.u8(m.nack.error);
            return true;
        case MsgType::kStatusReport: status_fields(io, m.status); return true;
    }
    return false;
}

}  // namespace

bool serialize_payload(const Message& m, uint8_t* out, std::size_t cap, std::size_t* len) {
    Writer w(out, cap);
    const bool known = message_fields(w, m);
    *len = w.size();
    return known && w.ok();
}

Error parse_payload(MsgType type, const uint8_t* p, std::size_t len, Message* out) {
    std::memset(static_cast<void*>(out), 0, sizeof *out);  // unused array tails read as 0
    out->type = type;
    Reader r(p, len);
    if (!message_fields(r, *out)) return Error::kUnknownType;
    return r.complete() ? Error::kNone : Error::kBadPayload;
}

std::size_t encode_message(const Message& m, uint8_t* out, std::size_t cap) {
    uint8_t payload[kMaxPayload];
    std::size_t len = 0;
    if (!serialize_payload(m, payload, sizeof payload, &len)) return 0;
    return encode_frame(static_cast<uint8_t>(m.type), m.seq, payload, len, out, cap);
}

Error decode_message(const uint8_t* raw, std::size_t n, Message* out) {
    FrameView f;
    const Error e = decode_frame(raw, n, &f);
    if (e != Error::kNone) {
        std::memset(static_cast<void*>(out), 0, sizeof *out);
        out->type = static_cast<MsgType>(f.header.type);
        out->seq = f.header.seq;
        return e;
    }
    const Error pe = parse_payload(static_cast<MsgType>(f.header.type), f.payload, f.header.length, out);
    out->seq = f.header.seq;
    return pe;
}

}  // namespace tauq::proto
