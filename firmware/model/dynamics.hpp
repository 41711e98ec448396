// Rigid-body dynamics of a serial chain: recursive Newton-Euler (RNEA),
// gravity, C(q, q')q', the mass matrix (CRBA), forward dynamics and J'q'.
// tau = M(q) q'' + C(q, q') q' + g(q) - J(q)^T w_ext.
#pragma once

#include "model/bound_params.hpp"
#include "model/fused_products.hpp"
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

// Outward pass into m: link velocities and accelerations; base_acc is the
// base frame's linear acceleration (-gravity to include gravity, 0 without).
// Rotations are applied transposed in place (no 3x3 transpose formed); a
// revolute joint about its own z axis adds its rate and acceleration to
// single entries instead of an axis product. Each link's vectors are written
// where they are kept and read back from there by the next link (no copies).
template <bool kUnrolled = false, typename S, int N>
void outward(const ChainParams<S, N>& p, const LocalPose<S> (&local)[N], const VecN<S, N>& qd,
             const VecN<S, N>& qdd, const NonDeducedT<Vec3<S>>& base_acc, Motion<S, N>& m) {
    const Vec3<S> zero(S(0), S(0), S(0));
    const Vec3<S>* w = &zero;  // the parent's w, wd, a (the base: at rest)
    const Vec3<S>* wd = &zero;
    const Vec3<S>* a = &base_acc;
    for_index<kUnrolled, N, false>([&](int i) {
        const JointParams<S>& j = p.joints[i];
        const Mat3<S>& rot = local[i].rot;
        Vec3<S>& wi = m.w[i];
        Vec3<S>& wdi = m.wd[i];
        Vec3<S>& ai = m.a[i];
        Vec3<S> pa;
        point_acceleration(*a, *wd, *w, local[i].pos, pa);
        mat_t_vec(rot, pa, ai);
        mat_t_vec(rot, *w, wi);
        if (revolute_about_z(j)) {
            // wd_i = R^T wd + z qdd + w_i x (z qd), w_i = R^T w + z qd
            ExactAcc<S> x, y, z;
            for_index<kUnrolled, 3, false>([&](int k) {
                x.add(rot.coeff(k, 0), wd->coeff(k));
                y.add(rot.coeff(k, 1), wd->coeff(k));
                z.add(rot.coeff(k, 2), wd->coeff(k));
            });
            x.add(wi.coeff(1), qd.coeff(i));
            y.sub(wi.coeff(0), qd.coeff(i));
            z.add(qdd.coeff(i));
            wdi.coeffRef(0) = x.get();
            wdi.coeffRef(1) = y.get();
            wdi.coeffRef(2) = z.get();
            wi.coeffRef(2) = wi.coeff(2) + qd.coeff(i);
        } else {
            const Vec3<S> axis = load_vec3(j.axis);
            const Vec3<S> rate = axis * qd.coeff(i);
            mat_t_vec(rot, *wd, wdi);
            if (j.type == JointType::kPrismatic) {
                ai = ai + axis * qdd.coeff(i) + (wi + wi).cross(rate);
            } else {
                wdi = wdi + axis * qdd.coeff(i) + wi.cross(rate);
                wi = wi + rate;
            }
        }
        w = &wi;
        wd = &wdi;
        a = &ai;
    });
}

