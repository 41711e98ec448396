// The control loop (app/control_loop.hpp) that the target image and the SIL
// session run, on the host (and under ASan/UBSan): frames in through a
// byte link, answers decoded by a host endpoint. HELLO creates the
// application (nothing before it but NACK bad state); every SENSOR sample
// ticks once and is answered ACTUATOR + TELEMETRY echoing its seq; a sample
// that does not advance is NACKed 0x44 and runs no tick; lost samples are
// counted and a gap beyond the comm timeout latches comm_loss; a tick over
// the board's deadline latches deadline; a corrupted frame is
// NACKed with its frame error; the power stage and brake travel in
// ACTUATOR flags; STATUS reports every counter. Free-running (CONFIGURE
// timing 1): SENSOR frames only replace the waiting sample, each timer period
// ticks once on the newest (the stale flag when none came), whole periods
// without a tick latch deadline, periods without a sample beyond the comm
// timeout latch comm_loss, and a board without a timer refuses the mode.
#include <cstring>
#include <vector>

#include "app/control_loop.hpp"
#include "app/lockstep_board.hpp"
#include "fx/eigen.hpp"
#include "proto/configure_items.hpp"
#include "robots/rrr3.gen.hpp"
#include "sil/sil.hpp"
#include "support/app_messages.hpp"
#include "support/cmocka.hpp"
#include "host/runner/mailbox_backend.hpp"

