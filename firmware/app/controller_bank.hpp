// The application's controllers: gains staged by CONFIGURE items, applied to
// one controller kind at a time. apply() configures the chosen controller
// from the staged values; if that controller refuses them, the one running
// keeps running unchanged.
#pragma once

#include <cstdint>

#include "app/commands.hpp"
#include "control/computed_torque.hpp"
#include "control/diff_ik.hpp"
#include "control/friction.hpp"
#include "control/impedance.hpp"
#include "control/op_space.hpp"
#include "control/op_space_pose.hpp"
#include "control/pd.hpp"
#include "control/pid.hpp"
#include "control/task_space.hpp"
#include "control/tick_integrator.hpp"
#include "control/status.hpp"
#include "control/torque_limit.hpp"
#include "fx/generic.hpp"

namespace tauq::app {

template <typename S, int N>
struct StagedGains {
    using Vec = model::VecN<S, N>;
    Vec kp = Vec::Zero(), ki = Vec::Zero(), kd = Vec::Zero(), filter_time = Vec::Zero();
    Vec tau_max = Vec::Zero(), ff_vel = Vec::Zero(), ff_acc = Vec::Zero(), mass_diag = Vec::Zero();
    Vec back_calc = Vec::Zero(), integrator_max = Vec::Zero();
    control::Vec6<S> task_kp = control::Vec6<S>::Zero(), task_kd = control::Vec6<S>::Zero();
    model::Vec3<S> task_md = model::Vec3<S>::Ones();
    S task_vmax{0};
    S null_damping{0};
    Vec rest_pose = Vec::Zero();
    S rest_gain{0};
    // Friction compensation (CONFIGURE proto::config::Friction): validated when staged.
    bool friction = false;
    control::JointFriction<S, N> friction_params{Vec::Zero(), Vec::Zero(), Vec::Zero(), Vec::Ones()};
    uint8_t task_free_axes = 0;  // task-space kinematic controllers: axes left out (bit 0 x, 1 y, 2 z)
    // Damped pseudoinverses (task-space, IK, pose): w0, lambda_max, lambda_min.
    control::DampingConfig<S> damping{fx::ratio<S>(2, 100), fx::ratio<S>(5, 100), fx::ratio<S>(1, 1000)};
};

template <typename S, int N>
class ControllerBank {
public:
    using Vec = model::VecN<S, N>;

    ControllerBank(const model::ChainParams<S, N>& robot, uint32_t rate_hz) : robot_(robot), rate_(rate_hz) {
        staged_.tau_max = control::effort_limits(robot);
        staged_.integrator_max = staged_.tau_max;
        staged_.filter_time = Vec::Constant(S(2) / S(static_cast<int>(rate_hz)));
    }

    StagedGains<S, N>& staged() { return staged_; }
    ControllerKind active() const { return kind_; }

