// The controllers do not allocate: configure and update of every controller
// in Q16.16 and double on rrr3's generated tables, with counting allocators
// (tests/support/count_allocations.hpp); a canary proves the counter counts.
#include <vector>

#include "control/computed_torque.hpp"
#include "control/diff_ik.hpp"
#include "control/gain_design.hpp"
#include "control/impedance.hpp"
#include "control/op_space.hpp"
#include "control/op_space_pose.hpp"
#include "control/pd.hpp"
#include "control/pid.hpp"
#include "control/task_space.hpp"
#include "fx/eigen.hpp"
#include "robots/iiwa14.gen.hpp"
#include "robots/rrr3.gen.hpp"
#include "support/count_allocations.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq::control;
using tauq::fx::q16;
using tauq::test::g_allocations;

void test_counter_counts(void**) {
    const unsigned long before = g_allocations;
    std::vector<int> v(100);
    v[3] = 1;
    assert_true(g_allocations > before);
}

template <typename S>
S run_all(const tauq::model::ChainParams<S, 3>& p) {
    using V = tauq::model::VecN<S, 3>;
    const V lim = V::Constant(S(1000));
    const JointState<S, 3> s{V(S(0), S(1) / S(2), S(-1)), V(S(1) / S(4), S(0), S(1) / S(8))};
    JointReference<S, 3> r = JointReference<S, 3>::hold(V(S(1) / S(10), S(1) / S(2), S(-1)));
    S sink(0);
    DecentralizedPidGains<S> g{};
    design_decentralized_pid(S(100), S(1) / S(2), S(8), S(1), g);
    Pid<S, 3> pid;
    PidConfig<S, 3> pc = pid_defaults<S, 3>(1000, S(100));
    pc.kp = V::Constant(g.kp);
    pc.ki = V::Constant(g.ki);
    pc.kd = V::Constant(g.kd);
    pid.configure(pc);
    for (int k = 0; k < 10; ++k) sink = sink + pid.update(s, r).tau(0);
    Pd<S, 3> pd;
    pd.configure({V::Constant(S(10)), V::Constant(S(1)), true, lim, &p});
    sink = sink + pd.update(s, r).tau(1);
    SecondOrderGains<S> sg{};
    second_order_gains(S(10), S(1), sg);
    for (ComputedTorqueVariant v :
         {ComputedTorqueVariant::kFull, ComputedTorqueVariant::kGravityOnly, ComputedTorqueVariant::kDecentralized}) {
        ComputedTorque<S, 3> ct;
        ct.configure({v, V::Constant(sg.kp), V::Constant(sg.kd), V::Zero(), lim, &p});
        sink = sink + ct.update(s, r).tau(2);
    }
    OpSpacePosition<S> os;
    os.configure({V::Constant(sg.kp), V::Constant(sg.kd), S(5), S(0), lim, &p});
    const TaskReference3<S> tr{V(S(1), S(1), S(1)), V::Zero(), V::Zero()};
    sink = sink + os.update(s, tr).torque.tau(0);
    ImpedanceConfig<S> ic{V::Ones(), V::Zero(), V::Zero(), S(0), lim, &p};
    impedance_gains(V::Ones(), S(10), S(1), ic);
    Impedance<S> imp;
    imp.configure(ic);
    sink = sink + imp.update(s, tr).torque.tau(1);
    TaskSpaceController<S, 3> ts;
    ts.configure({TaskSpaceMethod::kNullSpace, S(2), {S(1) / S(10), S(1) / S(10), S(0)}, V::Zero(), S(1),
                  V::Constant(S(10)), &p, 0});
    sink = sink + ts.update(s.q, tr).qd(0);
    SecondOrderIk<S, 3> ik;
    ik.configure({true, S(100), S(20), {S(1) / S(10), S(1) / S(10), S(1) / S(100)}, 1000}, &p);
    ik.reset(s.q, s.qd);
    JointReference<S, 3> out;
    for (int k = 0; k < 3; ++k) ik.step(tr, out);
    sink = sink + out.qdd(0);
    return sink;
}

// The 7-joint pose controller on iiwa14.
template <typename S>
S run_pose(const tauq::model::ChainParams<S, 7>& p) {
    using V = tauq::model::VecN<S, 7>;
    using V6 = Vec6<S>;
    OpSpacePose<S, 7> c;
    c.configure({V6::Constant(S(100)), V6::Constant(S(20)), {S(1) / S(50), S(1) / S(20), S(1) / S(100)}, V::Zero(),
                 S(10), S(5), V::Constant(S(300)), &p});
    V q = V::Zero();
    q(1) = S(1) / S(2);
    q(3) = S(-1);
    const PoseReference<S> r{tauq::model::Vec3<S>(S(0), S(0), S(1)), tauq::model::Mat3<S>::Identity(), V6::Zero(),
                             V6::Zero()};
    return c.update({q, V::Zero()}, r).torque.tau(1);
}

void test_controllers_do_not_allocate(void**) {
    const unsigned long before = g_allocations;
    const double sd = run_all(tauq::robots::rrr3::kParams);
    const q16 sf = run_all(tauq::robots::rrr3::q16_raw::kParamsQ16);
    const double pd = run_pose(tauq::robots::iiwa14::kParams);
    const q16 pf = run_pose(tauq::robots::iiwa14::q16_raw::kParamsQ16);
    const unsigned long during = g_allocations - before;
    assert_int_equal(during, 0);
    assert_true(sd != 0 && sf.raw() != 0 && pd != 0 && pf.raw() != 0);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_counter_counts),
        cmocka_unit_test(test_controllers_do_not_allocate),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
