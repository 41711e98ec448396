// The regressor: see regressor.hpp.
#include "host/identify/regressor.hpp"

// Before any Eigen header: the firmware's Eigen configuration (fixed size only here).
#include "fx/eigen.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "control/friction.hpp"
#include "model/dynamics.hpp"

namespace tauq::identify {
namespace {

using model::Mat3;
using model::Vec3;

Mat3<double> skew(const Vec3<double>& v) {
    Mat3<double> s;
    s << 0, -v(2), v(1), v(2), 0, -v(0), -v(1), v(0), 0;
    return s;
}

// I v = L(v) [Ixx Ixy Ixz Iyy Iyz Izz]^T for a symmetric I.
Eigen::Matrix<double, 3, 6> inertia_map(const Vec3<double>& v) {
    Eigen::Matrix<double, 3, 6> l;
    l << v(0), v(1), v(2), 0, 0, 0,  //
        0, v(0), 0, v(1), v(2), 0,   //
        0, 0, v(0), 0, v(1), v(2);
    return l;
}

struct Kernel {
    virtual ~Kernel() = default;
    virtual void evaluate(const double* q, const double* qd, const double* qdd, double band, double* out) const = 0;
    virtual void rnea(const double* q, const double* qd, const double* qdd, double* tau) const = 0;
};

template <int N>
struct KernelN final : Kernel {
    explicit KernelN(const plant::Chain& c) : p(plant::to_params<N>(c)) {}
    model::ChainParams<double, N> p;

    static model::VecN<double, N> vec(const double* x) {
        model::VecN<double, N> v;
        for (int i = 0; i < N; ++i) v(i) = x[i];
        return v;
    }

    void evaluate(const double* q_in, const double* qd_in, const double* qdd_in, double band,
                  double* out) const override {
        const int cols = parameter_count(N);
        for (int k = 0; k < N * cols; ++k) out[k] = 0;
        const model::VecN<double, N> q = vec(q_in), qd = vec(qd_in), qdd = vec(qdd_in);
        const model::LocalPoses<double, N> local = model::local_poses(p, q);
        const Vec3<double> g = model::load_vec3(p.gravity);
        model::detail::Motion<double, N> m;
        model::detail::outward(p, local.joint, qd, qdd, Vec3<double>(-g), m);
        for (int k = 0; k < N; ++k) {
            const Vec3<double>& w = m.w[k];
            const Vec3<double>& wd = m.wd[k];
            const Vec3<double>& a = m.a[k];
            // The link's wrench about its origin per unit parameter: rows f (3), n (3).
            Eigen::Matrix<double, 6, kInertialPerLink> a6 = Eigen::Matrix<double, 6, kInertialPerLink>::Zero();
            a6.block<3, 1>(0, 0) = a;
            a6.block<3, 3>(0, 1) = skew(wd) + skew(w) * skew(w);
            a6.block<3, 3>(3, 1) = -skew(a);
            a6.block<3, 6>(3, 4) = inertia_map(wd) + skew(w) * inertia_map(w);
            for (int c = 0; c < kInertialPerLink; ++c) {
                Vec3<double> f = a6.block<3, 1>(0, c), n = a6.block<3, 1>(3, c);
                for (int i = k; i >= 0; --i) {
                    const model::JointParams<double>& j = p.joints[i];
                    const Vec3<double> axis = model::load_vec3(j.axis);
                    out[i * cols + kInertialPerLink * k + c] =
                        axis.dot(j.type == model::JointType::kPrismatic ? f : n);
                    // into link i-1's frame: f' = R f, n' = R n + p x f'
                    const model::LocalPose<double>& lp = local.joint[i];
                    f = lp.rot * f;
                    n = lp.rot * n + lp.pos.cross(f);
                }
            }
        }
        for (int j = 0; j < N; ++j) {
            double* row = out + j * cols + kInertialPerLink * N + kFrictionPerJoint * j;
            row[0] = qd(j);
            row[1] = control::smooth_sign(qd(j), band);
            row[2] = 1;
        }
    }

