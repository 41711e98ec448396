// Base parameters: see base_params.hpp. Host-only linear algebra with
// dynamic Eigen matrices (this file does not include the firmware's Eigen
// configuration, which forbids heap allocation).
#include "host/identify/base_params.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

namespace tauq::identify {

std::vector<double> BaseParameters::of(const std::vector<double>& theta) const {
    const int r = rank(), d = static_cast<int>(dependent.size());
    std::vector<double> beta(static_cast<size_t>(r));
    for (int i = 0; i < r; ++i) {
        double b = theta.at(static_cast<size_t>(independent[static_cast<size_t>(i)]));
        for (int j = 0; j < d; ++j)
            b += k[static_cast<size_t>(i * d + j)] * theta.at(static_cast<size_t>(dependent[static_cast<size_t>(j)]));
        beta[static_cast<size_t>(i)] = b;
    }
    return beta;
}

std::vector<double> BaseParameters::nearest_theta(const std::vector<double>& beta,
                                                  const std::vector<double>& prior) const {
    // min |theta - prior|^2 subject to A theta = beta, A = [1 K] in (independent, dependent) columns:
    // theta = prior + A^T (A A^T)^-1 (beta - A prior).
    const int r = rank(), d = static_cast<int>(dependent.size());
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(r, full);
    for (int i = 0; i < r; ++i) {
        a(i, independent[static_cast<size_t>(i)]) = 1;
        for (int j = 0; j < d; ++j) a(i, dependent[static_cast<size_t>(j)]) = k[static_cast<size_t>(i * d + j)];
    }
    const Eigen::VectorXd p = Eigen::Map<const Eigen::VectorXd>(prior.data(), full);
    const Eigen::VectorXd b = Eigen::Map<const Eigen::VectorXd>(beta.data(), r);
    const Eigen::VectorXd lambda = (a * a.transpose()).ldlt().solve(b - a * p);
    const Eigen::VectorXd theta = p + a.transpose() * lambda;
    return std::vector<double>(theta.data(), theta.data() + full);
}

std::string BaseParameters::describe(int i, const std::vector<std::string>& names) const {
    const int d = static_cast<int>(dependent.size());
    std::string s = names.at(static_cast<size_t>(independent.at(static_cast<size_t>(i))));
    for (int j = 0; j < d; ++j) {
        const double c = k[static_cast<size_t>(i * d + j)];
        if (std::fabs(c) < 1e-9) continue;
        char buf[64];
        std::snprintf(buf, sizeof buf, " %s %.6g ", c < 0 ? "-" : "+", std::fabs(c));
        s += buf + names.at(static_cast<size_t>(dependent[static_cast<size_t>(j)]));
    }
    return s;
}

BaseParameters find_base_parameters(const plant::Chain& chain, const Regressor& y, int samples, double tolerance,
                                    unsigned seed) {
    const int n = chain.dof(), p = y.columns();
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    Eigen::MatrixXd stacked(samples * n, p);
    std::vector<double> q(static_cast<size_t>(n)), qd(q), qdd(q), block(static_cast<size_t>(n * p));
    for (int s = 0; s < samples; ++s) {
        for (int j = 0; j < n; ++j) {
            const model::JointParams<double>& jp = chain.joints[static_cast<size_t>(j)];
            const double lo = std::max(jp.q_min, -M_PI), hi = std::min(jp.q_max, M_PI);
            q[static_cast<size_t>(j)] = 0.5 * (lo + hi) + 0.5 * (hi - lo) * unit(rng);
            qd[static_cast<size_t>(j)] = jp.qd_max * unit(rng);
            qdd[static_cast<size_t>(j)] = 10 * unit(rng);
        }
        y.evaluate(q.data(), qd.data(), qdd.data(), block.data());
        for (int i = 0; i < n; ++i)
            for (int c = 0; c < p; ++c) stacked(s * n + i, c) = block[static_cast<size_t>(i * p + c)];
    }
    // Equilibrate the columns so that the rank test does not depend on units.
    Eigen::VectorXd scale(p);
    for (int c = 0; c < p; ++c) {
        const double nc = stacked.col(c).norm();
        scale(c) = nc > 0 ? nc : 1.0;
        stacked.col(c) /= scale(c);
    }
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(stacked);
    const Eigen::MatrixXd r = qr.matrixR().topRows(p).triangularView<Eigen::Upper>();
    const double r00 = std::fabs(r(0, 0));
    int rank = 0;
    while (rank < p && std::fabs(r(rank, rank)) > tolerance * r00) ++rank;
    if (rank == 0) throw std::runtime_error("the regressor of robot '" + chain.name + "' is zero");
    const Eigen::VectorXi perm = qr.colsPermutation().indices();
    BaseParameters b;
    b.full = p;
    b.tolerance = tolerance;
    for (int i = 0; i < p; ++i) (i < rank ? b.independent : b.dependent).push_back(perm(i));
    const int d = p - rank;
    if (d > 0) {
        // In scaled columns: beta~ = theta~_1 + R1^-1 R2 theta~_2, theta~ = scale .* theta.
        const Eigen::MatrixXd k_scaled = r.topLeftCorner(rank, rank).triangularView<Eigen::Upper>().solve(
            r.topRightCorner(rank, d));
        b.k.resize(static_cast<size_t>(rank * d));
        for (int i = 0; i < rank; ++i)
            for (int j = 0; j < d; ++j) {
                double kij = k_scaled(i, j) * scale(perm(rank + j)) / scale(perm(i));
                if (std::fabs(k_scaled(i, j)) < 1e-10) kij = 0;  // numerical zero
                b.k[static_cast<size_t>(i * d + j)] = kij;
            }
    }
    return b;
}

}  // namespace tauq::identify