// Inward pass: joint forces into tau from the link motions; optional
// end-effector wrench (base frame) needs the last link's base-frame rotation
// (last_rot, read only with ext). Link i's force and moment, with the
// child's wrench carried in, are each one sum:
//   f_i = m a_c + R f,   n_i = I wd + w x (I w) + c x (m a_c) + R n + p x (R f).
// The child's wrench and link i's are two alternating buffers (no copies).
template <bool kUnrolled = false, typename S, int N>
void inward(const ChainParams<S, N>& p, const LocalPose<S> (&local)[N], const Motion<S, N>& m,
            const Wrench<S>* ext, const Mat3<S>* last_rot, VecN<S, N>& tau) {
    Vec3<S> f[2] = {Vec3<S>(S(0), S(0), S(0)), Vec3<S>(S(0), S(0), S(0))};  // exerted on link i+1 by link i,
    Vec3<S> n[2] = {Vec3<S>(S(0), S(0), S(0)), Vec3<S>(S(0), S(0), S(0))};  // frame i+1: [child], [link i]
    int child_buf = 0;
    if (ext != nullptr) {
        const Vec3<S> fe = last_rot->transpose() * ext->force;
        f[0] = -fe;
        n[0] = -(last_rot->transpose() * ext->moment + load_vec3(p.ee_xyz).cross(fe));
    }
    for_index<kUnrolled, N, true>([&](int i) {
        const JointParams<S>& j = p.joints[i];
        const Vec3<S> c = load_vec3(j.com);
        const Vec3<S>& w = m.w[i];
        const Vec3<S>& wd = m.wd[i];
        Vec3<S> ac, force, iw;
        point_acceleration(m.a[i], wd, w, c, ac);
        for_index<kUnrolled, 3, false>([&](int k) {
            force.coeffRef(k) = ac.coeff(k) * j.mass;
            ExactAcc<S> acc;
            for_index<kUnrolled, 3, false>([&](int l) { acc.add(j.inertia[k][l], w.coeff(l)); });
            iw.coeffRef(k) = acc.get();
        });
        const bool child = i < N - 1;
        const Vec3<S>& fchild = f[child_buf];
        const Vec3<S>& nchild = n[child_buf];
        Vec3<S>& fi = f[child_buf ^ 1];
        Vec3<S>& ni = n[child_buf ^ 1];
        Vec3<S> fr;  // the child's force in frame i
        if (child) mat_vec(local[i + 1].rot, fchild, fr);
        const Vec3<S>& fc = child ? fr : fchild;
        for_index<kUnrolled, 3, false>([&](int k) {
            ExactAcc<S> fa;
            fa.add(force.coeff(k));
            fa.add(fc.coeff(k));
            fi.coeffRef(k) = fa.get();
            ExactAcc<S> na;
            for_index<kUnrolled, 3, false>([&](int l) { na.add(j.inertia[k][l], wd.coeff(l)); });
            add_cross(na, w, iw, k);
            add_cross(na, c, force, k);
            if (child) {
                const Mat3<S>& rot = local[i + 1].rot;
                for_index<kUnrolled, 3, false>([&](int l) { na.add(rot.coeff(k, l), nchild.coeff(l)); });
                add_cross(na, local[i + 1].pos, fc, k);
            } else {
                na.add(nchild.coeff(k));
            }
            ni.coeffRef(k) = na.get();
        });
        child_buf ^= 1;
        if (revolute_about_z(j)) {
            tau.coeffRef(i) = ni.coeff(2);
        } else {
            tau.coeffRef(i) = dot3(load_vec3(j.axis), j.type == JointType::kPrismatic ? fi : ni);
        }
    });
}

template <typename S, int N>
Mat3<S> last_link_rotation(const LocalPose<S> (&local)[N]) {
    Mat3<S> r = local[0].rot;
    for (int i = 1; i < N; ++i) r = mat_mat(r, local[i].rot);
    return r;
}

// The RNEA on parameters p (rnea() below picks p's bound copy when it can).
template <bool kUnrolled, typename S, int N>
VecN<S, N> rnea_of(const ChainParams<S, N>& p, const LocalPoses<S, N>& local, const VecN<S, N>& qd,
                   const VecN<S, N>& qdd, const Wrench<S>* ext) {
    const Vec3<S> g = load_vec3(p.gravity);
    const Vec3<S> base_acc(-g.coeff(0), -g.coeff(1), -g.coeff(2));
    detail::Motion<S, N> m;
    detail::outward<kUnrolled>(p, local.joint, qd, qdd, base_acc, m);
    VecN<S, N> tau;
    if (ext != nullptr) {
        const Mat3<S> last = detail::last_link_rotation(local.joint);
        detail::inward<kUnrolled>(p, local.joint, m, ext, &last, tau);
    } else {
        detail::inward<kUnrolled>(p, local.joint, m, ext, static_cast<const Mat3<S>*>(nullptr), tau);
    }
    return tau;
}

// sin and cos of q out of line: the bound copy below is flattened, and
// three to seven inlined copies of the table lookup would cost more flash
// than the call.
template <typename S>
[[gnu::noinline]] SinCos<S> sincos_out_of_line(S q) {
    return sincos_of(q);
}

