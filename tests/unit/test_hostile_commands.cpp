// Hostile input to the firmware's command path: the real Application<q16, 3>
// (rrr3) behind the real firmware/proto endpoint, fed wire bytes by a host
// endpoint, as the SIL runner and the PIL link do. Every frame gets exactly
// one answer (ACK, or NACK with a specific error code from proto/error.hpp);
// a refused frame or command changes nothing. "Nothing" is checked two ways:
// the application's telemetry snapshot is bit-identical before and after
// each refusal, and a twin application that never saw the hostile traffic
// runs bit-identical telemetry tick for tick afterwards (so staged, hidden
// state did not move either). Frame-level refusals increment the endpoint's
// error counter for their code. Telemetry frames carry sequence numbers: a
// dropped or repeated frame shows at the host endpoint as a gap / repeat.
//
// Three gaps found here (and by fuzz_command) are closed in firmware/app and
// tested below: targets outside the joint limits, non-positive move limits,
// an effort limit above the robot's.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "app/application.hpp"
#include "fx/eigen.hpp"
#include "proto/cobs.hpp"
#include "proto/crc16.hpp"
#include "proto/endpoint.hpp"
#include "proto/frame.hpp"
#include "proto/rejection.hpp"
#include "robots/rrr3.gen.hpp"
#include "sil/fake_plant.hpp"
#include "sil/sil.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq;
using app::State;
using proto::Error;
using proto::Message;
using proto::MsgType;

using Bytes = std::vector<uint8_t>;

int32_t raw(double v) { return static_cast<int32_t>(std::lround(v * 65536)); }
int code(Error e) { return static_cast<int>(e); }

Message command(MsgType type) {
    Message m;
    std::memset(static_cast<void*>(&m), 0, sizeof m);
    m.type = type;
    return m;
}
Message block(MsgType type, uint8_t kind, const std::vector<int32_t>& values) {
    Message m = command(type);
    proto::ParamBlock& b = type == MsgType::kConfigure ? m.configure.params : m.trajectory.params;
    b.kind = kind;
    b.count = static_cast<uint8_t>(values.size());
    for (std::size_t i = 0; i < values.size(); ++i) b.values[i] = values[i];
    return m;
}
Message configure(uint8_t item, const std::vector<int32_t>& v) { return block(MsgType::kConfigure, uint8_t(item), v); }
Message trajectory(uint8_t item, const std::vector<int32_t>& v) { return block(MsgType::kTrajectory, uint8_t(item), v); }
Message stop(uint8_t category) {
    Message m = command(MsgType::kStop);
    m.stop.category = category;
    return m;
}
std::vector<int32_t> joints(double a, double b, double c) { return {raw(a), raw(b), raw(c)}; }
// A quintic joint move of `ticks` to q with generous limits.
Message joint_move(double a, double b, double c, int32_t ticks = 500) {
    std::vector<int32_t> v = {2, ticks, raw(a), raw(b), raw(c)};
    for (int k = 0; k < 9; ++k) v.push_back(raw(10));
    return trajectory(proto::trajectory::JointMove::kKind, v);
}

// Wire frame from header fields and payload as given, CRC computed over them
// (so only the field under test is wrong); `crc_xor` corrupts the CRC.
Bytes frame_bytes(uint8_t version, uint8_t type, uint16_t seq, uint16_t length_field, const Bytes& payload,
                  uint16_t crc_xor = 0) {
    Bytes rawf = {version, type, uint8_t(seq & 0xFF), uint8_t(seq >> 8), uint8_t(length_field & 0xFF),
                  uint8_t(length_field >> 8)};
    rawf.insert(rawf.end(), payload.begin(), payload.end());
    const uint16_t crc = proto::crc16(rawf.data(), rawf.size()) ^ crc_xor;
    rawf.push_back(uint8_t(crc & 0xFF));
    rawf.push_back(uint8_t(crc >> 8));
    Bytes wire(proto::cobs_max_encoded(rawf.size()) + 1);
    const std::size_t n = proto::cobs_encode(rawf.data(), rawf.size(), wire.data(), wire.size());
    assert_true(n > 0);
    wire.resize(n);
    wire.push_back(0);
    return wire;
}