    control::ControlStatus apply(ControllerKind kind, uint8_t variant, uint8_t anti_windup) {
        const StagedGains<S, N>& g = staged_;
        control::ControlStatus st = control::ControlStatus::kOk;
        // The friction model the new controller compensates: built aside, taken only if it accepts.
        control::FrictionModel<S, N> friction;
        if (g.friction && friction.configure(g.friction_params) != control::ControlStatus::kOk)
            return control::ControlStatus::kInvalidModel;
        const control::FrictionModel<S, N>* fm = g.friction ? &friction_ : nullptr;
        switch (kind) {
            case ControllerKind::kNone:
                break;
            case ControllerKind::kPid: {
                if (anti_windup > 1) return control::ControlStatus::kInvalidGain;
                control::PidConfig<S, N> c = control::pid_defaults<S, N>(static_cast<int32_t>(rate_), S(1));
                c.kp = g.kp, c.ki = g.ki, c.kd = g.kd, c.tf = g.filter_time, c.kt = g.back_calc;
                c.i_max = g.integrator_max, c.tau_max = g.tau_max, c.ff_vel = g.ff_vel, c.ff_acc = g.ff_acc;
                c.anti_windup = anti_windup == 0 ? control::AntiWindup::kBackCalculation : control::AntiWindup::kConditional;
                c.friction = fm;
                control::Pid<S, N> fresh;  // a fresh controller: no integrator history from an older run
                st = fresh.configure(c);
                if (st == control::ControlStatus::kOk) pid_ = fresh;
                break;
            }
            case ControllerKind::kPd:
            case ControllerKind::kPdGravity: {
                const control::PdConfig<S, N> c{g.kp, g.kd, kind == ControllerKind::kPdGravity, g.tau_max, &robot_, fm};
                st = pd_.configure(c);
                break;
            }
            case ControllerKind::kComputedTorque: {
                if (variant > 2) return control::ControlStatus::kInvalidGain;
                const control::ComputedTorqueConfig<S, N> c{static_cast<control::ComputedTorqueVariant>(variant), g.kp,
                                                           g.kd, g.mass_diag, g.tau_max, &robot_, fm};
                st = ct_.configure(c);
                break;
            }
            case ControllerKind::kOpSpace:
                st = apply_op_space(fm);
                break;
            case ControllerKind::kIkComputedTorque: {
                if (variant > 1) return control::ControlStatus::kInvalidGain;
                const control::ComputedTorqueConfig<S, N> c{control::ComputedTorqueVariant::kFull, g.kp, g.kd,
                                                           g.mass_diag, g.tau_max, &robot_, fm};
                const control::DiffIkConfig<S> ik{variant == 1, g.task_kp(0), g.task_kd(0), g.damping,
                                                  static_cast<int32_t>(rate_), g.null_damping};
                control::ComputedTorque<S, N> ct = ct_;
                control::SecondOrderIk<S, N> fresh;
                st = ct.configure(c);
                if (st == control::ControlStatus::kOk) st = fresh.configure(ik, &robot_);
                if (st == control::ControlStatus::kOk) ct_ = ct, ik_ = fresh;
                break;
            }
            case ControllerKind::kTaskKinematic: {
                if (variant > 3) return control::ControlStatus::kInvalidGain;
                Vec qd_max;
                for (int i = 0; i < N; ++i) qd_max(i) = robot_.joints[i].qd_max;
                const control::TaskSpaceConfig<S, N> t{static_cast<control::TaskSpaceMethod>(variant), g.task_kp(0),
                                                       g.damping, g.rest_pose, g.rest_gain, qd_max, &robot_,
                                                       g.task_free_axes};
                // The inner loop: computed torque with the full model (seed 003: M (kp e + kd e') + c + g).
                const control::ComputedTorqueConfig<S, N> inner{control::ComputedTorqueVariant::kFull, g.kp, g.kd,
                                                               g.mass_diag, g.tau_max, &robot_, fm};
                control::TaskSpaceController<S, N> fresh;
                control::ComputedTorque<S, N> ct = ct_;
                st = fresh.configure(t);
                if (st == control::ControlStatus::kOk) st = ct.configure(inner);
                if (st == control::ControlStatus::kOk) task_ = fresh, ct_ = ct;
                break;
            }
            case ControllerKind::kImpedance:
                if constexpr (N == 3) {
                    const control::ImpedanceConfig<S> c{g.task_md, g.task_kd.template head<3>(), g.task_kp.template head<3>(),
                                                        kDetMin(), g.tau_max, &robot_};
                    st = imp_.configure(c);
                } else {
                    return control::ControlStatus::kInvalidModel;  // 3-joint arms only
                }
                break;
            default:
                st = control::ControlStatus::kInvalidGain;
                break;
        }
        if (st == control::ControlStatus::kOk) {
            kind_ = kind;
            friction_ = friction;  // the controllers hold &friction_ (a refusal leaves the running one's)
        }
        return st;
    }

    // Task-space controllers: torque for an end-effector pose reference.
    // ee_pos (optional): set to the end-effector position at s.q when the
    // controller computed it (then returns true in *has_ee_pos), so the
    // caller need not run forward kinematics again.
    control::TorqueCommand<S, N> update_task(const control::JointState<S, N>& s, const control::PoseReference<S>& r,
                                             model::Vec3<S>* ee_pos = nullptr, bool* has_ee_pos = nullptr) {
        if (has_ee_pos != nullptr) *has_ee_pos = false;
        if (kind_ == ControllerKind::kTaskKinematic) {
            // qd_cmd from the task error, integrated into q_d; the inner computed torque tracks (q_d, qd_cmd).
            const control::VelocityCommand<S, N> v =
                task_.update(s.q, {r.p, r.v.template head<3>(), r.a.template head<3>()});
            task_q_.step(v.qd);
            ik_ref_.q = task_q_.value();
            ik_ref_.qd = v.qd;
            ik_ref_.qdd = Vec::Zero();
            return ct_.update(s, ik_ref_);
        }
        if (kind_ == ControllerKind::kIkComputedTorque) {
            if constexpr (N >= 6) {
                ik_.step_pose(r, ik_ref_);
            } else {
                ik_.step({r.p, r.v.template head<3>(), r.a.template head<3>()}, ik_ref_);
            }
            return ct_.update(s, ik_ref_);
        }
        if constexpr (N == 3) {
            const control::TaskReference3<S> t{r.p, r.v.template head<3>(), r.a.template head<3>()};
            if (kind_ == ControllerKind::kOpSpace) return osp_.update(s, t).torque;
            if (kind_ == ControllerKind::kImpedance) return imp_.update(s, t).torque;
        } else if constexpr (N >= 6) {
            if (kind_ == ControllerKind::kOpSpace) {
                if (has_ee_pos != nullptr) *has_ee_pos = ee_pos != nullptr;
                return pose_.update(s, r, ee_pos).torque;
            }
        }
        return {Vec::Zero(), 0};
    }

