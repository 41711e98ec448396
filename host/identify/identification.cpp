// Identification: see identification.hpp. Host-only linear algebra with
// dynamic Eigen matrices (no firmware Eigen configuration in this file).
#include "host/identify/identification.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace tauq::identify {
namespace {

// The second difference per sample^2 at x[first] of the cubic fitted (least
// squares) to x[first], x[first + step], ... (count samples): the curvature
// at an end (a cubic, so that the curvature is the end's, not the window's mean).
double end_curvature(const std::vector<double>& x, std::ptrdiff_t first, std::ptrdiff_t step, std::size_t count) {
    Eigen::Matrix4d ata = Eigen::Matrix4d::Zero();
    Eigen::Vector4d atb = Eigen::Vector4d::Zero();
    const double scale = static_cast<double>(count);  // t in [0, 1): a well-conditioned fit
    for (std::size_t i = 0; i < count; ++i) {
        const double t = static_cast<double>(i) / scale;
        const Eigen::Vector4d row(1, t, t * t, t * t * t);
        ata += row * row.transpose();
        atb += row * x[static_cast<size_t>(first + step * static_cast<std::ptrdiff_t>(i))];
    }
    return 2 * ata.ldlt().solve(atb)(2) / (scale * scale);
}

// Second-order Butterworth low-pass (bilinear transform), run forward then
// backward over x padded at both ends by odd reflection, each pass started
// at rest on its first value: zero phase, no start-up transient. Odd
// reflection continues x with its slope but flips its curvature; with
// `keep_curvature` (positions) the curvature at each end (of a cubic fitted
// to the last 2 / cutoff) is added back, so a log that ends while
// accelerating keeps its acceleration at the ends instead of filtering
// towards 0 there.
void zero_phase_lowpass(std::vector<double>& x, double cutoff_hz, double rate_hz, bool keep_curvature = false) {
    const std::size_t n = x.size();
    if (cutoff_hz <= 0 || n < 3) return;
    const double k = std::tan(M_PI * cutoff_hz / rate_hz);
    const double norm = 1 / (1 + std::sqrt(2.0) * k + k * k);
    const double b0 = k * k * norm, b1 = 2 * b0, b2 = b0;
    const double a1 = 2 * (k * k - 1) * norm, a2 = (1 - std::sqrt(2.0) * k + k * k) * norm;
    const std::size_t pad = std::min(n - 1, static_cast<std::size_t>(std::ceil(3 * rate_hz / cutoff_hz)));
    double c0 = 0, c1 = 0;  // second differences at the start and at the end
    if (keep_curvature) {
        const std::size_t fit = std::min(n, std::max<std::size_t>(4, static_cast<std::size_t>(std::ceil(2 * rate_hz / cutoff_hz))));
        c0 = end_curvature(x, 0, 1, fit);
        c1 = end_curvature(x, static_cast<std::ptrdiff_t>(n - 1), -1, fit);
    }
    std::vector<double> y;
    y.reserve(n + 2 * pad);
    for (std::size_t i = pad; i >= 1; --i) y.push_back(2 * x[0] - x[i] + c0 * static_cast<double>(i * i));
    y.insert(y.end(), x.begin(), x.end());
    for (std::size_t i = 1; i <= pad; ++i) y.push_back(2 * x[n - 1] - x[n - 1 - i] + c1 * static_cast<double>(i * i));
    const auto pass = [&](auto begin, auto end) {
        double x1 = *begin, x2 = *begin, y1 = *begin, y2 = *begin;
        for (auto it = begin; it != end; ++it) {
            const double in = *it;
            const double out = b0 * in + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
            x2 = x1, x1 = in, y2 = y1, y1 = out;
            *it = out;
        }
    };
    pass(y.begin(), y.end());
    pass(y.rbegin(), y.rend());
    std::copy(y.begin() + static_cast<std::ptrdiff_t>(pad), y.begin() + static_cast<std::ptrdiff_t>(pad + n),
              x.begin());
}

// The kept samples' stride: `decimate`, or from the cutoff rate / (10 cutoff).
int stride(const FilterOptions& opt, double rate) {
    if (opt.decimate > 0) return opt.decimate;
    // Rounded: a rate from the difference of two times is 1000.0000001 or 999.9999999 Hz.
    return opt.cutoff_hz > 0 ? std::max(1, static_cast<int>(std::lround(rate / (10 * opt.cutoff_hz)))) : 1;
}

}  // namespace