// One firmware (application, its endpoint, a unit-inertia plant behind the
// SIL HAL) and the host endpoint talking to it.
struct Rig {
    hal::sil::FakePlant plant{3, (1 << 20) / (2 * M_PI), 1e-3};
    app::Application<fx::q16, 3> app{robots::rrr3::kParamsQ16, 1000, 3};
    proto::Endpoint fw, host;

    Rig() { step(); }  // first estimate of the start position

    // Carries host -> firmware bytes; the firmware answers every event (a
    // message: the application's reply; a refused frame: proto::nack_rejected);
    // returns what the host endpoint decoded of the answers.
    std::vector<Message> deliver(const Bytes& bytes) {
        hal::sil::bind(&plant);
        std::vector<Message> replies;
        for (uint8_t byte : bytes) {
            Message in, reply;
            std::memset(static_cast<void*>(&in), 0, sizeof in);
            std::memset(static_cast<void*>(&reply), 0, sizeof reply);
            const proto::RxEvent ev = fw.feed(byte, &in);
            if (ev == proto::RxEvent::kMessage)
                app.handle(in, &reply);
            else if (ev == proto::RxEvent::kRejected)
                proto::nack_rejected(fw, in, &reply);
            else
                continue;
            const std::size_t n = fw.encode_next(&reply);
            assert_true(n > 0);
            for (std::size_t i = 0; i < n; ++i) {
                Message got;
                if (host.feed(fw.tx_data()[i], &got) == proto::RxEvent::kMessage) replies.push_back(got);
            }
        }
        hal::sil::bind(nullptr);
        return replies;
    }
    Bytes encode(Message m) {
        Bytes wire(proto::kMaxWireFrame);
        const std::size_t n = host.encode_next(&m);
        assert_true(n > 0);
        std::memcpy(wire.data(), host.tx_data(), n);
        wire.resize(n);
        return wire;
    }
    // Sends one command; exactly one reply, naming it. Returns -1 for ACK, else the NACK code.
    int send(const Message& m) {
        const uint16_t seq = host.next_tx_seq();
        const std::vector<Message> r = deliver(encode(m));
        assert_int_equal(r.size(), 1);
        if (r[0].type == MsgType::kAck) {
            assert_int_equal(r[0].ack.acked_seq, seq);
            return -1;
        }
        assert_int_equal(static_cast<int>(r[0].type), static_cast<int>(MsgType::kNack));
        assert_int_equal(r[0].nack.acked_seq, seq);
        return r[0].nack.error;
    }
    void ack(const Message& m) {
        const uint32_t acked = app.command_counters().acked;
        assert_int_equal(send(m), -1);
        assert_int_equal(app.command_counters().acked, acked + 1);
    }
    void step() {
        hal::sil::bind(&plant);
        app.tick();
        plant.step();
        hal::sil::bind(nullptr);
    }
    // What the application lets the outside see: state and the telemetry of its last tick.
    Message snapshot() const {
        Message t = command(MsgType::kTelemetry);
        assert_true(app.telemetry(&t));
        return t;
    }
};

bool same(const Message& a, const Message& b) {
    return a.telemetry.state == b.telemetry.state && a.telemetry.tick == b.telemetry.tick &&
           std::memcmp(&a.telemetry, &b.telemetry, sizeof a.telemetry) == 0;
}

// The configuration both twins get: PD on every joint, a quintic move.
void configure_pd(Rig& r) {
    r.ack(configure(proto::config::Kp::kKind, joints(100, 100, 100)));
    r.ack(configure(proto::config::Kd::kKind, joints(20, 20, 20)));
    r.ack(configure(proto::config::Controller::kKind, {2, 0, 0}));
    r.ack(joint_move(0.3, -0.2, 0.4));
}

