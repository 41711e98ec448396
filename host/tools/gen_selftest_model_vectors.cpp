// Writes the model and trajectory part of the firmware self-test: iiwa14
// RNEA, rrr3 M(q), an S-curve joint move and seed 000's circle in Q16.16
// computed here on the host by the same firmware code (the target must
// reproduce them bit for bit: host and image run identical integer
// arithmetic), and the double results with a tolerance (fixed vs double).
#include <cmath>
#include <cstdio>

#include "generated_header.hpp"

#include "fx/eigen.hpp"
#include "app/selftest_traj_cases.hpp"
#include "model/dynamics.hpp"
#include "robots/iiwa14.gen.hpp"
#include "robots/rrr3.gen.hpp"

namespace {

using tauq::fx::q16;
using namespace tauq::model;

template <int N>
VecN<q16, N> quantise(const double (&v)[N]) {
    VecN<q16, N> r;
    for (int i = 0; i < N; ++i) r(i) = q16::from_double(v[i]);
    return r;
}

template <int N>
VecN<double, N> as_double(const VecN<q16, N>& v) {
    return v.unaryExpr([](q16 x) { return x.to_double(); });
}

bool g_out_of_tolerance = false;

void emit(std::FILE* out, const char* name, const int32_t* exact, const double* ref, int n, double min_tol = 64.0) {
    std::fprintf(out, "constexpr ModelCase %s[] = {\n", name);
    for (int i = 0; i < n; ++i) {
        const double ref_lsb = ref[i] * 65536;
        const long tol = std::lround(std::fmax(min_tol, std::fabs(ref_lsb) * 1e-3));
        if (std::fabs(exact[i] - ref_lsb) > tol) {
            std::fprintf(stderr, "%s[%d]: Q16 %ld vs double %.1f LSB beyond %ld\n", name, i, static_cast<long>(exact[i]),
                         ref_lsb, tol);
            g_out_of_tolerance = true;
        }
        std::fprintf(out, "    {%ld, %ld, %ld},\n", static_cast<long>(exact[i]), std::lround(ref_lsb), tol);
    }
    std::fprintf(out, "};\n");
}

}  // namespace

int main(int argc, char** argv) {
    std::FILE* out = tauq::tools::open_generated_header(argc, argv, "host/tools/gen_selftest_model_vectors.cpp");
    if (!out) return 2;
    std::fprintf(out,
                 "namespace tauq::app::selftest_model_vectors {\n"
                 "// exact: Q16.16 raw from the host build of the same code; reference: double, with tolerance\n"
                 "struct ModelCase { int32_t exact, reference, tol; };\n");

    // iiwa14: a brisk state inside the limits.
    const double q7[7] = {0.3, -0.7, 1.1, 1.2, -0.4, 0.9, -1.5};
    const double qd7[7] = {0.5, -0.4, 0.8, -0.6, 1.0, -1.2, 1.5};
    const double qdd7[7] = {1.0, -2.0, 1.5, 0.5, -1.0, 2.0, -0.5};
    std::fprintf(out, "constexpr int32_t kIiwaStateRaw[3][7] = {\n");
    for (const double* v : {q7, qd7, qdd7}) {
        std::fprintf(out, "    {");
        for (int i = 0; i < 7; ++i) std::fprintf(out, "%ld, ", static_cast<long>(q16::from_double(v[i]).raw()));
        std::fprintf(out, "},\n");
    }
    std::fprintf(out, "};\n");
    const auto& pf = tauq::robots::iiwa14::kParamsQ16;
    const auto& pd = tauq::robots::iiwa14::kParams;
    const VecN<q16, 7> tau_f = rnea(pf, quantise(q7), quantise(qd7), quantise(qdd7));
    const VecN<double, 7> tau_d = rnea(pd, as_double(quantise(q7)), as_double(quantise(qd7)), as_double(quantise(qdd7)));
    int32_t exact[49];
    double ref[49];
    for (int i = 0; i < 7; ++i) exact[i] = tau_f(i).raw(), ref[i] = tau_d(i);
    emit(out, "kIiwaRnea", exact, ref, 7);

    // rrr3: the seed's initial pose q0 = (0, pi/4, -pi/2).
    const double q3[3] = {0, 0.78539816339744831, -1.5707963267948966};
    std::fprintf(out, "constexpr int32_t kRrr3QRaw[3] = {");
    for (double v : q3) std::fprintf(out, "%ld, ", static_cast<long>(q16::from_double(v).raw()));
    std::fprintf(out, "};\n");
    const auto M_f = mass_matrix(tauq::robots::rrr3::kParamsQ16, quantise(q3));
    const auto M_d = mass_matrix(tauq::robots::rrr3::kParams, as_double(quantise(q3)));
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) exact[3 * i + j] = M_f(i, j).raw(), ref[3 * i + j] = M_d(i, j);
    emit(out, "kRrr3Mass", exact, ref, 9);

    // Trajectories: 9 values at each sample tick; Q16 within 8 LSB of double.
    namespace tc = tauq::app::traj_cases;
    int32_t traj_exact[tc::kSamples * 9];
    double traj_ref[tc::kSamples * 9];
    const auto joint_f = tc::scurve_move<q16>();
    const auto joint_d = tc::scurve_move<double>();
    const auto circle_f = tc::seed_circle<q16>();
    const auto circle_d = tc::seed_circle<double>();
    for (int pass = 0; pass < 2; ++pass) {
        for (int s = 0; s < tc::kSamples; ++s) {
            q16 f[9];
            double d[9];
            if (pass == 0) {
                tc::joint_values(joint_f, tc::kSampleTicks[s], f);
                tc::joint_values(joint_d, tc::kSampleTicks[s], d);
            } else {
                tc::circle_values(circle_f, tc::kSampleTicks[s], f);
                tc::circle_values(circle_d, tc::kSampleTicks[s], d);
            }
            for (int i = 0; i < 9; ++i) traj_exact[9 * s + i] = f[i].raw(), traj_ref[9 * s + i] = d[i];
        }
        emit(out, pass == 0 ? "kTrajScurve" : "kTrajCircle", traj_exact, traj_ref, tc::kSamples * 9, 8.0);
    }
    std::fprintf(out, "}  // namespace tauq::app::selftest_model_vectors\n");
    if (g_out_of_tolerance) return 1;
    return std::fclose(out) == 0 ? 0 : 1;
}