Trajectory prepare(const Log& log, const FilterOptions& opt) {
    const int n = log.dof;
    const std::size_t m = log.size();
    if (m < 16) throw std::runtime_error(log.file + ": too short to identify from (" + std::to_string(m) + " samples)");
    // The period of the first two rows; every row must keep it (line k + 2: the header is line 1).
    const double h = log.t[1] - log.t[0];
    if (!(h > 0)) throw std::runtime_error(log.file + ":3: column 't': time does not increase");
    for (std::size_t k = 1; k < m; ++k)
        if (std::fabs(log.t[k] - log.t[k - 1] - h) > 1e-3 * h + 1e-9)
            throw std::runtime_error(log.file + ":" + std::to_string(k + 2) + ": column 't': " +
                                     std::to_string(log.t[k] - log.t[k - 1]) + " s after the previous row, not the sample period " +
                                     std::to_string(h) + " s (resample the log first)");
    const double rate = 1 / h;
    if (opt.cutoff_hz >= 0.5 * rate) throw std::runtime_error("--cutoff must be below half the sample rate");
    std::vector<std::vector<double>> q(static_cast<size_t>(n)), tau(q);
    for (int j = 0; j < n; ++j) {
        auto& qj = q[static_cast<size_t>(j)];
        auto& tj = tau[static_cast<size_t>(j)];
        qj.resize(m), tj.resize(m);
        for (std::size_t k = 0; k < m; ++k) {
            qj[k] = log.q[k * static_cast<size_t>(n) + static_cast<size_t>(j)];
            tj[k] = log.tau[k * static_cast<size_t>(n) + static_cast<size_t>(j)];
        }
        if (opt.torque_hold) {  // tau_k acts over [t_k, t_k+1): the torque centred on t_k averages k-1 and k
            for (std::size_t k = m - 1; k >= 1; --k) tj[k] = 0.5 * (tj[k] + tj[k - 1]);
        }
        zero_phase_lowpass(qj, opt.cutoff_hz, rate, true);
        zero_phase_lowpass(tj, opt.cutoff_hz, rate);
    }
    const int dec = stride(opt, rate);
    // Skip the ends: the first sample's torque has no predecessor; differences need both neighbours.
    const std::size_t edge = 2;
    Trajectory out;
    out.dof = n;
    for (std::size_t k = edge; k + edge < m; k += static_cast<size_t>(dec)) {
        out.t.push_back(log.t[k]);
        for (int j = 0; j < n; ++j) {
            const auto& qj = q[static_cast<size_t>(j)];
            out.q.push_back(qj[k]);
            out.qd.push_back((qj[k + 1] - qj[k - 1]) / (2 * h));
            out.qdd.push_back((qj[k + 1] - 2 * qj[k] + qj[k - 1]) / (h * h));
            out.tau.push_back(tau[static_cast<size_t>(j)][k]);
        }
    }
    return out;
}

