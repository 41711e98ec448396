// Lint translation unit (tests/lint/run_lint.sh): every firmware header, and the
// application template instantiated as the product builds it (Q16.16, 3 joints), so
// clang-tidy and cppcheck see the header-only firmware code, not only its .cpp files.
#include "app/application.hpp"
#include "app/commands.hpp"
#include "app/control_loop.hpp"
#include "app/controller_bank.hpp"
#include "app/controller_kinds.hpp"
#include "app/joint_estimator.hpp"
#include "app/reference_source.hpp"
#include "app/text_out.hpp"
#include "control/computed_torque.hpp"
#include "control/damped_pinv.hpp"
#include "control/diff_ik.hpp"
#include "control/gain_design.hpp"
#include "control/impedance.hpp"
#include "control/op_space.hpp"
#include "control/op_space_pose.hpp"
#include "control/pd.hpp"
#include "control/pid.hpp"
#include "control/status.hpp"
#include "control/task_space.hpp"
#include "control/torque_limit.hpp"
#include "control/types.hpp"
#include "fx/eigen.hpp"
#include "fx/fixed.hpp"
#include "fx/generic.hpp"
#include "fx/sqrt.hpp"
#include "fx/status.hpp"
#include "fx/trig.hpp"
#include "model/chain_params.hpp"
#include "model/dh.hpp"
#include "model/dynamics.hpp"
#include "model/ik.hpp"
#include "model/kinematics.hpp"
#include "model/manipulability.hpp"
#include "model/params_convert.hpp"
#include "model/spatial.hpp"
#include "proto/bytes.hpp"
#include "proto/cobs.hpp"
#include "proto/crc16.hpp"
#include "proto/endpoint.hpp"
#include "proto/error.hpp"
#include "proto/frame.hpp"
#include "proto/configure_items.hpp"
#include "proto/messages.hpp"
#include "proto/msg_type.hpp"
#include "proto/param_codec.hpp"
#include "proto/trajectory_items.hpp"
#include "proto/seq.hpp"
#include "tauq/hal/lockstep_mailbox.hpp"
#include "traj/abscissa.hpp"
#include "traj/cartesian_path.hpp"
#include "traj/joint_move.hpp"
#include "traj/piecewise_profile.hpp"
#include "traj/polynomial_profile.hpp"
#include "traj/profile.hpp"
#include "traj/sinusoid.hpp"
#include "traj/status.hpp"
#include "traj/waypoints.hpp"
#include "robots/rrr3.gen.hpp"
#include "robots/iiwa14.gen.hpp"

namespace tauq::app {
template class Application<fx::q16, 3>;

// The control loop with a board that offers what the loop asks (app/control_loop.hpp).
struct LintBoard {
    hal::LockstepMailbox box;
    void start(uint32_t) {}
    bool start_timer(uint32_t) { return false; }
    uint32_t timer_periods() const { return 0; }
    void deliver(const proto::Sensor& s) { box.deliver(s.counts, s.rates_or_null(), s.n, s.encoders_ok()); }
    template <typename F>
    uint32_t timed(F&& f) {
        f();
        return 0;
    }
    bool over_deadline(uint32_t) const { return false; }
    uint16_t tick_cost(uint32_t) const { return 0; }
    uint32_t stack_bytes() const { return 0; }
    hal::LockstepMailbox::Actuation actuation() const { return box.actuation(); }
};
template class ControlLoop<fx::q16, 3, LintBoard>;
}  // namespace tauq::app
