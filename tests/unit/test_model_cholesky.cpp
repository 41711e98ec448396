// model::cholesky_solve (firmware/model/cholesky.hpp) against Eigen's LLT
// in double on random damped Gram matrices A = J J^T + lambda^2 1 (the
// systems the damped pseudoinverse and the IK step solve), in double and
// Q16.16, and its failure on matrices that are not positive definite.
#include <cmath>
#include <random>

#include "fx/eigen.hpp"
#include "model/cholesky.hpp"
#include "support/cmocka.hpp"

namespace {

using namespace tauq;
using q16 = fx::Fixed<16>;
using M6 = Eigen::Matrix<double, 6, 6>;
using V6 = Eigen::Matrix<double, 6, 1>;

// J with entries in [-1, 1] (reach ~1 m, unit axes), 6 x 7 like iiwa14's.
M6 damped_gram(std::mt19937& rng, double lambda2) {
    std::uniform_real_distribution<double> u(-1, 1);
    Eigen::Matrix<double, 6, 7> j;
    for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 7; ++c) j(r, c) = u(rng);
    return j * j.transpose() + lambda2 * M6::Identity();
}

void test_double_matches_eigen_llt(void**) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    double worst = 0;
    for (int trial = 0; trial < 500; ++trial) {
        const M6 a = damped_gram(rng, 1e-2);
        V6 b;
        for (int k = 0; k < 6; ++k) b(k) = u(rng);
        V6 x;
        assert_true((model::cholesky_solve<double, 6>(a, b, x)));
        const V6 ref = a.llt().solve(b);
        worst = std::max(worst, (x - ref).norm() / ref.norm());
    }
    print_message("double: worst relative difference to Eigen LLT %.2e (bound 1e-10)\n", worst);
    assert_true(worst < 1e-10);
}

// Q16.16 against the double solution of the same (rounded) system: the
// error is the conditioning of A times the input rounding; with lambda^2 =
// 0.05 (cond(A) <= ~400 here) the bound is 2e-3 relative, against ~1e-4
// typical.
void test_q16_close_to_double(void**) {
    std::mt19937 rng(12);
    std::uniform_real_distribution<double> u(-1, 1);
    double worst = 0, worst_eigen = 0;
    for (int trial = 0; trial < 500; ++trial) {
        const M6 ad = damped_gram(rng, 0.05);
        Eigen::Matrix<q16, 6, 6> a;
        Eigen::Matrix<q16, 6, 1> b;
        for (int r = 0; r < 6; ++r) {
            b(r) = q16::from_double(u(rng));
            for (int c = 0; c < 6; ++c) a(r, c) = q16::from_double(ad(r, c));
        }
        M6 a_back;
        V6 b_back;
        for (int r = 0; r < 6; ++r) {
            b_back(r) = b(r).to_double();
            for (int c = 0; c < 6; ++c) a_back(r, c) = a(r, c).to_double();
        }
        Eigen::Matrix<q16, 6, 1> x;
        fx::clear_status();
        assert_true((model::cholesky_solve<q16, 6>(a, b, x)));
        assert_true(fx::status() == 0);
        const V6 ref = a_back.llt().solve(b_back);
        V6 xd;
        for (int k = 0; k < 6; ++k) xd(k) = x(k).to_double();
        worst = std::max(worst, (xd - ref).norm() / ref.norm());
        const Eigen::Matrix<q16, 6, 1> xe = a.llt().solve(b);  // Eigen's LLT on Fixed, for comparison
        for (int k = 0; k < 6; ++k) xd(k) = xe(k).to_double();
        worst_eigen = std::max(worst_eigen, (xd - ref).norm() / ref.norm());
    }
    print_message("Q16.16: worst relative error against double %.2e (bound 2e-3; Eigen's LLT on Fixed: %.2e)\n",
                  worst, worst_eigen);
    assert_true(worst < 2e-3);
}

// Not positive definite (a negative or a zero pivot): false, x untouched,
// as Eigen's LLT reports.
void test_not_positive_definite_fails(void**) {
    const V6 b = V6::Ones();
    V6 x = V6::Constant(7);
    M6 indefinite = M6::Identity();
    indefinite(3, 3) = -1;
    assert_false((model::cholesky_solve<double, 6>(indefinite, b, x)));
    assert_true(x == V6::Constant(7));
    // rank 5 exactly in Q16.16: row and column 2 zero
    Eigen::Matrix<q16, 6, 6> sq = Eigen::Matrix<q16, 6, 6>::Identity();
    sq(2, 2) = q16(0);
    sq(0, 1) = sq(1, 0) = q16::from_double(0.5);
    const Eigen::Matrix<q16, 6, 1> seven = Eigen::Matrix<q16, 6, 1>::Constant(q16(7));
    Eigen::Matrix<q16, 6, 1> xq = seven;
    assert_false((model::cholesky_solve<q16, 6>(sq, Eigen::Matrix<q16, 6, 1>::Constant(q16(1)), xq)));
    assert_true(xq == seven);
    assert_true((Eigen::LLT<Eigen::Matrix<q16, 6, 6>>(sq).info() != Eigen::Success));
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_double_matches_eigen_llt),
        cmocka_unit_test(test_q16_close_to_double),
        cmocka_unit_test(test_not_positive_definite_fails),
    };
    return cmocka_run_group_tests_name("model cholesky_solve", tests, nullptr, nullptr);
}