namespace {

// Y at tr's kept sample k into out (Regressor::evaluate's layout), with tr's
// filtered Coulomb columns when it has them.
void evaluate_at(const Regressor& y, const Trajectory& tr, std::size_t k, double* out) {
    const int n = y.dof(), p = y.columns();
    const std::size_t o = k * static_cast<size_t>(n);
    y.evaluate(&tr.q[o], &tr.qd[o], &tr.qdd[o], out);
    if (tr.coulomb.empty()) return;
    for (int j = 0; j < n; ++j)
        out[static_cast<size_t>(j * p + kInertialPerLink * n + kFrictionPerJoint * j + 1)] = tr.coulomb[o + static_cast<size_t>(j)];
}

// The base-column regressor rows of every kept equation; joint of each row in `joint`.
void stack(const Regressor& y, const BaseParameters& base, const std::vector<Trajectory>& data, double min_speed,
           Eigen::MatrixXd& a, Eigen::VectorXd& b, std::vector<int>& joint) {
    const int n = y.dof(), p = y.columns(), r = base.rank();
    std::size_t rows = 0;
    for (const Trajectory& tr : data)
        for (std::size_t k = 0; k < tr.size(); ++k)
            for (int j = 0; j < n; ++j)
                if (std::fabs(tr.qd[k * static_cast<size_t>(n) + static_cast<size_t>(j)]) >= min_speed) ++rows;
    a.resize(static_cast<Eigen::Index>(rows), r);
    b.resize(static_cast<Eigen::Index>(rows));
    joint.clear();
    joint.reserve(rows);
    std::vector<double> block(static_cast<size_t>(n * p));
    Eigen::Index row = 0;
    for (const Trajectory& tr : data)
        for (std::size_t k = 0; k < tr.size(); ++k) {
            const std::size_t o = k * static_cast<size_t>(n);
            evaluate_at(y, tr, k, block.data());
            for (int j = 0; j < n; ++j) {
                if (std::fabs(tr.qd[o + static_cast<size_t>(j)]) < min_speed) continue;
                for (int c = 0; c < r; ++c) a(row, c) = block[static_cast<size_t>(j * p + base.independent[static_cast<size_t>(c)])];
                b(row) = tr.tau[o + static_cast<size_t>(j)];
                joint.push_back(j);
                ++row;
            }
        }
}

// Of the columns that are not zero.
double condition_scaled(const Eigen::MatrixXd& full) {
    std::vector<Eigen::Index> keep;
    double top = 0;
    for (Eigen::Index c = 0; c < full.cols(); ++c) top = std::max(top, full.col(c).norm());
    for (Eigen::Index c = 0; c < full.cols(); ++c)
        if (full.col(c).norm() > 1e-9 * top) keep.push_back(c);
    Eigen::MatrixXd a(full.rows(), static_cast<Eigen::Index>(keep.size()));
    for (std::size_t k = 0; k < keep.size(); ++k) a.col(static_cast<Eigen::Index>(k)) = full.col(keep[k]) / full.col(keep[k]).norm();
    // The singular values of A are those of its R factor (cheaper than an SVD of A).
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
    const Eigen::MatrixXd r = qr.matrixQR().topRows(a.cols()).triangularView<Eigen::Upper>();
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(r);
    const Eigen::VectorXd s = svd.singularValues();
    return s(s.size() - 1) > 0 ? s(0) / s(s.size() - 1) : INFINITY;
}

}  // namespace