// rnea_of on the bound table (model/bound_params.hpp), where its constants
// fold, and so do the joint poses at q (R0 Rz(q) of an axis-aligned origin).
// One copy only, for the controllers' case: q given, no external wrench (a
// wrench or the LocalPoses overload would each add a flattened copy of
// 5-8 KB flash per 3 joints for paths that run generic).
template <typename S, int N>
TAUQ_BOUND_FLATTEN VecN<S, N> rnea_bound_at(const VecN<S, N>& q, const VecN<S, N>& qd, const VecN<S, N>& qdd) {
    const ChainParams<S, N>& p = *BoundParams<S, N>::kParams;
    LocalPoses<S, N> local;
    for_index<true, N, false>([&](int i) {
        const JointParams<S>& j = p.joints[i];
        if (revolute_about_z(j)) {
            rotate_about_z(j.rot, sincos_out_of_line(q.coeff(i)), local.joint[i].rot);
            for (int k = 0; k < 3; ++k) local.joint[i].pos.coeffRef(k) = j.xyz[k];
        } else {
            joint_pose(j, q.coeff(i), local.joint[i]);
        }
    });
    return rnea_of<true>(p, local, qd, qdd, static_cast<const Wrench<S>*>(nullptr));
}

}  // namespace detail

// Inverse dynamics: the joint forces that produce q'' at (q, q') under
// gravity, with an optional wrench applied to the end effector. The
// LocalPoses overloads take the tick's shared joint poses (local_poses(p, q)).
template <typename S, int N>
VecN<S, N> rnea(const ChainParams<S, N>& p, const LocalPoses<S, N>& local, const VecN<S, N>& qd,
                const VecN<S, N>& qdd, const Wrench<S>* ext = nullptr) {
    return detail::rnea_of<false>(p, local, qd, qdd, ext);
}

template <typename S, int N>
VecN<S, N> rnea(const ChainParams<S, N>& p, const VecN<S, N>& q, const VecN<S, N>& qd, const VecN<S, N>& qdd,
                const Wrench<S>* ext = nullptr) {
    if constexpr (BoundParams<S, N>::kParams != nullptr)
        if (ext == nullptr && is_bound(p)) return detail::rnea_bound_at(q, qd, qdd);
    return detail::rnea_of<false>(p, local_poses(p, q), qd, qdd, ext);
}

// g(q): joint forces holding the arm still against gravity.
template <typename S, int N>
VecN<S, N> gravity(const ChainParams<S, N>& p, const LocalPoses<S, N>& local) {
    const VecN<S, N> zero = VecN<S, N>::Zero();
    return rnea(p, local, zero, zero);
}

template <typename S, int N>
VecN<S, N> gravity(const ChainParams<S, N>& p, const VecN<S, N>& q) {
    const VecN<S, N> zero = VecN<S, N>::Zero();
    return rnea(p, q, zero, zero);  // = gravity(p, local_poses(p, q)), bound when p is
}

// C(q, q') q': Coriolis and centrifugal joint forces (no gravity).
template <typename S, int N>
VecN<S, N> coriolis(const ChainParams<S, N>& p, const VecN<S, N>& q, const VecN<S, N>& qd) {
    const LocalPoses<S, N> local = local_poses(p, q);
    const VecN<S, N> zero = VecN<S, N>::Zero();
    detail::Motion<S, N> m;
    detail::outward(p, local.joint, qd, zero, Vec3<S>::Zero(), m);
    VecN<S, N> tau;
    detail::inward(p, local.joint, m, static_cast<const Wrench<S>*>(nullptr), static_cast<const Mat3<S>*>(nullptr),
                   tau);
    return tau;
}