// The application's count of the answer `e` (app::CommandCounters).
uint32_t counted(const app::CommandCounters& c, Error e) {
    switch (e) {
        case Error::kNone: return c.acked;
        case Error::kBadPayload: return c.bad_payload;
        case Error::kBadState: return c.bad_state;
        case Error::kBadValue: return c.bad_value;
        case Error::kBusy: return c.busy;
        case Error::kUnknownKind: return c.unknown_kind;
        default: return 0xFFFFFFFFu;
    }
}
// The counter an answer is counted under: the refinements of bad value count as bad value.
Error counted_as(Error e) {
    return e == Error::kInfeasibleMove || e == Error::kBadGain || e == Error::kLimitOutOfRange ? Error::kBadValue : e;
}

// A command refused with `want`, the application's observable state unchanged,
// its count of `want` one up and no other count moved.
void refused(Rig& r, const Message& m, Error want) {
    const Message before = r.snapshot();
    const State s = r.app.state();
    const app::CommandCounters c0 = r.app.command_counters();
    const int got = r.send(m);
    const app::CommandCounters c1 = r.app.command_counters();
    for (Error e : {Error::kNone, Error::kBadPayload, Error::kBadState, Error::kBadValue, Error::kBusy, Error::kUnknownKind})
        assert_int_equal(counted(c1, e) - counted(c0, e), e == counted_as(want) ? 1 : 0);
    if (got != code(want))  // which one, for the log
        std::printf("# type %#x kind %d (state %s): want %#x, got %d\n", static_cast<int>(m.type),
                    m.configure.params.kind, app::state_name(s), code(want), got);
    assert_int_equal(got, code(want));
    assert_int_equal(static_cast<int>(r.app.state()), static_cast<int>(s));
    assert_true(same(before, r.snapshot()));
}

// A hostile frame: one NACK with `want`, the counter `counter` one up, nothing else changed.
void refused_frame(Rig& r, const Bytes& wire, Error want, const uint32_t proto::EndpointCounters::*counter,
                   int want_seq = -1) {
    const Message before = r.snapshot();
    const uint32_t count = r.fw.counters().*counter, rejected = r.fw.counters().rx_rejected;
    const uint32_t messages = r.fw.counters().rx_messages;
    const std::vector<Message> rep = r.deliver(wire);
    if (rep.size() != 1) std::printf("# expected one NACK %#x, got %zu replies (last refusal %#x)\n", code(want), rep.size(), code(r.fw.rx_error()));
    assert_int_equal(rep.size(), 1);
    assert_int_equal(static_cast<int>(rep[0].type), static_cast<int>(MsgType::kNack));
    assert_int_equal(rep[0].nack.error, code(want));
    if (want_seq >= 0) assert_int_equal(rep[0].nack.acked_seq, want_seq);
    assert_int_equal(r.fw.counters().*counter, count + 1);
    assert_int_equal(r.fw.counters().rx_rejected, rejected + 1);
    assert_int_equal(r.fw.counters().rx_messages, messages);  // nothing reached the application
    assert_true(same(before, r.snapshot()));
}