namespace {

using namespace tauq;
using proto::Message;
using proto::MsgType;

// The lockstep board (app/lockstep_board.hpp) with a tick cost, a deadline and a stack depth.
struct TestBoard : app::LockstepBoard {
    bool late = false;  // every tick overruns its period
    int starts = 0;
    uint32_t started_rate = 0;
    void start(uint32_t rate) { ++starts, started_rate = rate; }
    template <typename F>
    uint32_t timed(F&& f) {
        f();
        return late ? 5000u : 7u;
    }
    bool over_deadline(uint32_t counts) const { return counts > 1000; }
    uint16_t tick_cost(uint32_t counts) const { return static_cast<uint16_t>(counts); }
    uint32_t stack_bytes() const { return 1234; }
    // A periodic timer the test advances by hand.
    bool has_timer = true;
    uint32_t periods = 0, timer_rate = 0;
    bool start_timer(uint32_t rate) {
        timer_rate = rate;
        return has_timer;
    }
    uint32_t timer_periods() const { return periods; }
};

struct Pipe final : hal::sil::Link {
    std::vector<uint8_t> to_fw, to_host;
    std::size_t read(uint8_t* buf, std::size_t cap) override {
        const std::size_t n = cap < to_fw.size() ? cap : to_fw.size();
        std::memcpy(buf, to_fw.data(), n);
        to_fw.erase(to_fw.begin(), to_fw.begin() + static_cast<std::ptrdiff_t>(n));
        return n;
    }
    std::size_t write(const uint8_t* d, std::size_t n) override {
        to_host.insert(to_host.end(), d, d + n);
        return n;
    }
};

struct Rig {
    runner::MailboxBackend mailbox{3};
    TestBoard board{{mailbox.box}};
    Pipe pipe;
    proto::Endpoint fw, host;
    app::ControlLoop<fx::q16, 3, TestBoard> loop{robots::rrr3::kParamsQ16, 0xABCD, fw, board};
    uint32_t tick = 0;
    Rig() {
        hal::sil::bind(&mailbox);
        hal::sil::bind_link(&pipe);
        hal::sil::set_tick_hz(1000);
    }
    ~Rig() {
        hal::sil::bind(nullptr);
        hal::sil::bind_link(nullptr);
    }
    // Sends m (numbered by the host endpoint), runs the loop dry, returns the answers.
    std::vector<Message> send(Message m) { return send_bytes(frame(m)); }
    std::vector<uint8_t> frame(Message m) {
        const std::size_t n = host.encode_next(&m);
        assert_true(n > 0);
        return std::vector<uint8_t>(host.tx_data(), host.tx_data() + n);
    }
    std::vector<Message> send_bytes(const std::vector<uint8_t>& bytes) {
        pipe.to_fw.insert(pipe.to_fw.end(), bytes.begin(), bytes.end());
        while (loop.poll()) {
        }
        std::vector<Message> out;
        Message in{};
        for (uint8_t b : pipe.to_host)
            if (host.feed(b, &in) == proto::RxEvent::kMessage) out.push_back(in);
        pipe.to_host.clear();
        return out;
    }
    Message sensor(uint32_t t) {
        Message m = test::command(MsgType::kSensor);
        m.sensor.tick = t;
        m.sensor.n = 3;
        return m;
    }
    Message hello() {
        Message m = test::command(MsgType::kHello);
        m.hello = {proto::kProtocolVersion, 3, 1000, 0};
        return m;
    }
    Message timing(int32_t mode) {
        Message m = test::command(MsgType::kConfigure);
        assert_true(proto::encode_item(proto::config::Timing{mode}, 3, &m.configure.params));
        return m;
    }
    // The timer's next period, and the loop's answers to it.
    std::vector<Message> period(uint32_t n = 1) {
        board.periods += n;
        return send_bytes({});
    }
    proto::StatusReport status() {
        const std::vector<Message> r = send(test::command(MsgType::kStatus));
        assert_int_equal(r.size(), 1);
        assert_int_equal(static_cast<int>(r[0].type), static_cast<int>(MsgType::kStatusReport));
        return r[0].status;
    }
};

void test_hello_creates_the_application(void**) {
    Rig r;
    std::vector<Message> a = r.send(r.sensor(0));
    assert_int_equal(a.size(), 1);
    assert_int_equal(static_cast<int>(a[0].type), static_cast<int>(MsgType::kNack));
    assert_int_equal(a[0].nack.error, static_cast<int>(proto::Error::kBadState));
    assert_null(r.loop.app());
    a = r.send(r.hello());
    assert_int_equal(a.size(), 1);
    assert_int_equal(static_cast<int>(a[0].type), static_cast<int>(MsgType::kHello));
    assert_int_equal(a[0].hello.protocol_version, proto::kProtocolVersion);
    assert_int_equal(a[0].hello.dof, 3);
    assert_int_equal(a[0].hello.tick_hz, 1000);
    assert_int_equal(a[0].hello.robot_id, 0xABCD);
    assert_non_null(r.loop.app());
    r.send(r.hello());  // a second HELLO answers, creates nothing new
    assert_int_equal(r.board.starts, 1);
    assert_int_equal(r.board.started_rate, 1000);
}

void test_samples_stale_and_lost(void**) {
    Rig r;
    r.send(r.hello());
    const std::vector<uint8_t> s0 = r.frame(r.sensor(0));
    const uint16_t seq0 = r.host.next_tx_seq() - 1;
    std::vector<Message> a = r.send_bytes(s0);
    assert_int_equal(a.size(), 2);
    assert_int_equal(static_cast<int>(a[0].type), static_cast<int>(MsgType::kActuator));
    assert_int_equal(a[0].actuator.echoed_seq, seq0);
    assert_int_equal(a[0].actuator.n, 3);
    assert_int_equal(a[0].actuator.tick_cost, 7);
    assert_int_equal(a[0].actuator.state, static_cast<int>(app::State::kIdle));
    assert_true((a[0].actuator.flags & proto::kActuatorEnabled) != 0);
    assert_int_equal(static_cast<int>(a[1].type), static_cast<int>(MsgType::kTelemetry));
    a = r.send(r.sensor(0));  // did not advance: refused, no tick
    assert_int_equal(a.size(), 1);
    assert_int_equal(a[0].nack.error, static_cast<int>(proto::Error::kStaleSample));
    const uint32_t ticks = r.loop.app()->ticks();
    a = r.send(r.sensor(3));  // two samples lost on the way
    assert_int_equal(a.size(), 2);
    assert_int_equal(r.loop.app()->ticks(), ticks + 3);
    assert_int_equal(a[0].actuator.fault & app::kFaultCommLoss, 0);  // within the 5-tick comm timeout
    const proto::StatusReport s = r.status();
    assert_int_equal(s.samples, 2);
    assert_int_equal(s.samples_lost, 2);
    assert_int_equal(s.samples_stale, 1);
    assert_int_equal(s.stack_bytes, 1234);
    assert_int_equal(s.acked, 0);  // HELLO is answered HELLO, not counted as a command
    assert_int_equal(s.rx_messages, 5);  // HELLO, 3 SENSOR, STATUS
    assert_int_equal(s.seq_gaps, 0);
}

void test_comm_loss_and_deadline(void**) {
    Rig r;
    r.send(r.hello());
    r.send(r.sensor(0));
    std::vector<Message> a = r.send(r.sensor(20));  // 19 samples lost: beyond the comm timeout
    assert_true((a[0].actuator.fault & app::kFaultCommLoss) != 0);
    Rig d;
    d.send(d.hello());
    d.board.late = true;
    a = d.send(d.sensor(0));  // latched (and reported) at once; the state machine acts at the next tick
    assert_true((a[0].actuator.fault & app::kFaultDeadline) != 0);
    assert_int_equal(a[0].actuator.tick_cost, 5000);
    Rig ok;  // on time: no deadline
    ok.send(ok.hello());
    a = ok.send(ok.sensor(0));
    assert_int_equal(a[0].actuator.fault & app::kFaultDeadline, 0);
}

void test_corrupt_frame_nacked(void**) {
    Rig r;
    r.send(r.hello());
    std::vector<uint8_t> f = r.frame(r.sensor(0));
    f[f.size() / 2] ^= 0x01;
    if (f[f.size() / 2] == 0) f[f.size() / 2] = 0x55;
    const std::vector<Message> a = r.send_bytes(f);
    assert_int_equal(a.size(), 1);
    assert_int_equal(static_cast<int>(a[0].type), static_cast<int>(MsgType::kNack));
    assert_true(a[0].nack.error < 0x20);  // a frame-level error
    const proto::StatusReport s = r.status();
    assert_int_equal(s.samples, 0);
    assert_int_equal(s.rx_rejected, 1);
}

// RUN, then STOP category 0: ACTUATOR carries the open power stage and the brake.
void test_power_stage_and_brake_in_flags(void**) {
    Rig r;
    r.send(r.hello());
    r.send(r.sensor(0));
    namespace cfg = proto::config;
    const auto ack = [&](const Message& m) {
        const std::vector<Message> a = r.send(m);
        assert_int_equal(a.size(), 1);
        assert_int_equal(static_cast<int>(a[0].type), static_cast<int>(MsgType::kAck));
    };
    ack(test::block(MsgType::kConfigure, cfg::Kp::kKind, test::raws({100, 100, 100})));
    ack(test::block(MsgType::kConfigure, cfg::Kd::kKind, test::raws({10, 10, 10})));
    ack(test::block(MsgType::kConfigure, cfg::Controller::kKind, {2, 0, 0}));
    ack(test::command(MsgType::kStart));
    std::vector<Message> a = r.send(r.sensor(1));
    assert_int_equal(a[0].actuator.state, static_cast<int>(app::State::kRun));
    assert_int_equal(a[0].actuator.flags & (proto::kActuatorEnabled | proto::kActuatorBrake), proto::kActuatorEnabled);
    for (int j = 0; j < 3; ++j) assert_int_equal(a[0].actuator.tau[j], r.loop.app()->tau_raw()[j]);
    Message stop = test::command(MsgType::kStop);
    stop.stop.category = 0;
    ack(stop);
    a = r.send(r.sensor(2));
    assert_int_equal(a[0].actuator.state, static_cast<int>(app::State::kStopped));
    assert_int_equal(a[0].actuator.flags & (proto::kActuatorEnabled | proto::kActuatorBrake), proto::kActuatorBrake);
    for (int j = 0; j < 3; ++j) assert_int_equal(a[0].actuator.tau[j], 0);
    assert_int_equal(r.status().acked, 5);
}

}  // namespace

