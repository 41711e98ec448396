// Rigid-body dynamics of a serial chain: recursive Newton-Euler (RNEA),
// gravity, C(q, q')q', the mass matrix (CRBA), forward dynamics and J'q'.
// tau = M(q) q'' + C(q, q') q' + g(q) - J(q)^T w_ext.
#pragma once

#include "model/kinematics.hpp"
#include "model/spatial.hpp"

namespace tauq::model {

// Wrench the environment applies to the end effector: base-frame force, and
// moment about the end-effector origin.
template <typename S>
struct Wrench {
    Vec3<S> force;
    Vec3<S> moment;
};

namespace detail {

// Keeps a parameter out of template deduction, so Eigen expressions such as
// Vec3<S>::Zero() can be passed where a Vec3<S> is expected.
template <typename T>
struct NonDeduced {
    using type = T;
};
template <typename T>
using NonDeducedT = typename NonDeduced<T>::type;

template <typename S, int N>
struct Motion {  // per-link velocity/acceleration, each in its own link frame
    Vec3<S> w[N];
    Vec3<S> wd[N];
    Vec3<S> a[N];  // classical linear acceleration of the link origin
};

template <typename S, int N>
void local_poses(const ChainParams<S, N>& p, const VecN<S, N>& q, LocalPose<S> (&local)[N]) {
    for (int i = 0; i < N; ++i) local[i] = joint_pose(p.joints[i], q(i));
}

// Outward pass: link velocities and accelerations; base_acc is the base
// frame's linear acceleration (-gravity to include gravity, 0 without).
template <typename S, int N>
Motion<S, N> outward(const ChainParams<S, N>& p, const LocalPose<S> (&local)[N], const VecN<S, N>& qd,
                     const VecN<S, N>& qdd, const NonDeducedT<Vec3<S>>& base_acc) {
    Motion<S, N> m;
    Vec3<S> w = Vec3<S>::Zero(), wd = Vec3<S>::Zero(), a = base_acc;
    for (int i = 0; i < N; ++i) {
        const Mat3<S> rt = local[i].rot.transpose();
        const Vec3<S>& r = local[i].pos;
        const Vec3<S> axis = load_vec3(p.joints[i].axis);
        Vec3<S> ai = rt * (a + wd.cross(r) + w.cross(w.cross(r)));
        Vec3<S> wi = rt * w;
        Vec3<S> wdi = rt * wd;
        const Vec3<S> rate = axis * qd(i);
        if (p.joints[i].type == JointType::kPrismatic) {
            ai = ai + axis * qdd(i) + (wi + wi).cross(rate);
        } else {
            wdi = wdi + axis * qdd(i) + wi.cross(rate);
            wi = wi + rate;
        }
        m.w[i] = w = wi;
        m.wd[i] = wd = wdi;
        m.a[i] = a = ai;
    }
    return m;
}

// Inward pass: joint forces from the link motions; optional end-effector
// wrench (base frame) needs the last link's base-frame rotation.
template <typename S, int N>
VecN<S, N> inward(const ChainParams<S, N>& p, const LocalPose<S> (&local)[N], const Motion<S, N>& m,
                  const Wrench<S>* ext, const NonDeducedT<Mat3<S>>& last_rot) {
    Vec3<S> f = Vec3<S>::Zero(), n = Vec3<S>::Zero();  // exerted on link i+1 by link i, frame i+1
    if (ext != nullptr) {
        const Vec3<S> fe = last_rot.transpose() * ext->force;
        f = -fe;
        n = -(last_rot.transpose() * ext->moment + load_vec3(p.ee_xyz).cross(fe));
    }
    VecN<S, N> tau;
    for (int i = N - 1; i >= 0; --i) {
        const JointParams<S>& j = p.joints[i];
        const Vec3<S> c = load_vec3(j.com);
        const Mat3<S> inertia = load_mat3(j.inertia);
        const Vec3<S> ac = m.a[i] + m.wd[i].cross(c) + m.w[i].cross(m.w[i].cross(c));
        const Vec3<S> force = ac * j.mass;
        const Vec3<S> moment = inertia * m.wd[i] + m.w[i].cross(inertia * m.w[i]);
        Vec3<S> fi = force, ni = moment + c.cross(force);
        if (i == N - 1) {
            fi = fi + f;
            ni = ni + n;
        } else {
            const Vec3<S> f_child = local[i + 1].rot * f;
            fi = fi + f_child;
            ni = ni + local[i + 1].rot * n + local[i + 1].pos.cross(f_child);
        }
        f = fi;
        n = ni;
        tau(i) = load_vec3(j.axis).dot(j.type == JointType::kPrismatic ? f : n);
    }
    return tau;
}

template <typename S, int N>
Mat3<S> last_link_rotation(const LocalPose<S> (&local)[N]) {
    Mat3<S> r = local[0].rot;
    for (int i = 1; i < N; ++i) r = r * local[i].rot;
    return r;
}

// The symmetric part's upper triangle mirrored: exactly symmetric in any
// scalar (fixed-point sums of products are not, when computed twice).
template <typename S>
Mat3<S> symmetric(const Mat3<S>& a) {
    Mat3<S> r = a;
    r(1, 0) = a(0, 1);
    r(2, 0) = a(0, 2);
    r(2, 1) = a(1, 2);
    return r;
}

// R I R^T for a symmetric I, computed on the upper triangle and mirrored.
template <typename S>
Mat3<S> rotate_inertia(const Mat3<S>& r, const Mat3<S>& inertia) {
    const Mat3<S> ri = r * inertia;
    Mat3<S> out;
    for (int a = 0; a < 3; ++a)
        for (int b = a; b < 3; ++b) out(a, b) = out(b, a) = ri.row(a).dot(r.row(b));
    return out;
}

// Change of reference point of a body's rotational inertia from point A to
// point B, A = B + p: adds 2 (p.h) 1 - (h p^T + p h^T) + m (|p|^2 1 - p p^T),
// h = first moment about A, m = mass (parallel-axis theorem without the COM).
template <typename S>
Mat3<S> shift_inertia(const Vec3<S>& p, const Vec3<S>& h, S m) {
    const S diag = (p.dot(h) + p.dot(h)) + m * p.squaredNorm();
    Mat3<S> out;
    for (int a = 0; a < 3; ++a)
        for (int b = a; b < 3; ++b) {
            const S v = -(h(a) * p(b) + p(a) * h(b)) - m * (p(a) * p(b));
            out(a, b) = out(b, a) = a == b ? v + diag : v;
        }
    return out;
}

}  // namespace detail

// Inverse dynamics: the joint forces that produce q'' at (q, q') under
// gravity, with an optional wrench applied to the end effector.
template <typename S, int N>
VecN<S, N> rnea(const ChainParams<S, N>& p, const VecN<S, N>& q, const VecN<S, N>& qd, const VecN<S, N>& qdd,
                const Wrench<S>* ext = nullptr) {
    LocalPose<S> local[N];
    detail::local_poses(p, q, local);
    const detail::Motion<S, N> m = detail::outward(p, local, qd, qdd, Vec3<S>(-load_vec3(p.gravity)));
    const Mat3<S> last = ext ? detail::last_link_rotation(local) : Mat3<S>::Identity();
    return detail::inward(p, local, m, ext, last);
}

// g(q): joint forces holding the arm still against gravity.
template <typename S, int N>
VecN<S, N> gravity(const ChainParams<S, N>& p, const VecN<S, N>& q) {
    const VecN<S, N> zero = VecN<S, N>::Zero();
    return rnea(p, q, zero, zero);
}

// C(q, q') q': Coriolis and centrifugal joint forces (no gravity).
template <typename S, int N>
VecN<S, N> coriolis(const ChainParams<S, N>& p, const VecN<S, N>& q, const VecN<S, N>& qd) {
    LocalPose<S> local[N];
    detail::local_poses(p, q, local);
    const VecN<S, N> zero = VecN<S, N>::Zero();
    const detail::Motion<S, N> m = detail::outward(p, local, qd, zero, Vec3<S>::Zero());
    return detail::inward(p, local, m, static_cast<const Wrench<S>*>(nullptr), Mat3<S>::Identity());
}

// M(q) by the Composite Rigid Body Algorithm (CRBA), in 3-D vectors.
//
// Inward pass: composite body i = links i..N-1 rigidly frozen at q, held in
// link i's frame as mass m_i, first moment h_i = sum m_k c_k (mass times the
// composite COM; no division, so nothing to lose for small masses) and the
// rotational inertia I_i about link i's origin. Composite i is link i (its
// COM inertia moved to the origin: I + m (|c|^2 1 - c c^T)) plus composite
// i+1 carried into frame i by the local pose (R, p):
//   m_i = m_link + m_{i+1},  h_i = h_link + R h_{i+1} + m_{i+1} p,
//   I_i = I_link + R I_{i+1} R^T + 2 (p.h) 1 - (h p^T + p h^T) + m (|p|^2 1 - p p^T),
// h = R h_{i+1}, m = m_{i+1}. Then column j: the wrench (f, n) about link j's
// origin that gives composite j a unit joint-j acceleration at rest
//   revolute axis a:  f = a x h_j,  n = I_j a;    prismatic:  f = m_j a,  n = h_j x a,
// M_jj = a . (n or f), and M_ij (i < j) is joint i's axis on that wrench
// carried inward like the RNEA inward pass (f' = R f, n' = R n + p x f').
// Costs one composite per link plus N(N-1)/2 wrench transforms.
//
// Fixed point: every intermediate is a physical quantity of the composite
// (kg, kg m, kg m^2 about a link origin, N, N m of the unit-acceleration
// wrench), so for the project's robots all stay far inside Q16.16's +-32768
// (largest: rrr3's composite inertia about its base, ~60 kg m^2).
namespace detail {

template <typename S, int N>
Eigen::Matrix<S, N, N> crba(const ChainParams<S, N>& p, const LocalPose<S> (&local)[N]) {
    S mass[N];
    Vec3<S> moment1[N];  // first moment about link i's origin, link i frame
    Mat3<S> inertia[N];  // rotational inertia about link i's origin, link i frame
    for (int i = N - 1; i >= 0; --i) {
        const JointParams<S>& j = p.joints[i];
        const Vec3<S> c = load_vec3(j.com);
        S m = j.mass;
        Vec3<S> h = c * j.mass;
        Mat3<S> in = symmetric(load_mat3(j.inertia)) + shift_inertia(c, Vec3<S>(Vec3<S>::Zero()), j.mass);
        if (i < N - 1) {
            const Mat3<S>& r = local[i + 1].rot;
            const Vec3<S>& o = local[i + 1].pos;
            const Vec3<S> hc = r * moment1[i + 1];
            in = in + rotate_inertia(r, inertia[i + 1]) + shift_inertia(o, hc, mass[i + 1]);
            h = h + hc + o * mass[i + 1];
            m = m + mass[i + 1];
        }
        mass[i] = m;
        moment1[i] = h;
        inertia[i] = in;
    }
    Eigen::Matrix<S, N, N> M;
    for (int j = 0; j < N; ++j) {
        const Vec3<S> a = load_vec3(p.joints[j].axis);
        Vec3<S> f, n;
        if (p.joints[j].type == JointType::kPrismatic) {
            f = a * mass[j];
            n = moment1[j].cross(a);
        } else {
            f = a.cross(moment1[j]);
            n = inertia[j] * a;
        }
        M(j, j) = a.dot(p.joints[j].type == JointType::kPrismatic ? f : n);
        for (int i = j - 1; i >= 0; --i) {
            f = local[i + 1].rot * f;
            n = local[i + 1].rot * n + local[i + 1].pos.cross(f);
            const JointParams<S>& ji = p.joints[i];
            M(i, j) = M(j, i) = load_vec3(ji.axis).dot(ji.type == JointType::kPrismatic ? f : n);
        }
    }
    return M;
}

}  // namespace detail

template <typename S, int N>
Eigen::Matrix<S, N, N> mass_matrix(const ChainParams<S, N>& p, const VecN<S, N>& q) {
    LocalPose<S> local[N];
    detail::local_poses(p, q, local);
    return detail::crba(p, local);
}

// q'' = M(q)^-1 (tau - C(q, q') q' - g(q)).
template <typename S, int N>
VecN<S, N> forward_dynamics(const ChainParams<S, N>& p, const VecN<S, N>& q, const VecN<S, N>& qd,
                            const VecN<S, N>& tau) {
    const VecN<S, N> zero = VecN<S, N>::Zero();
    const VecN<S, N> bias = rnea(p, q, qd, zero);
    return mass_matrix(p, q).ldlt().solve(tau - bias);
}

// J'(q, q') q': end-effector acceleration at q'' = 0 (linear rows first,
// base frame, reference point at the end-effector origin).
template <typename S, int N>
Eigen::Matrix<S, 6, 1> jdot_qdot(const ChainParams<S, N>& p, const VecN<S, N>& q, const VecN<S, N>& qd) {
    LocalPose<S> local[N];
    detail::local_poses(p, q, local);
    const VecN<S, N> zero = VecN<S, N>::Zero();
    const detail::Motion<S, N> m = detail::outward(p, local, qd, zero, Vec3<S>::Zero());
    const Mat3<S> r = detail::last_link_rotation(local);
    const Vec3<S> e = load_vec3(p.ee_xyz);
    const Vec3<S>& w = m.w[N - 1];
    Eigen::Matrix<S, 6, 1> out;
    out.template head<3>() = r * (m.a[N - 1] + m.wd[N - 1].cross(e) + w.cross(w.cross(e)));
    out.template tail<3>() = r * m.wd[N - 1];
    return out;
}

}  // namespace tauq::model