    void rnea(const double* q, const double* qd, const double* qdd, double* tau) const override {
        const model::VecN<double, N> t = model::rnea(p, vec(q), vec(qd), vec(qdd));
        for (int i = 0; i < N; ++i) tau[i] = t(i);
    }
};

std::unique_ptr<Kernel> make_kernel(const plant::Chain& c) {
    switch (c.dof()) {
        case 1: return std::make_unique<KernelN<1>>(c);
        case 2: return std::make_unique<KernelN<2>>(c);
        case 3: return std::make_unique<KernelN<3>>(c);
        case 4: return std::make_unique<KernelN<4>>(c);
        case 5: return std::make_unique<KernelN<5>>(c);
        case 6: return std::make_unique<KernelN<6>>(c);
        case 7: return std::make_unique<KernelN<7>>(c);
        default: throw std::runtime_error("robot '" + c.name + "': 1 to 7 joints, got " + std::to_string(c.dof()));
    }
}

}  // namespace

std::vector<std::string> parameter_names(int dof) {
    static const char* const kLink[] = {"m", "mcx", "mcy", "mcz", "Ixx", "Ixy", "Ixz", "Iyy", "Iyz", "Izz"};
    static const char* const kJoint[] = {"fv", "fc", "fo"};
    std::vector<std::string> out;
    for (int k = 0; k < dof; ++k)
        for (const char* n : kLink) out.push_back(std::string(n) + "_" + std::to_string(k + 1));
    for (int j = 0; j < dof; ++j)
        for (const char* n : kJoint) out.push_back(std::string(n) + "_" + std::to_string(j + 1));
    return out;
}

std::vector<double> parameters_of(const plant::Chain& chain) {
    const int n = chain.dof();
    std::vector<double> th(static_cast<size_t>(parameter_count(n)), 0.0);
    for (int k = 0; k < n; ++k) {
        const model::JointParams<double>& j = chain.joints[static_cast<size_t>(k)];
        const double m = j.mass;
        const double* c = j.com;
        const double c2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        double io[3][3];  // I_origin = I_com + m (|c|^2 1 - c c^T)
        for (int r = 0; r < 3; ++r)
            for (int s = 0; s < 3; ++s) io[r][s] = j.inertia[r][s] + m * ((r == s ? c2 : 0) - c[r] * c[s]);
        double* t = th.data() + kInertialPerLink * k;
        t[0] = m;
        for (int r = 0; r < 3; ++r) t[1 + r] = m * c[r];
        t[4] = io[0][0], t[5] = io[0][1], t[6] = io[0][2], t[7] = io[1][1], t[8] = io[1][2], t[9] = io[2][2];
        double* f = th.data() + kInertialPerLink * n + kFrictionPerJoint * k;
        f[0] = j.viscous;
        f[1] = j.coulomb;
        f[2] = 0;
    }
    return th;
}

plant::Chain chain_with(const plant::Chain& chain, const std::vector<double>& theta) {
    const int n = chain.dof();
    if (static_cast<int>(theta.size()) != parameter_count(n))
        throw std::runtime_error("chain_with: " + std::to_string(parameter_count(n)) + " parameters expected");
    plant::Chain out = chain;
    for (int k = 0; k < n; ++k) {
        model::JointParams<double>& j = out.joints[static_cast<size_t>(k)];
        const double* t = theta.data() + kInertialPerLink * k;
        const double m = t[0];
        double c[3] = {0, 0, 0};
        if (m > 0)
            for (int r = 0; r < 3; ++r) c[r] = t[1 + r] / m;
        const double io[3][3] = {{t[4], t[5], t[6]}, {t[5], t[7], t[8]}, {t[6], t[8], t[9]}};
        const double c2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
        j.mass = m;
        for (int r = 0; r < 3; ++r) {
            j.com[r] = c[r];
            for (int s = 0; s < 3; ++s) j.inertia[r][s] = io[r][s] - m * ((r == s ? c2 : 0) - c[r] * c[s]);
        }
        const double* f = theta.data() + kInertialPerLink * n + kFrictionPerJoint * k;
        j.viscous = f[0];
        j.coulomb = f[1];
    }
    return out;
}

struct Regressor::Impl {
    std::unique_ptr<Kernel> kernel;
    int dof;
    double band;
};

Regressor::Regressor(const plant::Chain& chain, double band) : impl_(nullptr) {
    if (!(band > 0) || !std::isfinite(band)) throw std::runtime_error("friction band must be > 0 rad/s");
    impl_ = new Impl{make_kernel(chain), chain.dof(), band};
}
Regressor::~Regressor() { delete impl_; }
int Regressor::dof() const { return impl_->dof; }
int Regressor::columns() const { return parameter_count(impl_->dof); }
double Regressor::band() const { return impl_->band; }
void Regressor::evaluate(const double* q, const double* qd, const double* qdd, double* out) const {
    impl_->kernel->evaluate(q, qd, qdd, impl_->band, out);
}
double Regressor::coulomb_column(double qd) const { return control::smooth_sign(qd, impl_->band); }
void Regressor::rnea(const double* q, const double* qd, const double* qdd, double* tau) const {
    impl_->kernel->rnea(q, qd, qdd, tau);
}

}  // namespace tauq::identify
