// The firmware's Q11.20 end-effector position against double's along a
// logged iiwa14 run (log.csv of `tauq sil`), split by source: the forward
// kinematics' arithmetic, the joints' local poses, the parameters' rounding,
// q's rounding from the encoder counts (2^20 a turn, as the `ideal` sensors),
// and the Q4.27 variants (model/fine_kinematics.hpp's recursion among them).
// docs/fixed-point.md, "What limits double". Run:
//   make fk-along-log && build/host/bin/fk_along_log out/iiwa14_os_circle_cubic/log.csv
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fx/eigen.hpp"  // before any Eigen header
#include "app/joint_estimator.hpp"
#include "model/fine_kinematics.hpp"
#include "model/kinematics.hpp"
#include "model/params_convert.hpp"
#include "robots/iiwa14.gen.hpp"

namespace {

using namespace tauq;
using F = fx::Fixed<20>;
using K = fx::Fixed<27>;
constexpr int N = 7;
constexpr int kCountsPerRev = 1 << 20;

struct Stat {
    double max = 0, sum2 = 0;
    int n = 0;
    void add(const Eigen::Vector3d& e) {
        max = std::fmax(max, e.norm());
        sum2 += e.squaredNorm();
        ++n;
    }
    void print(const char* what) const {
        std::printf("| %s | %.2f | %.2f |\n", what, n ? std::sqrt(sum2 / n) * 1e6 : 0.0, max * 1e6);
    }
};

template <typename T>
Eigen::Vector3d in_double(const model::Vec3<T>& v) {
    Eigen::Vector3d r;
    for (int a = 0; a < 3; ++a) {
        if constexpr (fx::kIsFixed<T>) {
            r(a) = v(a).to_double();
        } else {
            r(a) = v(a);
        }
    }
    return r;
}

template <typename T, typename S>
model::VecN<double, N> in_double(const model::VecN<S, N>& q) {
    model::VecN<double, N> r;
    for (int i = 0; i < N; ++i) r(i) = q(i).to_double();
    return r;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: fk_along_log LOG.csv...   (iiwa14 runs of tauq sil)\n");
        return 2;
    }
    const auto& pd = robots::iiwa14::kParams;
    const auto pf = model::convert_params<F>(pd, [](double v) { return F::from_double(v); });
    const auto pfd = model::convert_params<double>(pf, [](F v) { return v.to_double(); });  // rounded, in double
    const auto pk = model::convert_params<K>(pd, [](double v) { return K::from_double(v); });
    const auto pkw = model::convert_params<K>(pf, [](F v) { return fx::convert<K>(v); });  // widened
    const app::detail::CountsToUnits<F> to_q(app::EncoderScale{kCountsPerRev, true});
    Stat total, arith, local, params, qround, chain_w, chain_wf, chain_k, recursion, encoder;
    for (int f = 1; f < argc; ++f) {
        std::ifstream in(argv[f]);
        if (!in) {
            std::fprintf(stderr, "fk_along_log: cannot read %s\n", argv[f]);
            return 2;
        }
        std::string line;
        std::getline(in, line);  // t,q1..q7,...
        while (std::getline(in, line)) {
            std::stringstream ss(line);
            std::string cell;
            std::getline(ss, cell, ',');  // t
            model::VecN<double, N> q, qc;
            model::VecN<F, N> qf;
            uint32_t frac[N];
            for (int i = 0; i < N; ++i) {
                std::getline(ss, cell, ',');
                q(i) = std::stod(cell);
                const auto c = static_cast<int32_t>(std::lround(q(i) * kCountsPerRev / (2 * M_PI)));
                qc(i) = c * 2 * M_PI / kCountsPerRev;
                qf(i) = to_q(c);
                frac[i] = static_cast<uint32_t>(std::llround(std::ldexp(qc(i), 32)));
            }
            const model::VecN<double, N> qfd = in_double<double>(qf);
            const model::VecN<K, N> qk_fine = model::fine_angles<K>(qf, frac);
            model::VecN<K, N> qk_tick;
            for (int i = 0; i < N; ++i) qk_tick(i) = fx::convert<K>(qf(i));
            const Eigen::Vector3d at_counts = model::forward_kinematics(pd, qc).ee_pos;
            const Eigen::Vector3d at_qf = model::forward_kinematics(pd, qfd).ee_pos;
            const Eigen::Vector3d rounded_params = model::forward_kinematics(pfd, qfd).ee_pos;
            const Eigen::Vector3d fixed = in_double(model::forward_kinematics(pf, qf).ee_pos);
            // the local poses in Q11.20, chained in double
            const model::LocalPoses<F, N> lf = model::local_poses(pf, qf);
            model::LocalPoses<double, N> ld;
            for (int i = 0; i < N; ++i)
                for (int r = 0; r < 3; ++r) {
                    ld.joint[i].pos(r) = lf.joint[i].pos(r).to_double();
                    for (int c = 0; c < 3; ++c) ld.joint[i].rot(r, c) = lf.joint[i].rot(r, c).to_double();
                }
            total.add(fixed - at_counts);
            arith.add(fixed - rounded_params);
            local.add(Eigen::Vector3d(model::forward_kinematics(pfd, ld).ee_pos) - rounded_params);
            params.add(rounded_params - at_qf);
            qround.add(at_qf - at_counts);
            chain_w.add(in_double(model::forward_kinematics(pkw, qk_tick).ee_pos) - at_counts);
            chain_wf.add(in_double(model::forward_kinematics(pkw, qk_fine).ee_pos) - at_counts);
            chain_k.add(in_double(model::forward_kinematics(pk, qk_fine).ee_pos) - at_counts);
            recursion.add(in_double(model::fine_ee_position_in(pf, qf, frac)) - at_counts);
            encoder.add(at_counts - Eigen::Vector3d(model::forward_kinematics(pd, q).ee_pos));
        }
    }
    std::printf("| the firmware's EE position at the measured counts, against double's | RMS µm | max µm |\n|---|---:|---:|\n");
    total.print("Q11.20 FK, Q11.20 q");
    arith.print("· its arithmetic (same rounded parameters, same q, in double)");
    local.print("· of which the joints' local poses (sin/cos, R0 Rz)");
    params.print("· the parameters' Q11.20 rounding");
    qround.print("· q: counts -> Q11.20");
    chain_w.print("Q4.27 chain, Q11.20 parameters widened, Q11.20 q");
    chain_wf.print("Q4.27 chain, Q11.20 parameters widened, q from the encoder's fine angle");
    chain_k.print("Q4.27 chain and parameters, fine q");
    recursion.print("model::fine_ee_position_in (Q4.27 recursion, widened parameters, fine q; in Q11.20)");
    encoder.print("(the encoder itself: double FK at the counts against the true q)");
    return 0;
}