    // |det J_p| below this is singular for the 3-joint position controllers, m^3.
    static S kDetMin() { return fx::ratio<S>(1, 10000); }

    control::ControlStatus apply_op_space(const control::FrictionModel<S, N>* fm) {
        const StagedGains<S, N>& g = staged_;
        if constexpr (N == 3) {
            const control::OpSpaceConfig<S> c{g.task_kp.template head<3>(), g.task_kd.template head<3>(), g.task_vmax,
                                              kDetMin(), g.tau_max, &robot_, fm};
            return osp_.configure(c);
        } else if constexpr (N >= 6) {
            const control::OpSpacePoseConfig<S, N> c{g.task_kp, g.task_kd, g.damping, Vec::Zero(), S(0), g.null_damping,
                                                     g.tau_max, &robot_, fm};
            return pose_.configure(c);
        } else {
            return control::ControlStatus::kInvalidModel;
        }
    }

    // Damping of the pseudoinverses: grows below manipulability 0.02 to 0.05,
    // floor 0.001 (docs/controllers.md).
    // At START: integrators and filters to rest, the IK state at the measured position.
    void start(const Vec& q) {
        pid_.reset();
        ik_.reset(q, Vec::Zero());
        ik_ref_ = control::JointReference<S, N>::hold(q);
        task_q_.reset(q, static_cast<int32_t>(rate_));
    }

    // The joint reference the IK produced this tick (kIkComputedTorque).
    const control::JointReference<S, N>& ik_reference() const { return ik_ref_; }

    // The active controller tracks a joint reference (itself or through its inner computed torque).
    bool tracks_joints() const {
        return kind_ != ControllerKind::kNone && (!is_task_space(kind_) || has_ik_reference(kind_));
    }

    // A category-1 stop (tracks_joints()): the joint controller, or the inner
    // computed torque of the IK-based kinds, follows the stop ramp.
    control::TorqueCommand<S, N> update_stopping(const control::JointState<S, N>& s,
                                                 const control::JointReference<S, N>& r) {
        if (has_ik_reference(kind_)) return ct_.update(s, r);
        return update(s, r);
    }

    control::TorqueCommand<S, N> update(const control::JointState<S, N>& s, const control::JointReference<S, N>& r) {
        switch (kind_) {
            case ControllerKind::kPid: return pid_.update(s, r);
            case ControllerKind::kPd:
            case ControllerKind::kPdGravity: return pd_.update(s, r);
            case ControllerKind::kComputedTorque: return ct_.update(s, r);
            default: return {Vec::Zero(), 0};
        }
    }

private:
    const model::ChainParams<S, N>& robot_;
    uint32_t rate_;
    StagedGains<S, N> staged_;
    ControllerKind kind_ = ControllerKind::kNone;
    control::Pid<S, N> pid_;
    control::Pd<S, N> pd_;
    control::ComputedTorque<S, N> ct_;
    control::OpSpacePosition<S> osp_;
    control::Impedance<S> imp_;
    control::OpSpacePose<S, N> pose_;
    control::FrictionModel<S, N> friction_;  // the active controller's, when it compensates friction
    control::SecondOrderIk<S, N> ik_;
    control::TaskSpaceController<S, N> task_;
    control::TickIntegrator<S, N> task_q_;  // q_d of the task-space kinematic controllers
    control::JointReference<S, N> ik_ref_ = control::JointReference<S, N>::hold(Vec::Zero());
};

}  // namespace tauq::app
