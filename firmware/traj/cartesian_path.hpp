// End-effector paths driven by a profile s(t) (seed 000 sec. 2):
//   line    p = p0 + s (p1 - p0);
//   circle  p = c + r (cos(2 pi s) u + sin(2 pi s) w), u = (p0 - c) / r,
//           w = n x u; by default c = p0 + r y and n = x, which is the seed's
//           x = c_x, y = c_y - r cos 2 pi s, z = c_z - r sin 2 pi s.
// With theta = 2 pi s: v = r theta' (-sin u + cos w) and
// a = r theta'' (-sin u + cos w) - r theta'^2 (cos u + sin w). (The seed's
// printed acceleration uses s'^2 where s'' belongs.)
// Orientation: constant, or the shortest rotation from R0 to R1 (slerp),
// R(s) = R0 Rot(axis, s phi), omega = R0 axis phi s', alpha = R0 axis phi s''.
#pragma once

#include <cstdint>

#include "fx/generic.hpp"
#include "model/spatial.hpp"
#include "traj/profile.hpp"

namespace tauq::traj {

enum class PathKind : uint8_t { kLine = 0, kCircle = 1 };

template <typename S>
struct CartesianSample {
    model::Vec3<S> p, v, a;        // m, m/s, m/s^2 (base frame)
    model::Mat3<S> r;              // orientation
    model::Vec3<S> omega, alpha;   // rad/s, rad/s^2 (base frame)
};

namespace detail {

// sin, cos of 2 pi s (s a fraction of a turn; fixed point: exact binary angle).
template <typename S>
model::SinCos<S> sincos_turns(PreciseT<S> s) {
    if constexpr (fx::kIsFixed<S>) {
        constexpr int kShift = 32 - PreciseT<S>::kFracBits;
        const uint32_t bam = static_cast<uint32_t>(static_cast<uint64_t>(static_cast<int64_t>(s.raw()) << kShift));
        const auto sc = fx::sincos_bam<S::kFracBits>(bam);
        return {sc.sin, sc.cos};
    } else {
        return model::sincos_of(static_cast<S>(fx::kTwoPi * static_cast<double>(s)));
    }
}

template <typename S>
S norm3(const model::Vec3<S>& v) {
    using std::sqrt;
    return sqrt(v(0) * v(0) + v(1) * v(1) + v(2) * v(2));
}

template <typename S>
bool finite3(const model::Vec3<S>& v) {
    return fx::is_finite(v(0)) && fx::is_finite(v(1)) && fx::is_finite(v(2));
}

}  // namespace detail

template <typename S>
class CartesianPath {
public:
    using Vec3 = model::Vec3<S>;
    using Mat3 = model::Mat3<S>;

    TrajError configure_line(const Vec3& p0, const Vec3& p1) {
        if (!detail::finite3(p0) || !detail::finite3(p1)) return TrajError::kNotFinite;
        const Vec3 d = p1 - p0;
        const S len = detail::norm3(d);
        if (!(len > S(0))) return TrajError::kZeroLength;
        kind_ = PathKind::kLine;
        p0_ = p0;
        delta_ = d;
        length_ = len;
        return TrajError::kOk;
    }

    // The seed's circle: centre p0 + r y, in the y-z plane (normal x).
    TrajError configure_circle(const Vec3& p0, S radius) {
        const Vec3 c = p0 + Vec3(S(0), radius, S(0));
        return configure_circle(p0, c, Vec3(S(1), S(0), S(0)));
    }

    // Circle through p0 about centre c, turning right-handed about n.
    TrajError configure_circle(const Vec3& p0, const Vec3& c, const Vec3& n) {
        if (!detail::finite3(p0) || !detail::finite3(c) || !detail::finite3(n)) return TrajError::kNotFinite;
        const Vec3 radial = p0 - c;
        const S r = detail::norm3(radial);
        if (!(r > S(0))) return TrajError::kZeroRadius;
        const S nn = detail::norm3(n);
        if (!(nn > S(0))) return TrajError::kBadGeometry;
        const Vec3 u = radial / r, nu = n / nn;
        const S off_plane = u.dot(nu);
        if (off_plane > S(1) / S(1000) || off_plane < -(S(1) / S(1000))) return TrajError::kBadGeometry;
        kind_ = PathKind::kCircle;
        p0_ = p0;
        centre_ = c;
        radius_ = r;
        u_ = u;
        w_ = nu.cross(u);
        if constexpr (fx::kIsFixed<S>) {
            length_ = fx::mul_as<S>(fx::Fixed<28>::from_raw(1686629713), r);  // 2 pi in Q3.28
        } else {
            length_ = static_cast<S>(fx::kTwoPi) * r;
        }
        return TrajError::kOk;
    }