// Every frame-level attack, each with its own code and counter.
void frame_attacks(Rig& r) {
    using C = proto::EndpointCounters;
    const uint8_t v = proto::kProtocolVersion, start = uint8_t(MsgType::kStart), cfg = uint8_t(MsgType::kConfigure);
    const Bytes kp = {uint8_t(proto::config::Kp::kKind), 3, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};  // kp = 1, 1, 1
    const uint16_t next = static_cast<uint16_t>(r.fw.rx_seq().last() + 1);
    // CRC wrong: the header cannot be trusted, the NACK answers the outstanding command.
    refused_frame(r, frame_bytes(v, cfg, 500, uint16_t(kp.size()), kp, 0x0100), Error::kBadCrc, &C::rx_bad_crc, next);
    refused_frame(r, frame_bytes(v, start, 501, 0, {}, 0x0001), Error::kBadCrc, &C::rx_bad_crc, next);
    // CRC right, one header field wrong: the NACK names the frame's own number.
    refused_frame(r, frame_bytes(uint8_t(v + 1), cfg, 502, uint16_t(kp.size()), kp), Error::kWrongVersion, &C::rx_wrong_version, 502);
    refused_frame(r, frame_bytes(0, start, 503, 0, {}), Error::kWrongVersion, &C::rx_wrong_version, 503);
    refused_frame(r, frame_bytes(v, cfg, 504, uint16_t(kp.size() + 1), kp), Error::kWrongLength, &C::rx_wrong_length, 504);
    refused_frame(r, frame_bytes(v, cfg, 505, 0, kp), Error::kWrongLength, &C::rx_wrong_length, 505);
    refused_frame(r, frame_bytes(v, 0x08, 506, 0, {}), Error::kUnknownType, &C::rx_unknown_type, 506);
    refused_frame(r, frame_bytes(v, 0xFF, 507, 0, {}), Error::kUnknownType, &C::rx_unknown_type, 507);
    // Payload wrong for its type: a count with no values, a count past kMaxParams, START with a payload.
    refused_frame(r, frame_bytes(v, cfg, 508, 2, {1, 3}), Error::kBadPayload, &C::rx_bad_payload, 508);
    refused_frame(r, frame_bytes(v, cfg, 509, 2, {1, 61}), Error::kBadPayload, &C::rx_bad_payload, 509);
    refused_frame(r, frame_bytes(v, start, 510, 1, {0}), Error::kBadPayload, &C::rx_bad_payload, 510);
    // Too short for a header and CRC; longer than any frame; a COBS code past the end.
    refused_frame(r, {0x03, 0x01, 0x04, 0x00}, Error::kTruncated, &C::rx_truncated, next);
    Bytes overlong(400, 0x55);
    assert_int_equal(r.deliver(overlong).size(), 0);  // reported at its delimiter, once
    overlong.assign(1, 0x00);
    refused_frame(r, overlong, Error::kOverrun, &C::rx_overrun, next);
    refused_frame(r, {0x07, 0x01, 0x00}, Error::kCobsCode, &C::rx_cobs, next);
}

// Command-level attacks that hold in any state (each NACKed with its code, nothing changed).
void command_attacks(Rig& r) {
    refused(r, configure(proto::config::Kp::kKind, {raw(1), raw(1)}), Error::kBadPayload);  // N = 3 values
    refused(r, configure(proto::config::TaskVmax::kKind, {1, 2}), Error::kBadPayload);
    refused(r, configure(proto::config::TaskMd::kKind, {1}), Error::kBadPayload);
    refused(r, configure(uint8_t{99}, joints(1, 1, 1)), Error::kUnknownKind);
    refused(r, configure(proto::config::Telemetry::kKind, {-1}), Error::kBadValue);
    refused(r, configure(proto::config::Telemetry::kKind, {INT32_MIN}), Error::kBadValue);
    refused(r, stop(2), Error::kBadValue);
    refused(r, stop(255), Error::kBadValue);
    // Messages that are not commands.
    Message sensor = command(MsgType::kSensor), telemetry = command(MsgType::kTelemetry);
    sensor.sensor.n = telemetry.telemetry.n = 3;
    refused(r, sensor, Error::kUnknownKind);
    refused(r, telemetry, Error::kUnknownKind);
    refused(r, command(MsgType::kAck), Error::kUnknownKind);
}

