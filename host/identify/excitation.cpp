// Excitation design: see excitation.hpp. The series is sampled by the
// firmware's own generator (traj::FourierSeries in double).
#include "host/identify/excitation.hpp"

// Before any Eigen header: the firmware's Eigen configuration (fixed size only here).
#include "fx/eigen.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>

#include "host/identify/base_params.hpp"
#include "host/identify/identification.hpp"
#include "traj/fourier.hpp"

namespace tauq::identify {
namespace {

// Samples of one period of the series given by (offset, a, b), into tr.
struct Sampler {
    virtual ~Sampler() = default;
    virtual void sample(const Excitation& e, uint32_t rate, int count, Trajectory& tr) const = 0;
};

template <int N>
struct SamplerN final : Sampler {
    void sample(const Excitation& e, uint32_t rate, int count, Trajectory& tr) const override {
        traj::FourierParams<double, N> p;
        p.period_ticks = e.period_ticks;
        p.harmonics = e.harmonics;
        for (int i = 0; i < N; ++i) {
            p.offset[i] = e.offset[static_cast<size_t>(i)];
            for (int l = 0; l < e.harmonics; ++l) {
                p.a[i][l] = e.a[static_cast<size_t>(i)][static_cast<size_t>(l)];
                p.b[i][l] = e.b[static_cast<size_t>(i)][static_cast<size_t>(l)];
            }
        }
        traj::FourierSeries<double, N> s;
        if (s.configure(p, rate) != traj::TrajError::kOk) throw std::runtime_error("excitation: bad series");
        tr.dof = N;
        tr.t.clear(), tr.q.clear(), tr.qd.clear(), tr.qdd.clear(), tr.tau.clear();
        for (int k = 0; k < count; ++k) {
            const uint64_t tick = static_cast<uint64_t>(k) * e.period_ticks / static_cast<uint64_t>(count);
            const traj::JointSample<double, N> x = s.sample(tick);
            tr.t.push_back(static_cast<double>(tick) / rate);
            for (int i = 0; i < N; ++i) {
                tr.q.push_back(x.q(i));
                tr.qd.push_back(x.qd(i));
                tr.qdd.push_back(x.qdd(i));
                tr.tau.push_back(0);
            }
        }
    }
};

std::unique_ptr<Sampler> make_sampler(int dof) {
    switch (dof) {
        case 1: return std::make_unique<SamplerN<1>>();
        case 2: return std::make_unique<SamplerN<2>>();
        case 3: return std::make_unique<SamplerN<3>>();
        case 4: return std::make_unique<SamplerN<4>>();
        case 5: return std::make_unique<SamplerN<5>>();
        case 6: return std::make_unique<SamplerN<6>>();
        case 7: return std::make_unique<SamplerN<7>>();
        default: throw std::runtime_error("excitation: 1 to 7 joints");
    }
}

}  // namespace

Excitation design_excitation(const plant::Chain& chain, const ExcitationOptions& opt) {
    const int n = chain.dof();
    const int nl = opt.harmonics;
    if (!(opt.period_s > 0)) throw std::runtime_error("--period must be > 0 s");
    if (nl < 2 || nl > traj::kMaxHarmonics)
        throw std::runtime_error("--harmonics must be 2.." + std::to_string(traj::kMaxHarmonics));
    const double ticks = std::round(opt.period_s * opt.rate_hz);
    if (ticks < 10 * nl || ticks > 2147483647.0) throw std::runtime_error("--period: too short or too long");
    const double w = 2 * M_PI / (ticks / opt.rate_hz);
    std::vector<double> qs(static_cast<size_t>(n)), vmax(qs), amax(qs), lo(qs), hi(qs);
    for (int i = 0; i < n; ++i) {
        const auto u = static_cast<size_t>(i);
        const model::JointParams<double>& j = chain.joints[u];
        lo[u] = std::max(j.q_min, -M_PI) + opt.margin;
        hi[u] = std::min(j.q_max, M_PI) - opt.margin;
        if (!(lo[u] < hi[u])) throw std::runtime_error("--margin leaves joint " + std::to_string(i + 1) + " no range");
        qs[u] = opt.q_start.empty() ? 0.5 * (lo[u] + hi[u]) : opt.q_start.at(u);
        if (qs[u] < lo[u] || qs[u] > hi[u])
            throw std::runtime_error("--start: joint " + std::to_string(i + 1) + " is not inside its limits less the margin");
        vmax[u] = opt.vmax.empty() ? 0.8 * j.qd_max : opt.vmax.at(u);
        amax[u] = opt.amax.empty() ? 5.0 : opt.amax.at(u);
        if (!(vmax[u] > 0) || !(amax[u] > 0)) throw std::runtime_error("--vmax and --amax must be > 0");
    }
    const Regressor y(chain, opt.band);
    const BaseParameters base = find_base_parameters(chain, y);
    const std::unique_ptr<Sampler> sampler = make_sampler(n);
    const int grid = std::max(400, 40 * nl);  // limit checks
    Trajectory fine, coarse;

    Excitation e;
    e.period_ticks = static_cast<uint32_t>(ticks);
    e.harmonics = nl;
    e.q_start = qs;
    // x: per joint, free a_il, b_il (l = 2..L): 2 (L - 1) values, then b_i1 if it is free.
    const int per = 2 * (nl - 1) + (opt.free_start_acceleration ? 1 : 0);
    const auto build = [&](const std::vector<double>& x) {
        e.offset.assign(static_cast<size_t>(n), 0.0);
        e.a.assign(static_cast<size_t>(n), std::vector<double>(static_cast<size_t>(nl), 0.0));
        e.b = e.a;
        for (int i = 0; i < n; ++i) {
            const auto u = static_cast<size_t>(i);
            double sa = 0, sb = 0;
            for (int l = 1; l < nl; ++l) {
                const double a = x[static_cast<size_t>(i * per + 2 * (l - 1))];
                const double b = x[static_cast<size_t>(i * per + 2 * (l - 1) + 1)];
                e.a[u][static_cast<size_t>(l)] = a;
                e.b[u][static_cast<size_t>(l)] = b;
                sa += a;
                sb += (l + 1) * b;
            }
            e.a[u][0] = -sa;
            e.b[u][0] = opt.free_start_acceleration ? x[static_cast<size_t>(i * per + per - 1)] : -sb;
            double off = qs[u];
            for (int l = 0; l < nl; ++l) off += e.b[u][static_cast<size_t>(l)] / (w * (l + 1));
            e.offset[u] = off;
        }
    };
    // Scales each joint's coefficients (in x) onto the limits; returns x scaled.
    const auto fit_limits = [&](std::vector<double> x) {
        build(x);
        sampler->sample(e, opt.rate_hz, grid, fine);
        for (int i = 0; i < n; ++i) {
            const auto u = static_cast<size_t>(i);
            double up = 0, down = 0, v = 0, acc = 0;
            for (std::size_t k = 0; k < fine.size(); ++k) {
                const std::size_t o = k * static_cast<size_t>(n) + u;
                const double d = fine.q[o] - qs[u];
                up = std::max(up, d);
                down = std::max(down, -d);
                v = std::max(v, std::fabs(fine.qd[o]));
                acc = std::max(acc, std::fabs(fine.qdd[o]));
            }
            double s = 1e300;
            if (up > 0) s = std::min(s, (hi[u] - qs[u]) / up);
            if (down > 0) s = std::min(s, (qs[u] - lo[u]) / down);
            if (v > 0) s = std::min(s, vmax[u] / v);
            if (acc > 0) s = std::min(s, amax[u] / acc);
            if (s > 1e299) s = 1;
            s *= 0.995;  // the grid can miss a peak by a little
            for (int k = 0; k < per; ++k) x[static_cast<size_t>(i * per + k)] *= s;
        }
        return x;
    };
    const auto cost = [&](const std::vector<double>& x) {
        build(x);
        sampler->sample(e, opt.rate_hz, opt.samples, coarse);
        return stacked_condition(y, base, coarse);
    };

    std::mt19937_64 rng(opt.seed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    const std::size_t dim = static_cast<size_t>(n * per);
    std::vector<double> best(dim);
    double best_cost = INFINITY;
    const int starts = std::max(1, opt.evaluations / 10);
    for (int s = 0; s < starts; ++s) {
        std::vector<double> x(dim);
        for (double& v : x) v = gauss(rng);
        x = fit_limits(x);
        const double c = cost(x);
        if (c < best_cost) best_cost = c, best = x;
    }
    e.initial_condition = best_cost;
    double sigma = 0.3;
    for (int it = starts; it < opt.evaluations; ++it) {
        std::vector<double> x = best;
        double scale = 0;
        for (double v : best) scale = std::max(scale, std::fabs(v));
        for (double& v : x) v += sigma * scale * gauss(rng);
        x = fit_limits(x);
        const double c = cost(x);
        if (c < best_cost) {
            best_cost = c, best = x;
            sigma *= 1.5;
        } else {
            sigma *= std::pow(1.5, -0.25);
        }
        sigma = std::min(1.0, std::max(1e-4, sigma));
    }
    build(best);
    e.condition = best_cost;
    sampler->sample(e, opt.rate_hz, grid, fine);
    e.q_lo.assign(static_cast<size_t>(n), INFINITY);
    e.q_hi.assign(static_cast<size_t>(n), -INFINITY);
    e.qd_peak.assign(static_cast<size_t>(n), 0.0);
    e.qdd_peak.assign(static_cast<size_t>(n), 0.0);
    for (std::size_t k = 0; k < fine.size(); ++k)
        for (int i = 0; i < n; ++i) {
            const auto u = static_cast<size_t>(i);
            const std::size_t o = k * static_cast<size_t>(n) + u;
            e.q_lo[u] = std::min(e.q_lo[u], fine.q[o]);
            e.q_hi[u] = std::max(e.q_hi[u], fine.q[o]);
            e.qd_peak[u] = std::max(e.qd_peak[u], std::fabs(fine.qd[o]));
            e.qdd_peak[u] = std::max(e.qdd_peak[u], std::fabs(fine.qdd[o]));
        }
    return e;
}

}  // namespace tauq::identify
