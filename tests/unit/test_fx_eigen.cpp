// Eigen with Fixed<16>: products, transposes, 3x3 inverse, LDLT and LLT solves
// for sizes 2..7, each against the same computation in double.
#include <cmath>
#include <random>

#include "fx/eigen.hpp"
// after fx/eigen.hpp: the test builds random rotations in double
#include <Eigen/QR>
#include "support/cmocka.hpp"

namespace {

using tauq::fx::q16;
namespace fx = tauq::fx;

template <int R, int C>
using MatF = Eigen::Matrix<q16, R, C>;
template <int R, int C>
using MatD = Eigen::Matrix<double, R, C>;

template <int R, int C>
MatF<R, C> to_fx(const MatD<R, C>& m) {
    return m.unaryExpr([](double v) { return q16::from_double(v); });
}
template <int R, int C>
MatD<R, C> to_double(const MatF<R, C>& m) {
    return m.unaryExpr([](q16 v) { return v.to_double(); });
}

// SPD with eigenvalues in [lo, lo + spread]: A = Q diag Q^T from a random rotation.
template <int N>
MatD<N, N> random_spd(std::mt19937& rng, double lo, double spread) {
    std::uniform_real_distribution<double> u(-1, 1);
    MatD<N, N> m;
    for (int i = 0; i < N; ++i)
        for (int j = 0; j < N; ++j) m(i, j) = u(rng);
    Eigen::HouseholderQR<MatD<N, N>> qr(m);
    const MatD<N, N> q = qr.householderQ();
    MatD<N, 1> d;
    for (int i = 0; i < N; ++i) d(i) = lo + spread * (0.5 + 0.5 * u(rng));
    return q * d.asDiagonal() * q.transpose();
}

template <int N>
void check_solves(std::mt19937& rng, double tol) {
    std::uniform_real_distribution<double> u(-2, 2);
    for (int trial = 0; trial < 50; ++trial) {
        const MatF<N, N> A = to_fx(random_spd<N>(rng, 0.5, 4.0));
        MatD<N, 1> bd;
        for (int i = 0; i < N; ++i) bd(i) = u(rng);
        const MatF<N, 1> b = to_fx(bd);
        // Reference: the same (quantised) system solved in double.
        const MatD<N, 1> want = to_double(A).ldlt().solve(to_double(b));
        fx::clear_status();
        const MatD<N, 1> got_ldlt = to_double<N, 1>(A.ldlt().solve(b));
        const MatD<N, 1> got_llt = to_double<N, 1>(A.llt().solve(b));
        assert_int_equal(fx::status(), 0);
        const double e1 = (got_ldlt - want).cwiseAbs().maxCoeff() * 65536;
        const double e2 = (got_llt - want).cwiseAbs().maxCoeff() * 65536;
        if (e1 > tol || e2 > tol) fail_msg("N=%d trial %d: LDLT err %.1f LSB, LLT err %.1f LSB > %.1f", N, trial, e1, e2, tol);
    }
}

void test_ldlt_llt_solves(void**) {
    std::mt19937 rng(11);
    // Condition number <= 9: errors stay within a few tens of LSB.
    check_solves<2>(rng, 16);
    check_solves<3>(rng, 16);
    check_solves<4>(rng, 24);
    check_solves<5>(rng, 24);
    check_solves<6>(rng, 32);
    check_solves<7>(rng, 32);
}

void test_products_and_transpose(void**) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-3, 3);
    MatD<7, 7> ad;
    MatD<7, 3> bd;
    for (int i = 0; i < 7; ++i) {
        for (int j = 0; j < 7; ++j) ad(i, j) = u(rng);
        for (int j = 0; j < 3; ++j) bd(i, j) = u(rng);
    }
    const MatF<7, 7> a = to_fx(ad);
    const MatF<7, 3> b = to_fx(bd);
    const MatD<7, 3> want = to_double(a) * to_double(b);
    const MatF<7, 3> got = a * b;
    // 7 products each rounded by at most 0.5 LSB.
    assert_true((to_double(got) - want).cwiseAbs().maxCoeff() * 65536 <= 3.5 + 1e-9);
    const MatF<3, 7> bt = b.transpose();
    assert_true(bt(2, 6) == b(6, 2));
    const MatD<3, 3> gram = to_double(b).transpose() * to_double(b);
    const MatF<3, 3> gram_fx = b.transpose() * b;
    assert_true((to_double(gram_fx) - gram).cwiseAbs().maxCoeff() * 65536 <= 3.5 + 1e-9);
    const q16 dot = b.col(0).dot(b.col(1));
    assert_true(std::fabs(dot.to_double() - gram(0, 1)) * 65536 <= 3.5 + 1e-9);
}

void test_inverse_3x3(void**) {
    std::mt19937 rng(9);
    for (int trial = 0; trial < 100; ++trial) {
        const MatF<3, 3> A = to_fx(random_spd<3>(rng, 1.0, 3.0));
        const MatD<3, 3> want = to_double(A).inverse();
        const MatD<3, 3> got = to_double<3, 3>(A.inverse());
        const double err = (got - want).cwiseAbs().maxCoeff() * 65536;
        if (err > 16) fail_msg("trial %d: inverse error %.1f LSB", trial, err);
    }
}

void test_traits(void**) {
    assert_int_equal(std::numeric_limits<q16>::min().raw(), 1);  // smallest positive
    assert_int_equal(std::numeric_limits<q16>::lowest().raw(), INT32_MIN);
    assert_int_equal(Eigen::NumTraits<q16>::epsilon().raw(), 1);
    assert_int_equal(Eigen::NumTraits<q16>::dummy_precision().raw(), 16);
    const MatF<3, 3> I = MatF<3, 3>::Identity();
    assert_true(I.isApprox(I * I));
    assert_int_equal(I.trace().raw(), 3 << 16);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_ldlt_llt_solves),
        cmocka_unit_test(test_products_and_transpose),
        cmocka_unit_test(test_inverse_3x3),
        cmocka_unit_test(test_traits),
    };
    return cmocka_run_group_tests_name("fx with Eigen", tests, nullptr, nullptr);
}
