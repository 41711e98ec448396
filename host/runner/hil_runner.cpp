#include "host/runner/hil_runner.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>

#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>

#include "host/dof_dispatch.hpp"
#include "host/runner/link_budget.hpp"
#include "host/runner/qemu_process.hpp"
#include "host/runner/serial_port.hpp"

namespace tauq::runner {
namespace {

// The plant loop's SCHED_FIFO priority, and QEMU's below it: the emulated
// board gets a CPU as a real one has its own, without delaying the plant.
constexpr int kPlantPriority = 80;
constexpr int kQemuPriority = 70;

// SCHED_FIFO for this thread while it lives (the previous policy after), a
// 1 ns timer slack (sleeps end on time) and the memory locked; `granted` says
// whether the kernel allowed the priority.
class RealTimeThread {
public:
    explicit RealTimeThread(bool want) {
        ::prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
        if (!want) return;
        old_policy_ = ::sched_getscheduler(0);
        ::sched_getparam(0, &old_param_);
        sched_param p{};
        p.sched_priority = kPlantPriority;
        granted_ = ::sched_setscheduler(0, SCHED_FIFO, &p) == 0;
        if (!granted_) {
            why_ = std::strerror(errno);
            return;
        }
        locked_ = ::mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
    }
    ~RealTimeThread() {
        if (locked_) ::munlockall();
        if (granted_) ::sched_setscheduler(0, old_policy_, &old_param_);
    }
    RealTimeThread(const RealTimeThread&) = delete;
    RealTimeThread& operator=(const RealTimeThread&) = delete;
    bool granted() const { return granted_; }
    const std::string& why() const { return why_; }

private:
    int old_policy_ = SCHED_OTHER;
    sched_param old_param_{};
    bool granted_ = false, locked_ = false;
    std::string why_;
};

// The image's one 0x00 saying its UART receives (TargetBoard::announces_ready):
// QEMU's netduino2 USART drops what arrives before.
void wait_ready_byte(SerialPort& port, double timeout_s, const QemuProcess& qemu) {
    uint8_t byte = 0xFF;
    const std::size_t n = port.read(&byte, 1, timeout_s);
    if (n != 1 || byte != 0x00)
        throw std::runtime_error(std::string(n != 1 ? "no" : "a wrong") + " ready byte (0x00) from the image within " +
                                 std::to_string(timeout_s) + " s (" + qemu.describe() + ")");
}

}  // namespace

RunResult run_hil(const scenario::Scenario& sc, const HilOptions& o, void (*progress)(double)) {
    if (!with_dof(RobotDofs{}, sc.dof, [](auto) {}))
        throw std::runtime_error("tauq hil runs robots of " + dof_list(RobotDofs{}) + " joints; " + sc.robot + " has " +
                                 std::to_string(sc.dof));
    std::unique_ptr<QemuProcess> qemu;
    std::string device = o.port;
    if (o.board != nullptr) {
        QemuOptions qo;
        qo.qemu = o.qemu;
        qo.machine = o.board->machine;
        qo.image = o.image;
        qo.pty = true;
        qo.fifo_priority = o.sched_fifo ? kQemuPriority : 0;
        qemu = std::make_unique<QemuProcess>(qo);
        device = qemu->pty();
    }
    SerialPort port(device, o.baud, o.pace);
    if (qemu) {
        qemu->run_guest();  // the pty is open: nothing the guest sends is lost
        if (o.board->announces_ready) wait_ready_byte(port, o.reply_timeout_s, *qemu);
    }
    SessionOptions so;
    so.scalar = scenario::Scalar::kFixed;  // the image computes in Q16.16
    so.reply_timeout_s = o.reply_timeout_s;
    so.duration_s = o.duration_s;
    RealTimeOptions& rt = so.realtime.emplace();
    rt.give_up_s = o.give_up_s;
    rt.budget = link_budget(sc.dof, sc.rate_hz, o.baud);
    if (o.cut_at_s >= 0) {
        rt.cut_at_s = o.cut_at_s;
        rt.cut_s = o.cut_s;
        rt.cut_how = o.cut_how;
        if (o.cut_how == "sigstop") {
            if (!qemu) throw std::runtime_error("--cut-how sigstop needs --qemu-board (tauq hil started no QEMU)");
            QemuProcess* q = qemu.get();
            rt.cut = [q] { q->pause(); };
            rt.restore = [q] { q->resume(); };
        } else {
            rt.cut = [&port] { port.cut(); };
            rt.restore = [&port] { port.reconnect(); };
        }
    }
    const RealTimeThread thread(o.sched_fifo);
    rt.sched_fifo = thread.granted();
    if (o.sched_fifo && !thread.granted())
        std::fprintf(stderr,
                     "tauq hil: warning: SCHED_FIFO refused (%s): the plant loop runs at normal priority, expect "
                     "more period jitter (run as root, or give tauq CAP_SYS_NICE or an rtprio limit)\n",
                     thread.why().c_str());
    RunResult r = run_session(sc, so, port, progress);
    r.notes.push_back("HIL over " + port.describe() + (qemu ? " (" + qemu->describe() + ")" : std::string()));
    return r;
}

}  // namespace tauq::runner