Estimate fit(const Regressor& y, const BaseParameters& base, const std::vector<Trajectory>& data,
             const std::vector<double>& prior, const FitOptions& opt) {
    const int n = y.dof(), r = base.rank();
    Eigen::MatrixXd a;
    Eigen::VectorXd b;
    std::vector<int> joint;
    stack(y, base, data, opt.min_speed, a, b, joint);
    if (a.rows() < 2 * r)
        throw std::runtime_error("too few equations (" + std::to_string(a.rows()) + ") for " + std::to_string(r) +
                                 " base parameters: a longer or faster log is needed");
    Estimate e;
    e.equations = static_cast<std::size_t>(a.rows());
    // A base column the logs leave (numerically) zero cannot be estimated
    // from them: it keeps the prior's value and drops out of the fit.
    const std::vector<double> beta_prior = base.of(prior);
    {
        double top = 0;
        for (Eigen::Index c = 0; c < a.cols(); ++c) top = std::max(top, a.col(c).norm());
        for (Eigen::Index c = 0; c < a.cols(); ++c)
            if (a.col(c).norm() <= 1e-9 * top) {
                e.not_excited.push_back(static_cast<int>(c));
                b -= a.col(c) * beta_prior[static_cast<size_t>(c)];
                a.col(c).setZero();
            }
    }
    Eigen::VectorXd beta = a.colPivHouseholderQr().solve(b);
    std::vector<double> sigma(static_cast<size_t>(n), 1.0);
    const auto residual_sigma = [&](const Eigen::VectorXd& est) {
        const Eigen::VectorXd res = b - a * est;
        std::vector<double> ss(static_cast<size_t>(n), 0.0), cnt(ss);
        for (Eigen::Index i = 0; i < res.size(); ++i) {
            ss[static_cast<size_t>(joint[static_cast<size_t>(i)])] += res(i) * res(i);
            cnt[static_cast<size_t>(joint[static_cast<size_t>(i)])] += 1;
        }
        const double dof_share = static_cast<double>(r) / n;  // parameters charged to each joint's equations
        for (int j = 0; j < n; ++j) {
            const double d = cnt[static_cast<size_t>(j)] - dof_share;
            sigma[static_cast<size_t>(j)] = d > 0 ? std::sqrt(ss[static_cast<size_t>(j)] / d) : 0.0;
        }
    };
    residual_sigma(beta);
    if (opt.weighted) {
        // Floor: a joint fitted (almost) exactly must not get an infinite weight.
        double smax = 0;
        for (double s : sigma) smax = std::max(smax, s);
        const double floor = std::max(1e-12, 1e-6 * smax);
        for (Eigen::Index i = 0; i < a.rows(); ++i) {
            const double w = 1 / std::max(floor, sigma[static_cast<size_t>(joint[static_cast<size_t>(i)])]);
            a.row(i) *= w;
            b(i) *= w;
        }
        const std::vector<double> ols_sigma = sigma;
        beta = a.colPivHouseholderQr().solve(b);
        residual_sigma(beta);  // in the weighted units: back to N m below
        for (int j = 0; j < n; ++j) sigma[static_cast<size_t>(j)] *= std::max(floor, ols_sigma[static_cast<size_t>(j)]);
    }
    // Standard deviations from the (weighted) residual: sigma^2 (A^T A)^-1.
    const Eigen::VectorXd res = b - a * beta;
    const double s2 = res.squaredNorm() / std::max<double>(1.0, static_cast<double>(a.rows() - r));
    Eigen::MatrixXd ata = a.transpose() * a;
    for (int c : e.not_excited) ata(c, c) = 1;  // (its row and column are 0)
    const Eigen::MatrixXd cov = s2 * ata.inverse();
    e.beta_std.resize(static_cast<size_t>(r));
    for (int i = 0; i < r; ++i) e.beta_std[static_cast<size_t>(i)] = std::sqrt(std::max(0.0, cov(i, i)));
    for (int c : e.not_excited) {
        beta(c) = beta_prior[static_cast<size_t>(c)];
        e.beta_std[static_cast<size_t>(c)] = NAN;
    }
    e.condition = condition_scaled(a);
    e.beta.assign(beta.data(), beta.data() + r);
    e.joint_sigma = sigma;
    e.theta = base.nearest_theta(e.beta, prior);
    return e;
}

std::vector<double> predict(const Regressor& y, const Trajectory& traj, const std::vector<double>& theta) {
    const int n = y.dof(), p = y.columns();
    std::vector<double> out(traj.size() * static_cast<size_t>(n)), block(static_cast<size_t>(n * p));
    for (std::size_t k = 0; k < traj.size(); ++k) {
        const std::size_t o = k * static_cast<size_t>(n);
        evaluate_at(y, traj, k, block.data());
        for (int j = 0; j < n; ++j) {
            double s = 0;
            for (int c = 0; c < p; ++c) s += block[static_cast<size_t>(j * p + c)] * theta[static_cast<size_t>(c)];
            out[o + static_cast<size_t>(j)] = s;
        }
    }
    return out;
}