    void set_orientation(const Mat3& r) {
        r0_ = r;
        phi_ = S(0);
        axis0_ = Vec3(S(1), S(0), S(0));
    }

    // Shortest rotation from r0 to r1 over the path.
    TrajError set_slerp(const Mat3& r0, const Mat3& r1) {
        const Mat3 rel = r0.transpose() * r1;
        const Vec3 v((rel(2, 1) - rel(1, 2)) / S(2), (rel(0, 2) - rel(2, 0)) / S(2), (rel(1, 0) - rel(0, 1)) / S(2));
        const S c = (rel(0, 0) + rel(1, 1) + rel(2, 2) - S(1)) / S(2);
        const S sn = detail::norm3(v);
        Vec3 axis(S(1), S(0), S(0));
        if (c > S(0)) {
            if (sn > S(0)) axis = v / sn;
        } else {  // beyond 90 degrees: the axis from the symmetric part, sign from v
            const Mat3 b = (rel + rel.transpose()) / S(2) - c * Mat3::Identity();
            int i = 0;
            for (int k = 1; k < 3; ++k)
                if (b(k, k) > b(i, i)) i = k;
            const Vec3 col = b.col(i);
            const S len = detail::norm3(col);
            if (!(len > S(0))) return TrajError::kBadGeometry;
            axis = col / len;
            if (axis.dot(v) < S(0)) axis = -axis;
        }
        r0_ = r0;
        phi_ = model::atan2_of(sn, c);
        axis0_ = axis;
        return TrajError::kOk;
    }

    PathKind kind() const { return kind_; }
    S length() const { return length_; }  // m
    const Vec3& start() const { return p0_; }
    const Vec3& centre() const { return centre_; }
    S radius() const { return radius_; }

    CartesianSample<S> sample(const AbscissaSample<S>& s, uint32_t rate_hz) const {
        CartesianSample<S> out;
        if (kind_ == PathKind::kLine) {
            for (int i = 0; i < 3; ++i) {
                out.p(i) = along(s, p0_(i), delta_(i));
                out.v(i) = rate1(s, delta_(i), rate_hz);
                out.a(i) = rate2(s, delta_(i), rate_hz);
            }
        } else {
            const model::SinCos<S> sc = detail::sincos_turns<S>(s.s);
            const S speed = rate1(s, length_, rate_hz);     // r theta'
            const S tangential = rate2(s, length_, rate_hz);  // r theta''
            const Vec3 radial = sc.cos * u_ + sc.sin * w_;
            const Vec3 tangent = sc.cos * w_ - sc.sin * u_;
            out.p = centre_ + radius_ * radial;
            out.v = speed * tangent;
            out.a = tangential * tangent - (speed * speed / radius_) * radial;
        }
        const Vec3 axis = r0_ * axis0_;
        out.r = r0_ * model::axis_rotation(axis0_, model::sincos_of(fx::mul_as<S>(s.s, phi_)));
        out.omega = rate1(s, phi_, rate_hz) * axis;
        out.alpha = rate2(s, phi_, rate_hz) * axis;
        return out;
    }

private:
    PathKind kind_ = PathKind::kLine;
    Vec3 p0_ = Vec3::Zero(), delta_ = Vec3::Zero(), centre_ = Vec3::Zero(), u_ = Vec3::Zero(), w_ = Vec3::Zero();
    S radius_{0}, length_{0};
    Mat3 r0_ = Mat3::Identity();
    Vec3 axis0_ = Vec3(S(1), S(0), S(0));
    S phi_{0};
};

// A path and the profile that drives it, sampled by tick.
template <typename S>
struct CartesianMove {
    CartesianPath<S> path;
    Profile<S> profile;
    uint32_t rate_hz = 1000;

    Tick duration() const { return profile.duration(); }
    CartesianSample<S> sample(Tick k) const { return path.sample(profile.sample(k), rate_hz); }
};

}  // namespace tauq::traj
