#include "host/runner/pil_runner.hpp"

#include <stdexcept>
#include <string>

#include "host/dof_dispatch.hpp"
#include "host/runner/qemu_process.hpp"

namespace tauq::runner {

RunResult run_pil(const scenario::Scenario& sc, const PilOptions& o, void (*progress)(double)) {
    if (!with_dof(RobotDofs{}, sc.dof, [](auto) {}))
        throw std::runtime_error("tauq pil runs robots of " + dof_list(RobotDofs{}) + " joints; " + sc.robot + " has " +
                                 std::to_string(sc.dof));
    QemuOptions qo;
    qo.qemu = o.qemu;
    qo.image = o.image;
    qo.icount_shift = o.icount_shift;
    qo.gdb = o.gdb;
    qo.machine = o.machine;
    qo.wait_ready_byte = o.wait_ready_byte;
    if (o.gdb) qo.ready_timeout_s = o.reply_timeout_s;  // halted until the debugger continues
    SessionOptions so;
    so.scalar = scenario::Scalar::kFixed;  // the image computes in Q16.16
    so.reply_timeout_s = o.reply_timeout_s;
    so.duration_s = o.duration_s;
    so.tick_cost = o.tick_cost;
    QemuProcess qemu(qo);
    return run_session(sc, so, qemu, progress);
}

}  // namespace tauq::runner
