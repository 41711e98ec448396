// The firmware self-test, run against the HAL mock: every group must pass and
// the summary line must say so.
#include <cstring>

#include "app/selftest.hpp"
#include "mock/hal_mock.hpp"
#include "support/cmocka.hpp"

namespace {

void test_selftest_passes(void**) {
    tauq::hal::mock::reset();
    const tauq::app::SelftestResult r = tauq::app::run_selftest();
    const char* out = tauq::hal::mock::link_output();
    print_message("%s", out);
    assert_int_equal(r.failed, 0);
    assert_int_equal(r.passed, 10);  // the fixed-point (sin/cos in Q16.16 and Q11.20) and model groups, and the trajectory group
    assert_non_null(std::strstr(out, "self-test: 10 passed, 0 failed\n"));
    assert_non_null(std::strstr(out, "traj Q16 (bit-exact vs host, 8 LSB vs double): ok"));
    assert_null(std::strstr(out, "FAIL"));
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_selftest_passes)};
    return cmocka_run_group_tests_name("firmware self-test", tests, nullptr, nullptr);
}
