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

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_rrr3), cmocka_unit_test(test_iiwa14)};
    return cmocka_run_group_tests_name("model in fixed point", tests, nullptr, nullptr);
}
