// Per-update cost of every controller of firmware/control on one robot in
// one scalar: registers Google Benchmark cases named ROBOT.CONTROLLER.SCALAR
// (e.g. iiwa14.op_space_pose.fixed). Each iteration is one update() on the
// next state of a ring of joint states (bench_states.hpp) against a
// reference a little off that state, as a running controller sees it.
// Included by one translation unit per scalar (compile time: Q16 Eigen is slow).
#pragma once

#include <benchmark/benchmark.h>

#include <string>

#include "bench/bench_states.hpp"
#include "control/computed_torque.hpp"
#include "control/diff_ik.hpp"
#include "control/gain_design.hpp"
#include "control/impedance.hpp"
#include "control/op_space.hpp"
#include "control/op_space_pose.hpp"
#include "control/pd.hpp"
#include "control/pid.hpp"
#include "control/task_space.hpp"
#include "control/torque_limit.hpp"
#include "fx/generic.hpp"
#include "model/kinematics.hpp"

namespace tauq::bench {

template <typename S>
S from_double(double v) {
    if constexpr (fx::kIsFixed<S>) {
        return S::from_double(v);
    } else {
        return static_cast<S>(v);
    }
}

template <typename S>
const char* scalar_name() {
    if constexpr (fx::kIsFixed<S>) {
        return "fixed";
    } else if constexpr (sizeof(S) == sizeof(float)) {
        return "float";
    } else {
        return "double";
    }
}

// The ring of states in S, with joint and task-space references near each.
template <typename S, int N>
struct ControlInputs {
    control::JointState<S, N> state[kStates];
    control::JointReference<S, N> joint_ref[kStates];
    control::TaskReference3<S> task_ref[kStates];
    control::PoseReference<S> pose_ref[kStates];
};

template <typename S, int N>
ControlInputs<S, N> make_inputs(const model::ChainParams<double, N>& pd) {
    const StateRing<N> ring = make_states(pd);
    ControlInputs<S, N> in;
    for (int k = 0; k < kStates; ++k) {
        model::VecN<double, N> q, qd;
        for (int i = 0; i < N; ++i) q(i) = ring.q[k][i], qd(i) = ring.qd[k][i];
        model::VecN<S, N> qs, qds, qref, qdref, qddref;
        for (int i = 0; i < N; ++i) {
            qs(i) = from_double<S>(q(i));
            qds(i) = from_double<S>(qd(i));
            qref(i) = from_double<S>(q(i) + 0.05);
            qdref(i) = from_double<S>(0.1);
            qddref(i) = from_double<S>(ring.qdd[k][i]);
        }
        in.state[k] = {qs, qds};
        in.joint_ref[k] = {qref, qdref, qddref, model::VecN<S, N>::Zero()};
        // End-effector references 1 cm off the pose of this state, orientation held.
        const model::ChainPoses<double, N> pose = model::forward_kinematics(pd, q);
        model::Vec3<S> p, v, a;
        model::Mat3<S> r;
        for (int e = 0; e < 3; ++e) {
            p(e) = from_double<S>(pose.ee_pos(e) + 0.01);
            v(e) = from_double<S>(0.02);
            a(e) = from_double<S>(0.1);
            for (int c = 0; c < 3; ++c) r(e, c) = from_double<S>(pose.ee_rot(e, c));
        }
        in.task_ref[k] = {p, v, a};
        control::Vec6<S> v6 = control::Vec6<S>::Zero(), a6 = control::Vec6<S>::Zero();
        v6.template head<3>() = v;
        a6.template head<3>() = a;
        in.pose_ref[k] = {p, r, v6, a6};
    }
    return in;
}

// One benchmark: `update(controller, inputs, k)` per iteration, k cycling the ring.
template <typename C, typename S, int N, typename Update>
void add(const std::string& name, const C& configured, const ControlInputs<S, N>& in, Update update) {
    benchmark::RegisterBenchmark(name.c_str(), [c = configured, in, update](benchmark::State& st) mutable {
        int k = 0;
        for (auto _ : st) {
            auto out = update(c, in, k);
            benchmark::DoNotOptimize(out);
            k = (k + 1) & (kStates - 1);
        }
    });
}

// Every controller that applies to an N-joint robot (3-joint position laws
// on N == 3, the pose law on N >= 6), configured as the application would.
template <typename S, int N>
void register_controllers(const char* robot, const model::ChainParams<double, N>& pd,
                          const model::ChainParams<S, N>& p) {
    using namespace control;
    using V = model::VecN<S, N>;
    const ControlInputs<S, N> in = make_inputs<S, N>(pd);
    const std::string pre = std::string(robot) + ".";
    const std::string post = std::string(".") + scalar_name<S>();
    const V tau_max = effort_limits(p);
    const V kp_joint = V::Constant(S(100)), kd_joint = V::Constant(S(10));
    SecondOrderGains<S> sg{};
    second_order_gains(S(10), S(1), sg);
    const V kp = V::Constant(sg.kp), kd = V::Constant(sg.kd);
    const DampingConfig<S> damping{fx::ratio<S>(2, 100), fx::ratio<S>(5, 100), fx::ratio<S>(1, 1000)};
    V qd_max;
    for (int i = 0; i < N; ++i) qd_max(i) = p.joints[i].qd_max;

    {
        Pid<S, N> c;
        PidConfig<S, N> pc = pid_defaults<S, N>(1000, S(1));
        pc.kp = kp_joint, pc.ki = V::Constant(S(10)), pc.kd = kd_joint, pc.tau_max = tau_max, pc.i_max = tau_max;
        pc.ff_vel = kd_joint;
        c.configure(pc);
        add(pre + "pid" + post, c, in, [](Pid<S, N>& ctl, const ControlInputs<S, N>& x, int k) {
            return ctl.update(x.state[k], x.joint_ref[k]);
        });
    }
    for (const bool gravity : {false, true}) {
        Pd<S, N> c;
        c.configure({kp_joint, kd_joint, gravity, tau_max, &p});
        add(pre + (gravity ? "pd_gravity" : "pd") + post, c, in,
            [](Pd<S, N>& ctl, const ControlInputs<S, N>& x, int k) { return ctl.update(x.state[k], x.joint_ref[k]); });
    }
    const struct {
        ComputedTorqueVariant v;
        const char* name;
    } variants[] = {{ComputedTorqueVariant::kFull, "computed_torque_full"},
                    {ComputedTorqueVariant::kGravityOnly, "computed_torque_gravity"},
                    {ComputedTorqueVariant::kDecentralized, "computed_torque_decentralized"}};
    for (const auto& v : variants) {
        ComputedTorque<S, N> c;
        c.configure({v.v, kp, kd, V::Zero(), tau_max, &p});
        add(pre + v.name + post, c, in, [](ComputedTorque<S, N>& ctl, const ControlInputs<S, N>& x, int k) {
            return ctl.update(x.state[k], x.joint_ref[k]);
        });
    }
    if constexpr (N == 3) {
        const model::Vec3<S> kp3 = model::Vec3<S>::Constant(sg.kp), kd3 = model::Vec3<S>::Constant(sg.kd);
        OpSpacePosition<S> os;
        os.configure({kp3, kd3, S(0), fx::ratio<S>(1, 10000), tau_max, &p});
        add(pre + "op_space" + post, os, in, [](OpSpacePosition<S>& ctl, const ControlInputs<S, N>& x, int k) {
            return ctl.update(x.state[k], x.task_ref[k]).torque;
        });
        ImpedanceConfig<S> ic{model::Vec3<S>::Ones(), model::Vec3<S>::Zero(), model::Vec3<S>::Zero(),
                              fx::ratio<S>(1, 10000), tau_max, &p};
        impedance_gains(model::Vec3<S>::Ones(), S(10), S(1), ic);
        Impedance<S> imp;
        imp.configure(ic);
        add(pre + "impedance" + post, imp, in, [](Impedance<S>& ctl, const ControlInputs<S, N>& x, int k) {
            return ctl.update(x.state[k], x.task_ref[k]).torque;
        });
    }
    if constexpr (N >= 6) {
        OpSpacePose<S, N> c;
        c.configure({Vec6<S>::Constant(sg.kp), Vec6<S>::Constant(sg.kd), damping, V::Zero(), S(0), S(5), tau_max, &p});
        add(pre + "op_space_pose" + post, c, in, [](OpSpacePose<S, N>& ctl, const ControlInputs<S, N>& x, int k) {
            return ctl.update(x.state[k], x.pose_ref[k]).torque;
        });
    }
    const struct {
        TaskSpaceMethod m;
        const char* name;
    } methods[] = {{TaskSpaceMethod::kTranspose, "task_jt"},
                   {TaskSpaceMethod::kPseudoinverse, "task_pinv"},
                   {TaskSpaceMethod::kDampedPseudoinverse, "task_dpinv"},
                   {TaskSpaceMethod::kNullSpace, "task_nullspace"}};
    for (const auto& m : methods) {
        TaskSpaceController<S, N> c;
        c.configure({m.m, S(2), damping, V::Zero(), S(1), qd_max, &p, 0});  // 0: x, y, z controlled
        add(pre + m.name + post, c, in, [](TaskSpaceController<S, N>& ctl, const ControlInputs<S, N>& x, int k) {
            return ctl.update(x.state[k].q, x.task_ref[k]);
        });
    }
    // Second-order differential IK (CLIK), the reference generator of the
    // IK + computed torque controller: position path on 3 joints, pose path on 6+.
    SecondOrderIk<S, N> ik;
    ik.configure({true, sg.kp, sg.kd, damping, 1000, N >= 6 ? S(10) : S(0)}, &p);
    ik.reset(in.state[0].q, V::Zero());
    add(pre + "clik" + post, ik, in, [](SecondOrderIk<S, N>& ctl, const ControlInputs<S, N>& x, int k) {
        if (k == 0) ctl.reset(x.state[0].q, model::VecN<S, N>::Zero());  // keep q_d near the ring
        JointReference<S, N> out;
        if constexpr (N >= 6) {
            ctl.step_pose(x.pose_ref[k], out);
        } else {
            ctl.step(x.task_ref[k], out);
        }
        return out.qdd;
    });
}

}  // namespace tauq::bench
