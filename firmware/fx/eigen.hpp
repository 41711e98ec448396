// Eigen with Fixed<F> scalars, and Eigen's firmware configuration.
//
// Include this instead of <Eigen/...> everywhere in firmware: it routes
// eigen_assert to a trap (Eigen's own assert vanishes under NDEBUG, and with it
// EIGEN_NO_MALLOC's guard), and teaches Eigen what a Fixed<F> is.
#pragma once

#ifdef EIGEN_CORE_H
#error "include fx/eigen.hpp before any Eigen header"
#endif

#ifndef EIGEN_NO_MALLOC
#define EIGEN_NO_MALLOC
#endif
#ifndef EIGEN_NO_IO
#define EIGEN_NO_IO
#endif

// On the target (-Os), Eigen's coefficient accessors, constructors and
// assignment kernels were out-of-line calls of a few instructions each
// (~10 % of a tick); Eigen marks them EIGEN_STRONG_INLINE, which GCC takes
// as a plain hint. Forced there, they cost less flash than the calls.
#if defined(TAUQ_TARGET) && defined(__GNUC__) && !defined(EIGEN_STRONG_INLINE)
#define EIGEN_STRONG_INLINE inline __attribute__((always_inline))
#endif

// On the target, Eigen unrolls copies and coefficient-wise expressions only up
// to cost 20 (default 110): copies of 7-vectors and 6x7 matrices become loops,
// -4.4 KB of iiwa14's flash, its os_id tick 0.4 % fewer instructions. Reductions (sums, dot
// products, the coefficients of products) keep the default's choice, below:
// a loop adds left to right and the unrolled code in halves, and saturating
// Q16.16 sums in another order could differ from SIL's (the host's default).
#if defined(TAUQ_TARGET) && !defined(EIGEN_UNROLLING_LIMIT)
#define EIGEN_UNROLLING_LIMIT 20
#define TAUQ_EIGEN_REDUX_UNROLLING_LIMIT 110  // Eigen's default EIGEN_UNROLLING_LIMIT
#endif

namespace tauq::fx {
// A failed Eigen assertion (dimension mismatch, forbidden heap use) stops the
// program: a HardFault on the board, SIGILL on the host.
[[noreturn]] inline void eigen_assert_failed() { __builtin_trap(); }
}  // namespace tauq::fx

#ifndef eigen_assert
#define eigen_assert(x)                                              \
    do {                                                             \
        if (!static_cast<bool>(x)) ::tauq::fx::eigen_assert_failed(); \
    } while (false)
#endif

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products
#include <Eigen/LU>
#include <limits>

#include "fx/fixed.hpp"
#include "fx/sqrt.hpp"

namespace tauq::fx {

// The rest of what Eigen's numext asks of a real scalar, found by ADL.
template <int F>
constexpr Fixed<F> conj(Fixed<F> x) {
    return x;
}
template <int F>
constexpr Fixed<F> real(Fixed<F> x) {
    return x;
}
template <int F>
constexpr Fixed<F> imag(Fixed<F>) {
    return Fixed<F>(0);
}
template <int F>
constexpr bool isfinite(Fixed<F>) {
    return true;
}
template <int F>
constexpr bool isnan(Fixed<F>) {
    return false;
}
template <int F>
constexpr bool isinf(Fixed<F>) {
    return false;
}

}  // namespace tauq::fx

