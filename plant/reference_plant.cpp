#include "plant/reference_plant.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include "fx/eigen.hpp"
#include "model/dynamics.hpp"
#include "plant/urdf_chain.hpp"

namespace tauq::plant {

struct ReferencePlant::Integrator {
    virtual ~Integrator() = default;
    // One RK4 step of h from (q, qd) under tau, in place; wrench may be null.
    virtual void advance(double* q, double* qd, const double* tau, const double* viscous, const double* coulomb,
                         double coulomb_speed, const model::Wrench<double>* wrench, double h) const = 0;
};

namespace {

template <int N>
class Rk4 final : public ReferencePlant::Integrator {
public:
    explicit Rk4(const Chain& chain) : p_(to_params<N>(chain)) {}

    void advance(double* q_io, double* qd_io, const double* tau_in, const double* viscous, const double* coulomb,
                 double coulomb_speed, const model::Wrench<double>* wrench, double h) const override {
        using V = model::VecN<double, N>;
        const V q = Eigen::Map<const V>(q_io), qd = Eigen::Map<const V>(qd_io);
        const V tau = Eigen::Map<const V>(tau_in), b = Eigen::Map<const V>(viscous);
        const V c = Eigen::Map<const V>(coulomb);
        const V zero = V::Zero();
        // q̈ = M⁻¹(τ − b∘q̇ − c∘tanh(q̇/v_c) − (C q̇ + g − Jᵀw)).
        auto acc = [&](const V& qq, const V& vv) -> V {
            const V bias = model::rnea(p_, qq, vv, zero, wrench);
            const V dry = c.cwiseProduct((vv / coulomb_speed).array().tanh().matrix());
            const V rhs = tau - b.cwiseProduct(vv) - dry - bias;
            return model::mass_matrix(p_, qq).ldlt().solve(rhs);
        };
        const V k1v = acc(q, qd);
        const V k1q = qd;
        const V q2 = q + 0.5 * h * k1q, v2 = qd + 0.5 * h * k1v;
        const V k2v = acc(q2, v2);
        const V k2q = v2;
        const V q3 = q + 0.5 * h * k2q, v3 = qd + 0.5 * h * k2v;
        const V k3v = acc(q3, v3);
        const V k3q = v3;
        const V q4 = q + h * k3q, v4 = qd + h * k3v;
        const V k4v = acc(q4, v4);
        const V k4q = v4;
        const V qn = q + (h / 6) * (k1q + 2 * k2q + 2 * k3q + k4q);
        const V vn = qd + (h / 6) * (k1v + 2 * k2v + 2 * k3v + k4v);
        Eigen::Map<V> q_out(q_io), qd_out(qd_io);
        q_out = qn;
        qd_out = vn;
    }

private:
    model::ChainParams<double, N> p_;
};

std::unique_ptr<ReferencePlant::Integrator> make_rk4(const Chain& chain) {
    switch (chain.dof()) {
        case 1: return std::make_unique<Rk4<1>>(chain);
        case 2: return std::make_unique<Rk4<2>>(chain);
        case 3: return std::make_unique<Rk4<3>>(chain);
        case 4: return std::make_unique<Rk4<4>>(chain);
        case 5: return std::make_unique<Rk4<5>>(chain);
        case 6: return std::make_unique<Rk4<6>>(chain);
        case 7: return std::make_unique<Rk4<7>>(chain);
        default: throw std::invalid_argument("reference plant: chains of 1..7 joints");
    }
}

}  // namespace

ReferencePlant::ReferencePlant(const Chain& chain, const PlantOptions& opts)
    : Plant(chain, opts), rk4_(make_rk4(chain)) {
    const std::vector<double> zero(static_cast<size_t>(dof()), 0.0);
    reset(zero.data(), nullptr);
}

ReferencePlant::~ReferencePlant() = default;

void ReferencePlant::reset(const double* q0, const double* qd0) { begin_reset(q0, qd0); }

void ReferencePlant::set_brake(bool engaged) {
    brake_ = engaged;
    if (engaged) std::fill(qd_.begin(), qd_.end(), 0.0);
}

void ReferencePlant::step(const double* tau, int n) {
    clamp_torques(tau, n);
    if (!brake_) {
        std::vector<double> b(q_.size()), c(q_.size());
        for (int i = 0; i < dof(); ++i) b[static_cast<size_t>(i)] = viscous(i), c[static_cast<size_t>(i)] = coulomb(i);
        const double h = substep(), t0 = time();
        const EeWrench& e = opts_.wrench;
        const model::Wrench<double> w{model::Vec3<double>(e.force[0], e.force[1], e.force[2]),
                                      model::Vec3<double>(e.moment[0], e.moment[1], e.moment[2])};
        for (int k = 0; k < opts_.substeps; ++k) {
            rk4_->advance(q_.data(), qd_.data(), applied_.data(), b.data(), c.data(), opts_.coulomb_speed,
                          wrench_active(t0 + k * h) ? &w : nullptr, h);
        }
    }
    end_tick();
}

}  // namespace tauq::plant
