// libFuzzer harness for the firmware's command path as the image runs it:
// wire bytes -> the control loop (app/control_loop.hpp: COBS decoder, frame
// check, payload parse, SENSOR handling, Application<q16, 3>::handle for
// rrr3, STATUS) -> the replies, decoded by a host endpoint, with lockstep
// ticks in between (SENSOR frames of a unit-inertia plant, whose torques the
// ACTUATOR answers drive).
//
// The first input byte picks the mode:
//   even: framed. The rest is records [type][len][len payload bytes], each
//         framed by the harness with a correct header, sequence number and
//         CRC, so mutations reach the command dispatcher and the SENSOR
//         handling instead of dying at the CRC check. A record's type byte
//         goes on the wire as is.
//   odd:  raw. The rest is fed to the loop's link as bytes.
// Every 8th record (or 64 raw bytes) the plant ticks 3 times.
//
// Aborts (a finding) if: a frame gets no reply, or a reply cannot be
// decoded; a reply is not one the loop sends (ACK, NACK, HELLO, ACTUATOR,
// TELEMETRY, STATUS_REPORT); a NACK carries an error outside
// proto/error.hpp; a state is outside the State enum; an ACTUATOR torque
// leaves the robot's effort limit (once, the application took a TAU_MAX
// above it and commanded up to it); or ASan/UBSan fire.
// tests/fuzz/README.md: building, running, replaying.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "app/control_loop.hpp"
#include "app/lockstep_board.hpp"
#include "fx/eigen.hpp"
#include "proto/cobs.hpp"
#include "proto/crc16.hpp"
#include "proto/endpoint.hpp"
#include "proto/frame.hpp"
#include "robots/rrr3.gen.hpp"
#include "sil/fake_plant.hpp"
#include "sil/sil.hpp"
#include "host/runner/mailbox_backend.hpp"

namespace {

using namespace tauq;

[[noreturn]] void finding(const char* what, int value) {
    std::fprintf(stderr, "fuzz_command: %s (%d)\n", what, value);
    std::abort();
}

bool known_error(uint8_t e) {
    switch (static_cast<proto::Error>(e)) {
        case proto::Error::kNone:
        case proto::Error::kOverrun:
        case proto::Error::kCobsCode:
        case proto::Error::kCobsZero:
        case proto::Error::kNonCanonical:
        case proto::Error::kTruncated:
        case proto::Error::kBadCrc:
        case proto::Error::kWrongVersion:
        case proto::Error::kWrongLength:
        case proto::Error::kUnknownType:
        case proto::Error::kBadPayload:
        case proto::Error::kBadState:
        case proto::Error::kBadValue:
        case proto::Error::kBusy:
        case proto::Error::kUnknownKind:
        case proto::Error::kStaleSample:
        case proto::Error::kInfeasibleMove:
        case proto::Error::kBadGain:
        case proto::Error::kLimitOutOfRange: return true;
    }
    return false;
}


int32_t robot_limit(int i) { return robots::rrr3::kParamsQ16.joints[i].tau_max.raw(); }

using runner::MailboxBackend;


struct Link final : hal::sil::Link {
    uint8_t buf[1 << 12];
    std::size_t len = 0, pos = 0;
    std::vector<uint8_t> out;
    std::size_t read(uint8_t* b, std::size_t cap) override {
        const std::size_t n = cap < len - pos ? cap : len - pos;
        std::memcpy(b, buf + pos, n);
        pos += n;
        if (pos == len) pos = len = 0;
        return n;
    }
    std::size_t write(const uint8_t* d, std::size_t n) override {
        out.insert(out.end(), d, d + n);
        return n;
    }
};

struct Firmware {
    hal::sil::FakePlant plant{3, (1 << 20) / 6.283185307179586, 1e-3};
    MailboxBackend mailbox{3};
    app::LockstepBoard board{mailbox.box};
    Link link;
    proto::Endpoint ep, host;
    app::ControlLoop<fx::q16, 3, app::LockstepBoard> loop{robots::rrr3::kParamsQ16, 3, ep, board};
    uint16_t seq = 0;        // the host's sequence numbers (records and the harness's SENSOR frames)
    uint32_t sensor_tick = 0;
    int32_t tau[3] = {};     // the last ACTUATOR torques, driving the plant

    Firmware() {
        hal::sil::bind(&mailbox);
        hal::sil::bind_link(&link);
    }
    ~Firmware() {
        hal::sil::bind(nullptr);
        hal::sil::bind_link(nullptr);
    }