std::vector<double> filtered_coulomb(const Regressor& y, const Log& log, const FilterOptions& opt) {
    // prepare(log, opt) keeps every dec-th of the samples prepare(log, every) holds, from the same first one.
    FilterOptions every = opt;
    every.decimate = 1;
    const Trajectory all = prepare(log, every);
    const int n = all.dof;
    const double rate = 1 / (log.t[1] - log.t[0]);
    const auto dec = static_cast<size_t>(stride(opt, rate));
    const std::size_t kept = (all.size() + dec - 1) / dec;
    std::vector<double> out(kept * static_cast<size_t>(n)), column(all.size());
    for (int j = 0; j < n; ++j) {
        for (std::size_t k = 0; k < all.size(); ++k)
            column[k] = y.coulomb_column(all.qd[k * static_cast<size_t>(n) + static_cast<size_t>(j)]);
        zero_phase_lowpass(column, opt.cutoff_hz, rate);
        for (std::size_t k = 0; k < kept; ++k) out[k * static_cast<size_t>(n) + static_cast<size_t>(j)] = column[k * dec];
    }
    return out;
}

std::vector<double> predict_filtered(const Regressor& y, const Log& log, const std::vector<double>& theta,
                                     const FilterOptions& opt) {
    Trajectory kept = prepare(log, opt);
    kept.coulomb = filtered_coulomb(y, log, opt);
    return predict(y, kept, theta);
}

std::vector<std::string> consistency_failures(const std::vector<double>& theta, int dof) {
    std::vector<std::string> out;
    char buf[200];
    for (int k = 0; k < dof; ++k) {
        const double* t = theta.data() + kInertialPerLink * k;
        const double m = t[0];
        if (!(m > 0)) {
            std::snprintf(buf, sizeof buf, "link %d: mass %.6g kg is not positive", k + 1, m);
            out.push_back(buf);
            continue;
        }
        const Eigen::Vector3d c(t[1] / m, t[2] / m, t[3] / m);
        Eigen::Matrix3d io;
        io << t[4], t[5], t[6], t[5], t[7], t[8], t[6], t[8], t[9];
        const Eigen::Matrix3d ic = io - m * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
        const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(ic).eigenvalues();
        if (!(ev(0) > 0)) {
            std::snprintf(buf, sizeof buf,
                          "link %d: inertia about the COM is not positive definite (eigenvalues %.4g, %.4g, %.4g kg m^2)",
                          k + 1, ev(0), ev(1), ev(2));
            out.push_back(buf);
        } else if (ev(0) + ev(1) < ev(2) * (1 - 1e-9)) {
            std::snprintf(buf, sizeof buf,
                          "link %d: principal inertias %.4g + %.4g < %.4g kg m^2 (triangle inequality)", k + 1, ev(0),
                          ev(1), ev(2));
            out.push_back(buf);
        }
    }
    return out;
}

std::vector<double> relative_errors(const Regressor& y, const BaseParameters& base, const std::vector<Trajectory>& data,
                                    const std::vector<double>& beta, const std::vector<double>& truth) {
    Eigen::MatrixXd a;
    Eigen::VectorXd b;
    std::vector<int> joint;
    stack(y, base, data, 0.0, a, b, joint);
    const double rows = static_cast<double>(std::max<Eigen::Index>(1, a.rows()));
    const double tau_rms = b.norm() / std::sqrt(rows);
    std::vector<double> out;
    for (int i = 0; i < base.rank(); ++i) {
        const auto u = static_cast<size_t>(i);
        const double col_rms = a.col(i).norm() / std::sqrt(rows);
        const double s = col_rms > 0 ? 0.01 * tau_rms / col_rms : INFINITY;
        out.push_back(std::fabs(beta[u] - truth[u]) / std::max(std::fabs(truth[u]), s));
    }
    return out;
}

double stacked_condition(const Regressor& y, const BaseParameters& base, const Trajectory& traj) {
    Eigen::MatrixXd a;
    Eigen::VectorXd b;
    std::vector<int> joint;
    stack(y, base, {traj}, 0.0, a, b, joint);
    return condition_scaled(a);
}

}  // namespace tauq::identify
