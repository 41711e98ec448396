// The trapezoid against an independent implementation: Orocos KDL's
// VelocityProfile_Trap. Minimum time under vmax/amax (SetProfile) and the
// move stretched to a longer duration (SetProfileDuration: velocity by k,
// acceleration by k^2). Ours rounds segments up to whole ticks, so the
// durations agree to 2 ticks and the positions to the travel of 2 ticks.
#include <algorithm>
#include <cmath>
#include <random>

#include <kdl/velocityprofile_spline.hpp>
#include <kdl/velocityprofile_trap.hpp>

#include "fx/eigen.hpp"
#include "support/traj_samples.hpp"
#include "traj/profile.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

using namespace tauq::traj;
using tauq::fx::q16;

constexpr uint32_t kRate = 1000;

template <typename S>
void compare(const Profile<S>& ours, KDL::VelocityProfile& kdl, double d, double vmax, double& worst_t, double& worst_q,
             double& worst_v) {
    worst_t = std::max(worst_t, std::fabs(static_cast<double>(ours.duration()) / kRate - kdl.Duration()));
    for (Tick k = 0; k <= ours.duration(); ++k) {
        const double t = static_cast<double>(k) / kRate;
        const tauq::test::Sd s = tauq::test::scaled_at(ours, k, kRate, tauq::test::from_d<S>(d));
        worst_q = std::max(worst_q, std::fabs(s.s - kdl.Pos(t)));
        worst_v = std::max(worst_v, std::fabs(s.sd - kdl.Vel(t)) / vmax);
    }
}

void check_against_kdl(bool stretched) {
    std::mt19937 rng(stretched ? 11 : 5);
    std::uniform_real_distribution<double> lg(-1, 1);
    double wt = 0, wq = 0, wv = 0, wtf = 0, wqf = 0, wvf = 0;
    for (int trial = 0; trial < 40; ++trial) {
        const double d = std::pow(10, lg(rng)), v = std::pow(10, lg(rng)), a = std::pow(10, lg(rng));
        KDL::VelocityProfile_Trap kdl(v, a);
        kdl.SetProfile(0, d);
        Profile<double> ours;
        Profile<q16> fixed;
        const Limits<double> lim{v, a, 0};
        const Limits<q16> limf{q16::from_double(v), q16::from_double(a), q16(0)};
        if (stretched) {
            const Tick k = static_cast<Tick>(std::ceil(kdl.Duration() * kRate * 1.7));
            kdl.SetProfileDuration(0, d, static_cast<double>(k) / kRate);
            assert_int_equal(plan_stretched(ProfileKind::kTrapezoid, d, lim, kRate, k, ours), TrajError::kOk);
            assert_int_equal(plan_stretched(ProfileKind::kTrapezoid, q16::from_double(d), limf, kRate, k, fixed),
                             TrajError::kOk);
        } else {
            assert_int_equal(plan_min_time(ProfileKind::kTrapezoid, d, lim, kRate, ours), TrajError::kOk);
            assert_int_equal(plan_min_time(ProfileKind::kTrapezoid, q16::from_double(d), limf, kRate, fixed), TrajError::kOk);
        }
        if (ours.duration() > 100000) continue;
        compare(ours, kdl, d, v, wt, wq, wv);
        compare(fixed, kdl, d, v, wtf, wqf, wvf);
    }
    print_message("%s vs KDL VelocityProfile_Trap: duration %.4f s, position %.2e, velocity %.2e of vmax "
                  "(Q16: %.4f s, %.2e, %.2e)\n",
                  stretched ? "stretched" : "minimum time", wt, wq, wv, wtf, wqf, wvf);
    // Two ticks of rounding (accel and cruise segments each rounded up);
    // the stretched plan floors segments from a rounded-up minimum.
    const double tol_t = (stretched ? 0.0 : 2.0) / kRate + 1e-9;
    if (wt > tol_t || wtf > tol_t) fail_msg("durations differ from KDL by more than rounding");
    if (wq > 0.02 || wqf > 0.02) fail_msg("positions differ from KDL by %g", std::max(wq, wqf));
}

void test_min_time_vs_kdl(void**) { check_against_kdl(false); }
void test_stretched_vs_kdl(void**) { check_against_kdl(true); }

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_min_time_vs_kdl),
        cmocka_unit_test(test_stretched_vs_kdl),
    };
    return cmocka_run_group_tests_name("traj: trapezoid vs Orocos KDL", tests, nullptr, nullptr);
}
