#include "app/selftest.hpp"

#include <cstdint>

#include "app/selftest_model_vectors.gen.hpp"
#include "app/selftest_traj_cases.hpp"
#include "app/selftest_vectors.gen.hpp"
#include "app/text_out.hpp"
#include "fx/eigen.hpp"
#include "fx/fixed.hpp"
#include "fx/sqrt.hpp"
#include "fx/trig.hpp"
#include "model/dynamics.hpp"
#include "robots/iiwa14.gen.hpp"
#include "robots/rrr3.gen.hpp"

namespace tauq::app {

namespace {

namespace v = selftest_vectors;
using fx::q16;

// Tallies one group of checks and prints its line: "name: ok (n checks)" or
// "name: FAIL case i got g want w (tol t)" for the first failure.
class Group {
public:
    explicit Group(const char* name) : name_(name) {}

    void expect(int32_t got, int32_t want, int32_t tol) {
        const int64_t err = int64_t{got} - want;
        if (err > tol || err < -tol) {
            if (failures_ == 0) {
                put(name_);
                put(": FAIL case ");
                put_int(count_);
                put(" got ");
                put_int(got);
                put(" want ");
                put_int(want);
                put(" (tol ");
                put_int(tol);
                put(")\n");
            }
            ++failures_;
        }
        ++count_;
    }
    void expect_true(bool ok) { expect(ok ? 1 : 0, 1, 0); }

    void finish(SelftestResult& r) {
        if (failures_ == 0) {
            put(name_);
            put(": ok (");
            put_int(count_);
            put(" checks)\n");
            ++r.passed;
        } else {
            ++r.failed;
        }
    }

private:
    const char* name_;
    int count_ = 0;
    int failures_ = 0;
};

template <typename Op, unsigned N>
void check_binary(const char* name, const v::BinaryCase (&cases)[N], Op op, SelftestResult& r) {
    Group g(name);
    for (const auto& c : cases) {
        fx::clear_status();
        const q16 out = op(q16::from_raw(c.a), q16::from_raw(c.b));
        g.expect(out.raw(), c.expect, 0);
        g.expect_true((fx::status() != 0) == c.flagged);
    }
    g.finish(r);
}

// sin, cos and sincos of one format against its vectors, within 1 LSB.
template <typename Q, unsigned N>
void check_sin_cos(const char* name, const v::TrigCase (&cases)[N], SelftestResult& r) {
    Group g(name);
    for (const auto& c : cases) {
        const Q x = Q::from_raw(c.x);
        g.expect(fx::sin(x).raw(), c.sin, 1);
        g.expect(fx::cos(x).raw(), c.cos, 1);
        const auto sc = fx::sincos(x);
        g.expect(sc.sin.raw(), c.sin, 1);
        g.expect(sc.cos.raw(), c.cos, 1);
    }
    g.finish(r);
}

void check_trig(SelftestResult& r) {
    check_sin_cos<q16>("sin/cos (tol 1 LSB)", v::kTrig, r);
    check_sin_cos<fx::Fixed<20>>("sin/cos Q11.20 (tol 1 LSB)", v::kTrigQ20, r);

    Group a("atan2 (tol 4 LSB)");
    for (const auto& c : v::kAtan2) a.expect(fx::atan2(q16::from_raw(c.y), q16::from_raw(c.x)).raw(), c.angle, 4);
    a.finish(r);
}

void check_sqrt(SelftestResult& r) {
    Group g("sqrt (tol 1 LSB)");
    for (const auto& c : v::kSqrt) g.expect(fx::sqrt(q16::from_raw(c.x)).raw(), c.root, 1);
    g.finish(r);
}

void check_solve(SelftestResult& r) {
    Group g("3x3 LDLT solve (tol 8 LSB)");
    Eigen::Matrix<q16, 3, 3> A;
    Eigen::Matrix<q16, 3, 1> b;
    for (int i = 0; i < 3; ++i) {
        b(i) = q16::from_raw(v::kSolveB[i]);
        for (int j = 0; j < 3; ++j) A(i, j) = q16::from_raw(v::kSolveA[3 * i + j]);
    }
    const Eigen::Matrix<q16, 3, 1> x = A.ldlt().solve(b);
    for (int i = 0; i < 3; ++i) g.expect(x(i).raw(), v::kSolveX[i], 8);
    const Eigen::Matrix<q16, 3, 1> y = A.inverse() * b;
    for (int i = 0; i < 3; ++i) g.expect(y(i).raw(), v::kSolveX[i], 8);
    g.finish(r);
}

template <unsigned N>
void expect_model(Group& g, const int32_t* got, const selftest_model_vectors::ModelCase (&cases)[N]) {
    for (unsigned i = 0; i < N; ++i) {
        g.expect(got[i], cases[i].exact, 0);
        g.expect(got[i], cases[i].reference, cases[i].tol);
    }
}

// The model algorithms on the generated tables: bit-exact against the host
// build of the same code, and close to double.
void check_model(SelftestResult& r) {
    namespace mv = selftest_model_vectors;
    using model::VecN;
    Group g("model Q16 (bit-exact vs host, ~1e-3 vs double)");
    VecN<q16, 7> state[3];
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 7; ++i) state[k](i) = q16::from_raw(mv::kIiwaStateRaw[k][i]);
    fx::clear_status();
    const VecN<q16, 7> tau = model::rnea(robots::iiwa14::kParamsQ16, state[0], state[1], state[2]);
    int32_t raw[9];
    for (int i = 0; i < 7; ++i) raw[i] = tau(i).raw();
    expect_model(g, raw, mv::kIiwaRnea);
    VecN<q16, 3> q;
    for (int i = 0; i < 3; ++i) q(i) = q16::from_raw(mv::kRrr3QRaw[i]);
    const auto M = model::mass_matrix(robots::rrr3::kParamsQ16, q);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) raw[3 * i + j] = M(i, j).raw();
    expect_model(g, raw, mv::kRrr3Mass);
    g.expect_true(fx::status() == 0);
    g.finish(r);
}

