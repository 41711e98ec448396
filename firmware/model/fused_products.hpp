// 3-vector and 3x3 products of the model algorithms with one rounding per
// output entry (detail::Acc), for every scalar.
#pragma once

#include "model/accumulator.hpp"
#include "model/spatial.hpp"

namespace tauq::model::detail {

// Entries are read with coeff() and written with coeffRef(): Eigen's
// operator() checks bounds through eigen_assert (kept in firmware, a trap),
// which at -Os leaves every access an out-of-line call; the loops here have
// their bounds fixed at compile time.

template <typename S>
S dot3(const Vec3<S>& a, const Vec3<S>& b) {
    ExactAcc<S> acc;
    for (int k = 0; k < 3; ++k) acc.add(a.coeff(k), b.coeff(k));
    return acc.get();
}

// The kernels below write into `out` (which must not alias an input): at
// -Os a returned Vec3 costs an out-of-line zero-initialising constructor in
// the callee and an out-of-line Eigen copy in the caller, about as much as
// the 9 products. The value-returning forms are for code off the hot paths.

// m v
template <typename S>
void mat_vec(const Mat3<S>& m, const Vec3<S>& v, Vec3<S>& out) {
    TAUQ_UNROLL3 for (int r = 0; r < 3; ++r) {
        ExactAcc<S> acc;
        TAUQ_UNROLL3 for (int k = 0; k < 3; ++k) acc.add(m.coeff(r, k), v.coeff(k));
        out.coeffRef(r) = acc.get();
    }
}

template <typename S>
Vec3<S> mat_vec(const Mat3<S>& m, const Vec3<S>& v) {
    Vec3<S> out;
    mat_vec(m, v, out);
    return out;
}

// m^T v (a rotation's inverse applied without forming the transpose)
template <typename S>
void mat_t_vec(const Mat3<S>& m, const Vec3<S>& v, Vec3<S>& out) {
    TAUQ_UNROLL3 for (int r = 0; r < 3; ++r) {
        ExactAcc<S> acc;
        TAUQ_UNROLL3 for (int k = 0; k < 3; ++k) acc.add(m.coeff(k, r), v.coeff(k));
        out.coeffRef(r) = acc.get();
    }
}

template <typename S>
Vec3<S> mat_t_vec(const Mat3<S>& m, const Vec3<S>& v) {
    Vec3<S> out;
    mat_t_vec(m, v, out);
    return out;
}

// out = v, entry by entry (inline, where Eigen's assignment is a call at -Os)
template <typename S>
TAUQ_ACC_INLINE void copy3(const Vec3<S>& v, Vec3<S>& out) {
    for (int k = 0; k < 3; ++k) out.coeffRef(k) = v.coeff(k);
}

// a b
template <typename S>
Mat3<S> mat_mat(const Mat3<S>& a, const Mat3<S>& b) {
    Mat3<S> out;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            ExactAcc<S> acc;
            TAUQ_UNROLL3 for (int k = 0; k < 3; ++k) acc.add(a.coeff(r, k), b.coeff(k, c));
            out.coeffRef(r, c) = acc.get();
        }
    return out;
}

// acc(r) += (a x b)(r): two products of the cross product's row r.
template <typename S>
TAUQ_ACC_INLINE void add_cross(ExactAcc<S>& acc, const Vec3<S>& a, const Vec3<S>& b, int r) {
    const int u = (r + 1) % 3, w = (r + 2) % 3;
    acc.add(a.coeff(u), b.coeff(w));
    acc.sub(a.coeff(w), b.coeff(u));
}

template <typename S>
Vec3<S> cross3(const Vec3<S>& a, const Vec3<S>& b) {
    Vec3<S> out;
    TAUQ_UNROLL3 for (int r = 0; r < 3; ++r) {
        ExactAcc<S> acc;
        add_cross(acc, a, b, r);
        out.coeffRef(r) = acc.get();
    }
    return out;
}

// a + wd x r + w x (w x r): the classical acceleration of a point r of a body
// whose origin accelerates with a (angular velocity w, acceleration wd).
// w x r is rounded once, each output entry once more.
template <typename S>
void point_acceleration(const Vec3<S>& a, const Vec3<S>& wd, const Vec3<S>& w, const Vec3<S>& r, Vec3<S>& out) {
    Vec3<S> wr;
    TAUQ_UNROLL3 for (int k = 0; k < 3; ++k) {
        ExactAcc<S> acc;
        add_cross(acc, w, r, k);
        wr.coeffRef(k) = acc.get();
    }
    TAUQ_UNROLL3 for (int k = 0; k < 3; ++k) {
        ExactAcc<S> acc;
        acc.add(a.coeff(k));
        add_cross(acc, wd, r, k);
        add_cross(acc, w, wr, k);
        out.coeffRef(k) = acc.get();
    }
}

template <typename S>
Vec3<S> point_acceleration(const Vec3<S>& a, const Vec3<S>& wd, const Vec3<S>& w, const Vec3<S>& r) {
    Vec3<S> out;
    point_acceleration(a, wd, w, r, out);
    return out;
}

// R n + p x f (the moment of a wrench carried into the parent frame; f is
// already in the parent frame), one rounding per entry.
template <typename S>
Vec3<S> carried_moment(const Mat3<S>& r, const Vec3<S>& n, const Vec3<S>& p, const Vec3<S>& f) {
    Vec3<S> out;
    TAUQ_UNROLL3 for (int a = 0; a < 3; ++a) {
        ExactAcc<S> acc;
        TAUQ_UNROLL3 for (int k = 0; k < 3; ++k) acc.add(r.coeff(a, k), n.coeff(k));
        add_cross(acc, p, f, a);
        out.coeffRef(a) = acc.get();
    }
    return out;
}

}  // namespace tauq::model::detail