// Attacks that only IDLE / STOPPED can see (RUN refuses them by state first).
void idle_attacks(Rig& r) {
    // Negative or saturated ("NaN-like": Q16 has no NaN, INT32_MIN is the most
    // negative raw) gains are staged, then refused when applied. A gain of 0
    // is valid by design (control/status.hpp: kd = 0 is P, kp = 0 pure damping).
    for (const std::vector<int32_t>& bad : {joints(-1, 100, 100), {raw(100), -1, raw(100)}, {raw(100), raw(100), INT32_MIN}}) {
        r.ack(configure(proto::config::Kp::kKind, bad));
        refused(r, configure(proto::config::Controller::kKind, {2, 0, 0}), Error::kBadGain);
    }
    r.ack(configure(proto::config::Kp::kKind, joints(100, 100, 100)));  // restaged: the twin's value again
    refused(r, configure(proto::config::Controller::kKind, {9, 0, 0}), Error::kUnknownKind);
    refused(r, configure(proto::config::Controller::kKind, {256, 0, 0}), Error::kBadValue);
    refused(r, configure(proto::config::Controller::kKind, {-1, 0, 0}), Error::kBadValue);
    refused(r, configure(proto::config::Controller::kKind, {2, 0}), Error::kBadPayload);
    refused(r, configure(proto::config::Encoders::kKind, {0, 1 << 20, 1 << 20}), Error::kBadValue);
    refused(r, configure(proto::config::Encoders::kKind, {INT32_MIN, 1 << 20, 1 << 20}), Error::kBadValue);
    refused(r, configure(proto::config::Encoders::kKind, {1 << 20}), Error::kBadPayload);
    refused(r, configure(proto::config::Sensors::kKind, {2, raw(100)}), Error::kBadValue);        // mode 0 or 1
    refused(r, configure(proto::config::Sensors::kKind, {0, 0}), Error::kBadValue);               // cutoff 0
    refused(r, configure(proto::config::Sensors::kKind, {0, INT32_MIN}), Error::kBadValue);       // cutoff < 0
    refused(r, configure(proto::config::Sensors::kKind, {0, raw(500)}), Error::kBadValue);        // at Nyquist
    // Trajectories: unknown kind and profile, a duration of 0 where one is required, negative ticks.
    refused(r, trajectory(uint8_t{99}, {}), Error::kUnknownKind);
    refused(r, joint_move(0.1, 0.1, 0.1, -1), Error::kBadValue);
    refused(r, joint_move(0.1, 0.1, 0.1, INT32_MIN), Error::kBadValue);
    Message bad_profile = joint_move(0.1, 0.1, 0.1);
    bad_profile.trajectory.params.values[0] = 4;
    refused(r, bad_profile, Error::kBadValue);
    refused(r, trajectory(proto::trajectory::Hold::kKind, {raw(0.1), raw(0.1)}), Error::kBadPayload);  // wrong count
    refused(r, trajectory(proto::trajectory::Line::kKind, {0, 100, 0, raw(1), 0, 0}), Error::kBadPayload);
    refused(r, trajectory(proto::trajectory::WaypointsEnd::kKind, {1}), Error::kBadPayload);
    const std::vector<int32_t> line0 = {2, 0, 0, raw(1), raw(0.5), raw(0), raw(0.5)};  // duration 0
    refused(r, trajectory(proto::trajectory::Line::kKind, line0), Error::kBadValue);
    std::vector<int32_t> circle0 = {2, 0, 0, raw(1), raw(0.1), 0, 0, 0, 0, 0, raw(1)};
    refused(r, trajectory(proto::trajectory::Circle::kKind, circle0), Error::kBadValue);
    refused(r, trajectory(proto::trajectory::Line::kKind, {3, 100, 0, raw(1), 0, 0, 0}), Error::kBadValue);  // no s-curve path
    refused(r, trajectory(proto::trajectory::Sinusoid::kKind, {0, 0, 0, raw(0.1), raw(0.1), raw(0.1), raw(-1), raw(1), raw(1), 0, 0, 0}),
            Error::kBadValue);  // negative frequency
    refused(r, trajectory(proto::trajectory::StartDelay::kKind, {-5}), Error::kBadValue);
    refused(r, trajectory(proto::trajectory::Waypoint::kKind, {0, 100, 0, 0, 0}), Error::kBadValue);  // no WAYPOINTS_BEGIN
    refused(r, trajectory(proto::trajectory::WaypointsEnd::kKind, {}), Error::kBadValue);             // nothing staged
    refused(r, stop(0), Error::kBadState);                                             // not running
}