    // Bytes to the loop; the loop runs dry and every reply is checked.
    void feed(const uint8_t* bytes, std::size_t n) {
        for (std::size_t i = 0; i < n; ++i) {
            if (link.len == sizeof link.buf) run();
            link.buf[link.len++] = bytes[i];
        }
        run();
    }
    void run() {
        while (loop.poll()) {
        }
        proto::Message m;
        for (uint8_t b : link.out) {
            std::memset(static_cast<void*>(&m), 0, sizeof m);
            const proto::RxEvent ev = host.feed(b, &m);
            if (ev == proto::RxEvent::kRejected) finding("a reply the host cannot decode", static_cast<int>(host.rx_error()));
            if (ev == proto::RxEvent::kMessage) check(m);
        }
        link.out.clear();
    }
    void check(const proto::Message& m) {
        switch (m.type) {
            case proto::MsgType::kAck:
            case proto::MsgType::kHello:
            case proto::MsgType::kTelemetry:
            case proto::MsgType::kStatusReport: break;
            case proto::MsgType::kNack:
                if (!known_error(m.nack.error)) finding("NACK with an unknown error code", m.nack.error);
                break;
            case proto::MsgType::kActuator:
                if (m.actuator.state > static_cast<uint8_t>(app::State::kFault)) finding("state outside the enum", m.actuator.state);
                for (int i = 0; i < 3; ++i) {
                    const int32_t t = m.actuator.tau[i];
                    if (t > robot_limit(i) || t < -robot_limit(i)) finding("torque beyond the effort limit", t);
                    tau[i] = t;
                }
                break;
            default: finding("reply of an unexpected type", static_cast<int>(m.type));
        }
    }
    // Three lockstep ticks: the plant's counts in SENSOR frames, its torques from ACTUATOR.
    void ticks() {
        for (int k = 0; k < 3; ++k) {
            proto::Message s;
            std::memset(static_cast<void*>(&s), 0, sizeof s);
            s.type = proto::MsgType::kSensor;
            s.sensor.tick = sensor_tick++;
            s.sensor.n = 3;
            plant.read_encoders(s.sensor.counts, 3);
            s.seq = seq++;
            uint8_t wire[proto::kMaxWireFrame];
            const std::size_t n = proto::encode_message(s, wire, sizeof wire);
            if (n == 0) finding("harness: SENSOR cannot be encoded", 0);
            feed(wire, n);
            plant.apply_torques(tau, 3);
            plant.step();
        }
    }
};

// One record as a wire frame with a correct header and CRC.
void send_framed(Firmware& fw, uint8_t type, const uint8_t* payload, std::size_t len) {
    const uint16_t seq = fw.seq++;
    uint8_t raw[proto::kMaxRawFrame];
    raw[0] = proto::kProtocolVersion;
    raw[1] = type;
    raw[2] = static_cast<uint8_t>(seq & 0xFF);
    raw[3] = static_cast<uint8_t>(seq >> 8);
    raw[4] = static_cast<uint8_t>(len & 0xFF);
    raw[5] = static_cast<uint8_t>(len >> 8);
    std::memcpy(raw + proto::kHeaderSize, payload, len);
    const uint16_t crc = proto::crc16(raw, proto::kHeaderSize + len);
    raw[proto::kHeaderSize + len] = static_cast<uint8_t>(crc & 0xFF);
    raw[proto::kHeaderSize + len + 1] = static_cast<uint8_t>(crc >> 8);
    uint8_t wire[proto::kMaxWireFrame];
    const std::size_t n = proto::cobs_encode(raw, proto::kHeaderSize + len + proto::kCrcSize, wire, sizeof wire);
    if (n == 0) finding("harness: cobs_encode failed", static_cast<int>(len));
    wire[n] = 0;
    fw.feed(wire, n + 1);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    Firmware fw;
    fw.ticks();  // before HELLO: NACKed bad state
    proto::Message hello;
    std::memset(static_cast<void*>(&hello), 0, sizeof hello);
    hello.type = proto::MsgType::kHello;
    hello.hello = {proto::kProtocolVersion, 3, 1000, 0};
    hello.seq = fw.seq++;
    uint8_t wire[proto::kMaxWireFrame];
    fw.feed(wire, proto::encode_message(hello, wire, sizeof wire));
    fw.ticks();
    if ((data[0] & 1) == 0) {
        std::size_t at = 1;
        int records = 0;
        while (at + 2 <= size) {
            const uint8_t type = data[at];
            std::size_t len = data[at + 1];
            at += 2;
            if (len > proto::kMaxPayload) len = proto::kMaxPayload;
            if (len > size - at) len = size - at;
            send_framed(fw, type, data + at, len);
            at += len;
            if (++records % 8 == 0) fw.ticks();
        }
    } else {
        for (std::size_t i = 1; i < size; ++i) {
            fw.feed(data + i, 1);
            if (i % 64 == 0) fw.ticks();
        }
        const uint8_t end = 0;
        fw.feed(&end, 1);
    }
    fw.ticks();
    return 0;
}

#ifdef TAUQ_FUZZ_MAIN
// Without libFuzzer (g++): runs each file named on the command line once.
int main(int argc, char** argv) {
    LLVMFuzzerInitialize(nullptr, nullptr);
    static uint8_t data[1 << 16];
    for (int a = 1; a < argc; ++a) {
        std::FILE* f = std::fopen(argv[a], "rb");
        if (!f) {
            std::fprintf(stderr, "fuzz_command: cannot open %s\n", argv[a]);
            return 2;
        }
        const std::size_t n = std::fread(data, 1, sizeof data, f);
        std::fclose(f);
        LLVMFuzzerTestOneInput(data, n);
    }
    std::printf("fuzz_command: %d input(s) ok\n", argc - 1);
    return 0;
}
#endif
