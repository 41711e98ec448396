// libFuzzer harness for the firmware's command path: wire bytes -> COBS
// decoder -> frame check -> payload parse -> Application<q16, 3>::handle
// (rrr3) -> reply, with control ticks in between (a unit-inertia plant
// behind the SIL HAL), as the SIL runner and a board's main loop run it.
//
// The first input byte picks the mode:
//   even: framed. The rest is records [type][len][len payload bytes], each
//         framed by the harness with a correct header, sequence number and
//         CRC, so mutations reach the command dispatcher instead of dying at
//         the CRC check. A record's type byte goes on the wire as is.
//   odd:  raw. The rest is fed to the firmware endpoint as link bytes.
// Every 8th record (or 64 raw bytes) the application ticks 3 times.
//
// Aborts (a finding) if: a frame event gets no reply, or one that cannot be
// encoded; a reply is neither ACK, NACK nor HELLO; a NACK carries an error
// outside proto/error.hpp; the application reports a state outside the
// State enum; a torque leaves the robot's effort limit; or ASan/UBSan fire.
// A TAU_MAX above the robot's effort limit that is ACKed is itself a finding
// (the application once took it and commanded up to it).
// tests/fuzz/README.md: building, running, replaying.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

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
        case proto::Error::kStaleSample: return true;
    }
    return false;
}


int32_t robot_limit(int i) { return robots::rrr3::kParamsQ16.joints[i].tau_max.raw(); }

struct Firmware {
    hal::sil::FakePlant plant{3, (1 << 20) / 6.283185307179586, 1e-3};
    app::Application<fx::q16, 3> app{robots::rrr3::kParamsQ16, 1000, 3};
    proto::Endpoint ep;
    int32_t limit[3] = {robot_limit(0), robot_limit(1), robot_limit(2)};  // what the torques are held to
    int32_t staged_limit[3] = {robot_limit(0), robot_limit(1), robot_limit(2)};

    // A TAU_MAX above the robot's limit must be refused; one that is ACKed is a finding.
    void note_effort_limit(const proto::Message& in, const proto::Message& reply) {
        if (in.type == proto::MsgType::kConfigure && reply.type == proto::MsgType::kAck &&
            in.configure.params.kind == static_cast<uint8_t>(app::ConfigItem::kTauMax)) {
            for (int i = 0; i < 3; ++i) {
                const int32_t v = in.configure.params.values[i];
                if (v > robot_limit(i)) finding("TAU_MAX above the robot's effort limit ACKed", v);
                staged_limit[i] = v > robot_limit(i) ? v : robot_limit(i);
            }
        }
        if (in.type == proto::MsgType::kConfigure && reply.type == proto::MsgType::kAck &&
            in.configure.params.kind == static_cast<uint8_t>(app::ConfigItem::kController))
            for (int i = 0; i < 3; ++i) limit[i] = staged_limit[i];  // applied with the controller
    }

    void feed(uint8_t byte) {
        proto::Message in, reply;
        std::memset(static_cast<void*>(&in), 0, sizeof in);
        std::memset(static_cast<void*>(&reply), 0, sizeof reply);
        const proto::RxEvent ev = ep.feed(byte, &in);
        if (ev == proto::RxEvent::kMessage) {
            app.handle(in, &reply);
            note_effort_limit(in, reply);
        } else if (ev == proto::RxEvent::kRejected)
            proto::nack_rejected(ep, in, &reply);
        else
            return;
        if (reply.type != proto::MsgType::kAck && reply.type != proto::MsgType::kNack &&
            reply.type != proto::MsgType::kHello)
            finding("reply of an unexpected type", static_cast<int>(reply.type));
        if (reply.type == proto::MsgType::kNack && !known_error(reply.nack.error))
            finding("NACK with an unknown error code", reply.nack.error);
        if (ep.encode_next(&reply) == 0) finding("reply cannot be encoded", static_cast<int>(reply.type));
    }
    void ticks() {
        for (int k = 0; k < 3; ++k) {
            app.tick();
            plant.step();
            const auto s = static_cast<uint8_t>(app.state());
            if (s > static_cast<uint8_t>(app::State::kFault)) finding("state outside the enum", s);
            for (int i = 0; i < 3; ++i) {
                const int32_t t = app.tau_raw()[i];
                if (t > limit[i] || t < -limit[i]) finding("torque beyond the effort limit", t);
            }
        }
    }
};

// One record as a wire frame with a correct header and CRC.
void send_framed(Firmware& fw, uint8_t type, uint16_t seq, const uint8_t* payload, std::size_t len) {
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
    for (std::size_t i = 0; i < n; ++i) fw.feed(wire[i]);
    fw.feed(0);
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    Firmware fw;
    hal::sil::bind(&fw.plant);
    fw.ticks();
    if ((data[0] & 1) == 0) {
        std::size_t at = 1;
        uint16_t seq = 0;
        int records = 0;
        while (at + 2 <= size) {
            const uint8_t type = data[at];
            std::size_t len = data[at + 1];
            at += 2;
            if (len > proto::kMaxPayload) len = proto::kMaxPayload;
            if (len > size - at) len = size - at;
            send_framed(fw, type, seq++, data + at, len);
            at += len;
            if (++records % 8 == 0) fw.ticks();
        }
    } else {
        for (std::size_t i = 1; i < size; ++i) {
            fw.feed(data[i]);
            if (i % 64 == 0) fw.ticks();
        }
        fw.feed(0);
    }
    fw.ticks();
    hal::sil::bind(nullptr);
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