// The trajectory generators: an S-curve joint move and seed 000's circle,
// bit-exact against the host build and within 8 LSB of double.
void check_traj(SelftestResult& r) {
    namespace mv = selftest_model_vectors;
    namespace tc = traj_cases;
    Group g("traj Q16 (bit-exact vs host, 8 LSB vs double)");
    fx::clear_status();
    const traj::JointMove<q16, 3> joint = tc::scurve_move<q16>();
    const traj::CartesianMove<q16> circle = tc::seed_circle<q16>();
    for (int s = 0; s < tc::kSamples; ++s) {
        q16 a[9], b[9];
        tc::joint_values(joint, tc::kSampleTicks[s], a);
        tc::circle_values(circle, tc::kSampleTicks[s], b);
        for (int i = 0; i < 9; ++i) {
            const auto& ja = mv::kTrajScurve[9 * s + i];
            const auto& cb = mv::kTrajCircle[9 * s + i];
            g.expect(a[i].raw(), ja.exact, 0);
            g.expect(a[i].raw(), ja.reference, ja.tol);
            g.expect(b[i].raw(), cb.exact, 0);
            g.expect(b[i].raw(), cb.reference, cb.tol);
        }
    }
    g.expect_true(fx::status() == 0);
    g.finish(r);
}

}  // namespace

SelftestResult run_selftest() {
    SelftestResult r;
    put("tauq self-test: Q16.16\n");
    check_binary("add", v::kAdd, [](q16 a, q16 b) { return a + b; }, r);
    check_binary("mul", v::kMul, [](q16 a, q16 b) { return a * b; }, r);
    check_binary("div", v::kDiv, [](q16 a, q16 b) { return a / b; }, r);
    check_trig(r);
    check_sqrt(r);
    check_solve(r);
    check_model(r);
    check_traj(r);
    put("self-test: ");
    put_int(r.passed);
    put(" passed, ");
    put_int(r.failed);
    put(" failed\n");
    return r;
}

}  // namespace tauq::app