void test_free_running(void**) {
    Rig r;
    r.send(r.hello());
    std::vector<Message> a = r.send(r.timing(2));
    assert_int_equal(a.size(), 1);
    assert_int_equal(a[0].nack.error, static_cast<int>(proto::Error::kBadValue));
    a = r.send(r.timing(1));
    assert_int_equal(static_cast<int>(a[0].type), static_cast<int>(MsgType::kAck));
    assert_int_equal(r.board.timer_rate, 1000);
    assert_int_equal(static_cast<int>(r.loop.timing()), static_cast<int>(app::Timing::kArmed));
    assert_int_equal(r.period().size(), 0);  // armed: the first sample starts the periods
    assert_int_equal(r.send(r.sensor(0)).size(), 0);  // no tick on arrival
    assert_int_equal(static_cast<int>(r.loop.timing()), static_cast<int>(app::Timing::kFreeRunning));
    assert_int_equal(r.send(r.sensor(1)).size(), 0);
    const uint16_t seq1 = r.host.next_tx_seq() - 1;
    a = r.period();  // ticks on the newest sample (1), sample 0 was superseded
    assert_int_equal(a.size(), 2);
    assert_int_equal(static_cast<int>(a[0].type), static_cast<int>(MsgType::kActuator));
    assert_int_equal(a[0].actuator.echoed_seq, seq1);
    assert_int_equal(a[0].actuator.flags & proto::kActuatorStaleSample, 0);
    assert_int_equal(static_cast<int>(a[1].type), static_cast<int>(MsgType::kTelemetry));
    assert_int_equal(r.loop.app()->ticks(), 1);
    assert_int_equal(r.period().size(), 2);
    a = r.period();  // no new sample: the same one again, flagged
    assert_int_equal(a[0].actuator.echoed_seq, seq1);
    assert_true((a[0].actuator.flags & proto::kActuatorStaleSample) != 0);
    assert_int_equal(a[0].actuator.fault, 0);
    a = r.period(3);  // two whole periods passed without a tick: deadline, and the tick covers 3
    assert_true((a[0].actuator.fault & app::kFaultDeadline) != 0);
    assert_int_equal(r.loop.app()->ticks(), 6);
    assert_int_equal(a[0].actuator.fault & app::kFaultCommLoss, 0);  // 5 periods without a sample: the timeout
    a = r.period();  // the 6th: comm loss
    assert_true((a[0].actuator.fault & app::kFaultCommLoss) != 0);
    const proto::StatusReport s = r.status();
    assert_int_equal(s.periods, 5);
    assert_int_equal(s.periods_missed, 2);
    assert_int_equal(s.ticks_late, 0);
    assert_int_equal(s.samples, 1);
    assert_int_equal(s.samples_missing, 4);
    assert_int_equal(s.samples_superseded, 1);
    a = r.send(r.timing(0));  // lockstep again: a SENSOR ticks at once, the timer does nothing
    assert_int_equal(static_cast<int>(a[0].type), static_cast<int>(MsgType::kAck));
    assert_int_equal(r.period().size(), 0);
    assert_int_equal(r.send(r.sensor(9)).size(), 2);
    Rig none;  // a board without a timer refuses free-running
    none.board.has_timer = false;
    none.send(none.hello());
    a = none.send(none.timing(1));
    assert_int_equal(a[0].nack.error, static_cast<int>(proto::Error::kBadValue));
    Rig early;  // before HELLO there is nothing to time
    a = early.send(early.timing(1));
    assert_int_equal(a[0].nack.error, static_cast<int>(proto::Error::kBadState));
}

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_hello_creates_the_application), cmocka_unit_test(test_samples_stale_and_lost),
        cmocka_unit_test(test_comm_loss_and_deadline),        cmocka_unit_test(test_corrupt_frame_nacked),
        cmocka_unit_test(test_power_stage_and_brake_in_flags), cmocka_unit_test(test_free_running),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