// Attacks that only RUN sees: no reconfiguration, no new trajectory, no START or RESET.
void run_attacks(Rig& r) {
    refused(r, configure(proto::config::Controller::kKind, {3, 0, 0}), Error::kBadState);
    refused(r, configure(proto::config::Encoders::kKind, {1 << 20, 1 << 20, 1 << 20}), Error::kBadState);
    refused(r, configure(proto::config::Sensors::kKind, {1, raw(100)}), Error::kBadState);
    refused(r, trajectory(proto::trajectory::Hold::kKind, joints(0, 0, 0)), Error::kBadState);
    refused(r, joint_move(1, 1, 1), Error::kBadState);
    refused(r, trajectory(proto::trajectory::StartDelay::kKind, {10}), Error::kBadState);
    refused(r, command(MsgType::kStart), Error::kBadState);
    refused(r, command(MsgType::kReset), Error::kBadState);
    // Staging a gain while running is accepted, and only staged: the running controller keeps its gains.
    r.ack(configure(proto::config::Kp::kKind, joints(900, 900, 900)));
}

void test_refused_commands_change_nothing(void**) {
    Rig a, b;  // a gets the hostile traffic, b (its twin) only the good commands
    configure_pd(a);
    configure_pd(b);
    frame_attacks(a);
    command_attacks(a);
    idle_attacks(a);
    assert_int_equal(static_cast<int>(a.app.state()), static_cast<int>(State::kIdle));
    a.ack(command(MsgType::kStart));
    b.ack(command(MsgType::kStart));
    int compared = 0;
    for (int k = 0; k < 700; ++k) {
        a.step();
        b.step();
        if (k == 100) {  // mid-move
            frame_attacks(a);
            command_attacks(a);
            run_attacks(a);
        }
        assert_true(same(a.snapshot(), b.snapshot()));
        ++compared;
    }
    assert_true(std::fabs(a.plant.position(0) - 0.3) < 0.05);  // it did move: the comparison is not of two idle arms
    a.ack(stop(0));
    b.ack(stop(0));
    refused(a, stop(0), Error::kBadState);
    frame_attacks(a);
    command_attacks(a);
    a.step();
    b.step();
    assert_true(same(a.snapshot(), b.snapshot()));
    const proto::EndpointCounters& c = a.fw.counters();
    std::printf("# twin telemetry identical over %d ticks; endpoint refused %u frames (crc %u, version %u, length %u, "
                "type %u, payload %u, truncated %u, overrun %u, cobs %u), delivered %u\n",
                compared, c.rx_rejected, c.rx_bad_crc, c.rx_wrong_version, c.rx_wrong_length, c.rx_unknown_type,
                c.rx_bad_payload, c.rx_truncated, c.rx_overrun, c.rx_cobs, c.rx_messages);
    assert_int_equal(c.rx_rejected, 3 * 14);  // three rounds of frame_attacks
}