// M(q) by the Composite Rigid Body Algorithm (CRBA), in 3-D vectors.
//
// Inward pass: composite body i = links i..N-1 rigidly frozen at q, held in
// link i's frame as mass m_i, first moment h_i = sum m_k c_k (mass times the
// composite COM: no division, nothing lost for small masses) and rotational
// inertia I_i about link i's origin. Composite i is link i (its COM inertia
// moved to the origin: I + m (|c|^2 1 - c c^T)) plus composite i+1 carried
// into frame i by the local pose (R, p):
//   m_i = m_link + m_{i+1},  h_i = m_link c + R h_{i+1} + m_{i+1} p,
//   I_i = I_link' + R I_{i+1} R^T + 2 (p.h) 1 - (h p^T + p h^T) + m (|p|^2 1 - p p^T),
// with h = R h_{i+1}, m = m_{i+1}. Then column j: the wrench (f, n) about
// link j's origin that gives composite j a unit joint-j acceleration at rest
//   revolute axis a:  f = a x h_j,  n = I_j a;    prismatic:  f = m_j a,  n = h_j x a;
// M_jj = a . (n or f), and M_ij (i < j) is joint i's axis on that wrench
// carried inward as in the RNEA inward pass (f' = R f, n' = R n + p x f').
// One composite per link plus N(N-1)/2 wrench transforms; exactly symmetric.
//
// Fixed point: sums of products go through detail::Acc (int64, one rounding
// per output entry), which halves the error of plain saturating Eigen
// expressions here. Every intermediate is a physical quantity of a composite
// (kg, kg m, kg m^2 about a link origin, and the N, N m of the unit-
// acceleration wrench), so for the project's robots all stay far inside
// Q16.16's +-32768 (largest: rrr3's composite inertia about its base,
// sum m r^2 < 50 kg m^2; iiwa14's < 10 kg m^2). Measured against double
// (tests/unit/test_model_fixed.cpp): relative Frobenius error p95 1.4e-5
// (rrr3), 5.0e-5 (iiwa14), no saturation within the joint limits.
namespace detail {

// One composite step (the formulas above) with one rounding per entry of
// I_i (at most 12 products) and of h_i; R I_{i+1} is rounded once on the way.
template <typename S>
void add_composite(const JointParams<S>& j, const LocalPose<S>* child, S child_mass, const Vec3<S>& child_h,
                   const Mat3<S>& child_inertia, S* mass, Vec3<S>* moment1, Mat3<S>* inertia) {
    const Vec3<S> c = load_vec3(j.com);
    Vec3<S> mc;  // m c: the link's own first moment
    for (int k = 0; k < 3; ++k) mc.coeffRef(k) = c.coeff(k) * j.mass;
    Vec3<S> hc, mo;  // R h_{i+1}, m_{i+1} p
    Mat3<S> ri;      // R I_{i+1}
    if (child != nullptr) {
        hc = mat_vec(child->rot, child_h);
        for (int k = 0; k < 3; ++k) mo.coeffRef(k) = child->pos.coeff(k) * child_mass;
        ri = mat_mat(child->rot, child_inertia);
    }
    for (int a = 0; a < 3; ++a)
        for (int b = a; b < 3; ++b) {
            ExactAcc<S> acc;
            acc.add(j.inertia[a < b ? a : b][a < b ? b : a]);  // upper triangle: symmetric by construction
            if (a == b) {
                for (int k = 0; k < 3; ++k)
                    if (k != a) acc.add(mc.coeff(k), c.coeff(k));
            } else {
                acc.sub(mc.coeff(a), c.coeff(b));
            }
            if (child != nullptr) {
                const Vec3<S>& o = child->pos;
                for (int k = 0; k < 3; ++k) acc.add(ri.coeff(a, k), child->rot.coeff(b, k));
                if (a == b) {
                    for (int k = 0; k < 3; ++k) {
                        if (k == a) continue;
                        acc.add(hc.coeff(k), o.coeff(k));
                        acc.add(hc.coeff(k), o.coeff(k));
                        acc.add(mo.coeff(k), o.coeff(k));
                    }
                } else {
                    acc.sub(hc.coeff(a), o.coeff(b));
                    acc.sub(o.coeff(a), hc.coeff(b));
                    acc.sub(mo.coeff(a), o.coeff(b));
                }
            }
            inertia->coeffRef(a, b) = inertia->coeffRef(b, a) = acc.get();
        }
    for (int k = 0; k < 3; ++k) {
        ExactAcc<S> acc;
        acc.add(mc.coeff(k));
        if (child != nullptr) {
            acc.add(hc.coeff(k));
            acc.add(mo.coeff(k));
        }
        moment1->coeffRef(k) = acc.get();
    }
    *mass = child != nullptr ? j.mass + child_mass : j.mass;
}

template <typename S, int N>
Eigen::Matrix<S, N, N> crba(const ChainParams<S, N>& p, const LocalPose<S> (&local)[N]) {
    S mass[N];
    Vec3<S> moment1[N];  // first moment about link i's origin, link i frame
    Mat3<S> inertia[N];  // rotational inertia about link i's origin, link i frame
    add_composite<S>(p.joints[N - 1], nullptr, S(0), Vec3<S>::Zero(), Mat3<S>::Zero(), &mass[N - 1], &moment1[N - 1],
                     &inertia[N - 1]);
    for (int i = N - 2; i >= 0; --i)
        add_composite(p.joints[i], &local[i + 1], mass[i + 1], moment1[i + 1], inertia[i + 1], &mass[i], &moment1[i],
                      &inertia[i]);
    Eigen::Matrix<S, N, N> M;
    for (int j = 0; j < N; ++j) {
        Vec3<S> f, n;
        if (revolute_about_z(p.joints[j])) {  // f = z x h, n = I z
            f = Vec3<S>(-moment1[j].coeff(1), moment1[j].coeff(0), S(0));
            n = inertia[j].col(2);
            M.coeffRef(j, j) = n.coeff(2);
        } else {
            const Vec3<S> a = load_vec3(p.joints[j].axis);
            const bool prismatic = p.joints[j].type == JointType::kPrismatic;
            f = prismatic ? Vec3<S>(a * mass[j]) : cross3(a, moment1[j]);
            n = prismatic ? cross3(moment1[j], a) : mat_vec(inertia[j], a);
            M.coeffRef(j, j) = dot3(a, prismatic ? f : n);
        }
        for (int i = j - 1; i >= 0; --i) {
            f = mat_vec(local[i + 1].rot, f);
            n = carried_moment(local[i + 1].rot, n, local[i + 1].pos, f);
            const JointParams<S>& ji = p.joints[i];
            const S mij = revolute_about_z(ji) ? n.coeff(2)
                                               : dot3(load_vec3(ji.axis), ji.type == JointType::kPrismatic ? f : n);
            M.coeffRef(i, j) = M.coeffRef(j, i) = mij;
        }
    }
    return M;
}

}  // namespace detail