namespace std {

template <int F>
class numeric_limits<tauq::fx::Fixed<F>> {
    using T = tauq::fx::Fixed<F>;

public:
    static constexpr bool is_specialized = true;
    static constexpr bool is_signed = true;
    static constexpr bool is_integer = false;
    static constexpr bool is_exact = true;
    static constexpr bool has_infinity = false;
    static constexpr bool has_quiet_NaN = false;
    static constexpr bool has_signaling_NaN = false;
    static constexpr bool is_bounded = true;
    static constexpr bool is_modulo = false;  // saturates
    static constexpr int radix = 2;
    static constexpr int digits = 31;
    static constexpr int digits10 = 9;
    static constexpr int max_digits10 = 10;
    static constexpr float_round_style round_style = round_to_nearest;
    // min() is the smallest positive value, as for floating types: LDLT and
    // Householder use it as their "is this pivot zero?" tolerance.
    static constexpr T min() noexcept { return T::lsb(); }
    static constexpr T max() noexcept { return T::max(); }
    static constexpr T lowest() noexcept { return T::min(); }
    static constexpr T epsilon() noexcept { return T::lsb(); }
    static constexpr T round_error() noexcept { return T::from_raw(int32_t{1} << (F - 1)); }
    static constexpr T infinity() noexcept { return T::max(); }
    static constexpr T quiet_NaN() noexcept { return T(0); }
    static constexpr T signaling_NaN() noexcept { return T(0); }
    static constexpr T denorm_min() noexcept { return T::lsb(); }
};

}  // namespace std

namespace Eigen {

template <int F>
struct NumTraits<tauq::fx::Fixed<F>> : GenericNumTraits<tauq::fx::Fixed<F>> {
    using T = tauq::fx::Fixed<F>;
    using Real = T;
    using NonInteger = T;
    using Nested = T;
    using Literal = T;
    enum {
        IsComplex = 0,
        IsInteger = 0,
        IsSigned = 1,
        RequireInitialization = 0,  // trivially copyable: memcpy is fine
        ReadCost = 1,
        AddCost = 2,  // int64 add + saturation compare
        MulCost = 4,  // 32x32->64 multiply, rounding shift, saturation
    };
    static constexpr T epsilon() { return T::lsb(); }
    // "Approximately zero" for isApprox/isMuchSmallerThan: 2^(F/4) LSB,
    // 16 LSB in Q16.16, well above rounding noise of a short dot product.
    static constexpr T dummy_precision() { return T::from_raw(int32_t{1} << (F / 4)); }
    static constexpr T highest() { return T::max(); }
    static constexpr T lowest() { return T::min(); }
    static constexpr int digits10() { return (F * 30103) / 100000; }
    static constexpr int digits() { return 31; }
    static constexpr T infinity() { return T::max(); }
    static constexpr T quiet_NaN() { return T(0); }
};

}  // namespace Eigen

#ifdef TAUQ_EIGEN_REDUX_UNROLLING_LIMIT
namespace Eigen::internal {
// A sum or product reduction the lower EIGEN_UNROLLING_LIMIT would make a
// loop: unrolled as under the default limit (Eigen's own unroller), or the
// default's loop, so every reduction adds in the host's order.
template <typename Func, typename Evaluator>
struct tauq_redux_in_default_order {
    using Scalar = typename Evaluator::Scalar;
    template <typename XprType>
    EIGEN_STRONG_INLINE static Scalar run(const Evaluator& eval, const Func& func, const XprType& xpr) {
        if constexpr (redux_traits<Func, Evaluator>::Cost <= TAUQ_EIGEN_REDUX_UNROLLING_LIMIT) {
            return redux_impl<Func, Evaluator, DefaultTraversal, CompleteUnrolling>::run(eval, func, xpr);
        } else {  // as redux_impl<Func, Evaluator, DefaultTraversal, NoUnrolling>
            Scalar res = eval.coeffByOuterInner(0, 0);
            for (Index i = 1; i < xpr.innerSize(); ++i) res = func(res, eval.coeffByOuterInner(0, i));
            for (Index i = 1; i < xpr.outerSize(); ++i)
                for (Index j = 0; j < xpr.innerSize(); ++j) res = func(res, eval.coeffByOuterInner(i, j));
            return res;
        }
    }
};
template <typename S, typename Evaluator>
struct redux_impl<scalar_sum_op<S, S>, Evaluator, DefaultTraversal, NoUnrolling>
    : tauq_redux_in_default_order<scalar_sum_op<S, S>, Evaluator> {};
template <typename S, typename Evaluator>
struct redux_impl<scalar_product_op<S, S>, Evaluator, DefaultTraversal, NoUnrolling>
    : tauq_redux_in_default_order<scalar_product_op<S, S>, Evaluator> {};
}  // namespace Eigen::internal
#endif
