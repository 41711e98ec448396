// Firmware code must not allocate: run it with counting operator new/delete
// and (outside ASan, which owns malloc) counting malloc/calloc/realloc, and
// assert the count stays at zero. A canary proves the counters do count.
#include <cstdlib>
#include <new>
#include <vector>

#include "app/selftest.hpp"
#include "fx/eigen.hpp"
#include "fx/trig.hpp"
#include "mock/hal_mock.hpp"
#include "support/cmocka.hpp"

namespace {
unsigned long g_allocations = 0;
}  // namespace

void* operator new(std::size_t n) {
    ++g_allocations;
    void* p = std::malloc(n ? n : 1);
    if (!p) std::abort();
    return p;
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

#if !defined(__SANITIZE_ADDRESS__)
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);
void* malloc(std::size_t n) {
    ++g_allocations;
    return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t m) {
    ++g_allocations;
    return __libc_calloc(n, m);
}
void* realloc(void* p, std::size_t n) {
    ++g_allocations;
    return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
}
#endif

namespace {

using tauq::fx::q16;

void test_counter_counts(void**) {
    const unsigned long before = g_allocations;
    std::vector<int> v(100);
    v[3] = 1;
    assert_true(g_allocations > before);
}

void test_firmware_math_and_selftest_do_not_allocate(void**) {
    tauq::hal::mock::reset();
    Eigen::Matrix<q16, 7, 7> A = Eigen::Matrix<q16, 7, 7>::Identity() * q16(2);
    A(0, 1) = A(1, 0) = q16::from_ratio(1, 4);
    Eigen::Matrix<q16, 7, 1> b = Eigen::Matrix<q16, 7, 1>::Ones();
    const unsigned long before = g_allocations;

    const tauq::app::SelftestResult r = tauq::app::run_selftest();
    const Eigen::Matrix<q16, 7, 1> x = A.ldlt().solve(b);
    const Eigen::Matrix<q16, 7, 7> AtA = A.transpose() * A;
    const q16 s = tauq::fx::sin(x(0)) + tauq::fx::atan2(x(1), AtA(2, 2));

    const unsigned long during = g_allocations - before;
    assert_int_equal(r.failed, 0);
    assert_true(s.raw() != 0);
    assert_int_equal(during, 0);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_counter_counts),
        cmocka_unit_test(test_firmware_math_and_selftest_do_not_allocate),
    };
    return cmocka_run_group_tests_name("no allocation", tests, nullptr, nullptr);
}