// Commands sent back to back, without waiting, with a bad frame among them:
// each is answered in order (nothing dropped, nothing answered twice). The
// application handles a command as it arrives, so there is no command queue
// to fill: the endpoint holds one frame, the link the rest.
void test_burst_answered_in_order(void**) {
    Rig r;
    Bytes burst;
    std::vector<uint16_t> seqs;
    const Message cmds[] = {configure(proto::config::Kp::kKind, joints(50, 50, 50)), configure(proto::config::Kd::kKind, joints(5, 5, 5)),
                            configure(proto::config::Controller::kKind, {2, 0, 0}), joint_move(0.1, 0.2, 0.3),
                            command(MsgType::kReset), command(MsgType::kStart)};
    for (int i = 0; i < 6; ++i) {
        seqs.push_back(r.host.next_tx_seq());
        const Bytes f = r.encode(cmds[i]);
        burst.insert(burst.end(), f.begin(), f.end());
        if (i == 2) {  // a corrupted frame in the middle of the burst
            const Bytes bad = frame_bytes(proto::kProtocolVersion, uint8_t(MsgType::kStart), 999, 0, {}, 0x0F0F);
            burst.insert(burst.end(), bad.begin(), bad.end());
        }
    }
    const std::vector<Message> rep = r.deliver(burst);
    assert_int_equal(rep.size(), 7);
    for (int i = 0, j = 0; i < 7; ++i) {
        if (i == 3) {
            assert_int_equal(static_cast<int>(rep[i].type), static_cast<int>(MsgType::kNack));
            assert_int_equal(rep[i].nack.error, code(Error::kBadCrc));
            continue;
        }
        assert_int_equal(static_cast<int>(rep[i].type), static_cast<int>(MsgType::kAck));
        assert_int_equal(rep[i].ack.acked_seq, seqs[static_cast<std::size_t>(j++)]);
    }
    assert_int_equal(static_cast<int>(r.app.state()), static_cast<int>(State::kRun));
    // The replies themselves are numbered without a gap.
    assert_int_equal(r.host.rx_seq().gaps(), 0);
    assert_int_equal(r.host.rx_seq().duplicates(), 0);
}

// The waypoint list is the one fixed-capacity store of commands: the point
// after the last slot is refused (BAD_VALUE: retrying cannot help, unlike
// BUSY), the points already staged are kept and still plan.
void test_full_waypoint_list_refused_and_kept(void**) {
    Rig r;
    r.ack(configure(proto::config::Kp::kKind, joints(100, 100, 100)));
    r.ack(configure(proto::config::Kd::kKind, joints(20, 20, 20)));
    r.ack(configure(proto::config::Controller::kKind, {2, 0, 0}));
    std::vector<int32_t> begin = {2, 0};
    for (int k = 0; k < 9; ++k) begin.push_back(raw(10));
    r.ack(trajectory(proto::trajectory::WaypointsBegin::kKind, begin));
    for (int i = 1; i < 16; ++i) r.ack(trajectory(proto::trajectory::Waypoint::kKind, {0, 0, raw(0.01 * i), 0, 0}));  // points 1..15
    refused(r, trajectory(proto::trajectory::Waypoint::kKind, {0, 0, raw(0.5), 0, 0}), Error::kBadValue);
    r.ack(trajectory(proto::trajectory::WaypointsEnd::kKind, {}));
    r.ack(command(MsgType::kStart));
    for (int k = 0; k < 3000; ++k) r.step();
    // Ends at point 15 (0.15 rad), not at the refused 0.5 rad.
    assert_true(std::fabs(r.app.reference().q(0).to_double() - 0.15) < 1e-3);
}

// A START refused at planning (a move that its limits cannot reach in time)
// leaves the arm idle; the host then stages a valid move and starts.
void test_start_refused_at_planning_stays_idle(void**) {
    Rig r;
    r.ack(configure(proto::config::Kp::kKind, joints(100, 100, 100)));
    r.ack(configure(proto::config::Controller::kKind, {2, 0, 0}));
    std::vector<int32_t> v = {0, 10, raw(1), raw(1), raw(1)};  // 10 ticks for 1 rad at 1 rad/s
    for (int k = 0; k < 9; ++k) v.push_back(raw(1));
    r.ack(trajectory(proto::trajectory::JointMove::kKind, v));
    refused(r, command(MsgType::kStart), Error::kInfeasibleMove);
    assert_true(r.plant.position(0) == 0.0);
    r.step();
    assert_true(r.app.tau_raw()[0] == 0 && r.app.tau_raw()[1] == 0 && r.app.tau_raw()[2] == 0);
    r.ack(joint_move(0.1, 0.1, 0.1));
    r.ack(command(MsgType::kStart));
}

