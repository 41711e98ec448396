// Model algorithms in Q16.16 against double: 95th percentile of the relative
// RNEA torque error <= 1e-3 for rrr3 and iiwa14, and no saturation anywhere
// within the joint and velocity limits.
#include "support/model_fx_error.hpp"
// last: cmocka defines macros (fail, ...) that clash with the standard library
#include "support/cmocka.hpp"

namespace {

template <int N>
void check(const char* name, double p95_bound) {
    auto e = tauq::test::model_fx_error<N>(std::string("plant/robots/") + name + ".urdf", 2000, 7);
    const double p95 = e.tau_rel.quantile(0.95);
    print_message("%s: tau rel err p50 %.2e p95 %.2e max %.2e; EE pos p95 %.2e m; saturated states %u/%d\n", name,
                  e.tau_rel.quantile(0.5), p95, e.tau_rel.quantile(1.0), e.ee_pos.quantile(0.95), e.saturations,
                  e.samples);
    assert_int_equal(e.saturations, 0);
    if (p95 > p95_bound) fail_msg("%s: p95 relative torque error %.3g > %.3g", name, p95, p95_bound);
}

void test_rrr3(void**) { check<3>("rrr3", 1e-3); }
void test_iiwa14(void**) { check<7>("iiwa14", 1e-3); }

// Mass matrix (CRBA) in Q16.16 against double: relative Frobenius error
// ||M_fx - M||_F / ||M||_F over random q within the joint limits (inputs
// quantised once, the reference on the unquantised parameters and q), and no
// saturation.
template <int N>
void check_mass_matrix(const char* name, double p95_bound) {
    using tauq::fx::q16;
    using namespace tauq::model;
    const ChainParams<double, N> pd =
        tauq::plant::to_params<N>(tauq::plant::load_chain(std::string("plant/robots/") + name + ".urdf"));
    const ChainParams<q16, N> pf = convert_params<q16>(pd, [](double v) { return q16::from_double(v); });
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> unit(-1, 1);
    tauq::test::Distribution rel;
    unsigned saturated = 0;
    const int samples = 2000;
    for (int s = 0; s < samples; ++s) {
        VecN<double, N> q;
        VecN<q16, N> qf;
        for (int i = 0; i < N; ++i) {
            const auto& j = pd.joints[i];
            q(i) = j.q_min + (j.q_max - j.q_min) * (0.5 + 0.5 * unit(rng));
            qf(i) = q16::from_double(q(i));
        }
        tauq::fx::clear_status();
        const Eigen::Matrix<double, N, N> Mf = mass_matrix(pf, qf).unaryExpr([](q16 x) { return x.to_double(); });
        if (tauq::fx::status() != 0) ++saturated;
        const Eigen::Matrix<double, N, N> M = mass_matrix(pd, q);
        rel.v.push_back((Mf - M).norm() / M.norm());
        if (Mf != Mf.transpose()) fail_msg("%s: Q16 mass matrix not exactly symmetric", name);
    }
    const double p95 = rel.quantile(0.95);
    print_message("%s: M (CRBA) rel Frobenius err p50 %.2e p95 %.2e max %.2e; saturated states %u/%d\n", name,
                  rel.quantile(0.5), p95, rel.quantile(1.0), saturated, samples);
    assert_int_equal(saturated, 0);
    if (p95 > p95_bound) fail_msg("%s: p95 relative mass-matrix error %.3g > %.3g", name, p95, p95_bound);
}

void test_rrr3_mass_matrix(void**) { check_mass_matrix<3>("rrr3", 1e-3); }
void test_iiwa14_mass_matrix(void**) { check_mass_matrix<7>("iiwa14", 1e-3); }

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_rrr3), cmocka_unit_test(test_iiwa14),
                                       cmocka_unit_test(test_rrr3_mass_matrix),
                                       cmocka_unit_test(test_iiwa14_mass_matrix)};
    return cmocka_run_group_tests_name("model in fixed point", tests, nullptr, nullptr);
}