template <typename S, int N>
Eigen::Matrix<S, N, N> mass_matrix(const ChainParams<S, N>& p, const LocalPoses<S, N>& local) {
    return detail::crba(p, local.joint);
}

template <typename S, int N>
Eigen::Matrix<S, N, N> mass_matrix(const ChainParams<S, N>& p, const VecN<S, N>& q) {
    return mass_matrix(p, local_poses(p, q));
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
// base frame, reference point at the end-effector origin). last_rot: link
// N-1's base-frame rotation (ChainPoses::link_rot[N - 1] when FK is at hand).
template <typename S, int N>
Eigen::Matrix<S, 6, 1> jdot_qdot(const ChainParams<S, N>& p, const LocalPoses<S, N>& local, const VecN<S, N>& qd,
                                 const detail::NonDeducedT<Mat3<S>>& last_rot) {
    const VecN<S, N> zero = VecN<S, N>::Zero();
    detail::Motion<S, N> m;
    detail::outward(p, local.joint, qd, zero, Vec3<S>::Zero(), m);
    const Vec3<S> e = load_vec3(p.ee_xyz);
    const Vec3<S>& w = m.w[N - 1];
    Eigen::Matrix<S, 6, 1> out;
    out.template head<3>() = detail::mat_vec(last_rot, detail::point_acceleration(m.a[N - 1], m.wd[N - 1], w, e));
    out.template tail<3>() = detail::mat_vec(last_rot, m.wd[N - 1]);
    return out;
}

template <typename S, int N>
Eigen::Matrix<S, 6, 1> jdot_qdot(const ChainParams<S, N>& p, const LocalPoses<S, N>& local, const VecN<S, N>& qd) {
    return jdot_qdot(p, local, qd, detail::last_link_rotation(local.joint));
}

template <typename S, int N>
Eigen::Matrix<S, 6, 1> jdot_qdot(const ChainParams<S, N>& p, const VecN<S, N>& q, const VecN<S, N>& qd) {
    return jdot_qdot(p, local_poses(p, q), qd);
}

}  // namespace tauq::model