// Telemetry over the wire: a frame lost on the link is a gap at the host
// (counted with the number lost), a frame seen twice is a dropped repeat.
void test_telemetry_gap_reported_by_host(void**) {
    Rig r;
    r.ack(configure(proto::config::Telemetry::kKind, {1}));
    int delivered = 0;
    for (int k = 0; k < 20; ++k) {
        r.step();
        Message t = r.snapshot();
        const std::size_t n = r.fw.encode_next(&t);
        assert_true(n > 0);
        const Bytes wire(r.fw.tx_data(), r.fw.tx_data() + n);
        const int copies = k == 7 || k == 8 ? 0 : (k == 12 ? 2 : 1);  // ticks 7, 8 lost; tick 12 twice
        for (int c = 0; c < copies; ++c) {
            for (uint8_t byte : wire) {
                Message got;
                const proto::RxEvent ev = r.host.feed(byte, &got);
                if (ev == proto::RxEvent::kMessage) {
                    ++delivered;
                    assert_int_equal(static_cast<int>(got.type), static_cast<int>(MsgType::kTelemetry));
                    const bool gap = r.host.seq_event() == proto::SeqEvent::kGap;
                    assert_true(gap == (k == 9));  // the host sees the loss at the next frame
                } else if (ev == proto::RxEvent::kRepeat) {
                    assert_int_equal(k, 12);
                }
            }
        }
    }
    assert_int_equal(delivered, 18);
    assert_int_equal(r.host.rx_seq().gaps(), 1);
    assert_int_equal(r.host.rx_seq().lost(), 2);
    assert_int_equal(r.host.rx_seq().duplicates(), 1);
}

// --- parameters outside the robot's limits ---------------------------------
// A trajectory outside the joint limits (rrr3: +-2 pi) should be refused
// with BAD_VALUE when staged (HOLD, JOINT_MOVE).
void test_trajectory_outside_joint_limits(void**) {
    Rig r;
    refused(r, trajectory(proto::trajectory::Hold::kKind, joints(10, 0, 0)), Error::kBadValue);
    refused(r, joint_move(0, -7, 0), Error::kBadValue);
}

// Joint-move limits of 0 (or negative) are non-positive parameters: they
// should be refused when staged, not only at START (the staged move has by
// then replaced the previous, valid one).
void test_nonpositive_move_limits(void**) {
    Rig r;
    std::vector<int32_t> v = {2, 0, raw(0.1), raw(0.1), raw(0.1)};
    for (int k = 0; k < 9; ++k) v.push_back(k < 3 ? 0 : raw(1));  // vmax = 0
    refused(r, trajectory(proto::trajectory::JointMove::kKind, v), Error::kLimitOutOfRange);
}

// An effort limit above the robot's (rrr3 joint 1: 9000 N m, from its URDF)
// is refused (found by fuzz_command: it was ACKed, and the controller then
// commanded 17612 N m on joint 1).
void test_effort_limit_above_robot(void**) {
    Rig r;
    const int32_t above = robots::rrr3::kParamsQ16.joints[0].tau_max.raw() + raw(1);
    r.ack(configure(proto::config::Kp::kKind, joints(100, 100, 100)));
    const int staged = r.send(configure(proto::config::TauMax::kKind, {above, raw(1), raw(1)}));
    const int applied = staged == -1 ? r.send(configure(proto::config::Controller::kKind, {2, 0, 0})) : staged;
    assert_int_equal(applied, code(Error::kLimitOutOfRange));
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_refused_commands_change_nothing),
        cmocka_unit_test(test_burst_answered_in_order),
        cmocka_unit_test(test_full_waypoint_list_refused_and_kept),
        cmocka_unit_test(test_start_refused_at_planning_stays_idle),
        cmocka_unit_test(test_telemetry_gap_reported_by_host),
        cmocka_unit_test(test_trajectory_outside_joint_limits),
        cmocka_unit_test(test_nonpositive_move_limits),
        cmocka_unit_test(test_effort_limit_above_robot),
    };
    return cmocka_run_group_tests_name("hostile input: command frames into the application", tests, nullptr, nullptr);
}
