// The image's robot, bound at compile time (the target build: its generated
// constexpr table); unbound (nullptr) everywhere else, e.g. on the host,
// where the parameters come from a URDF at run time.
//
// Why: the built-in robots' tables are full of exact zeros and ones
// (axis-aligned origins, diagonal inertias, COMs on one axis). Model code
// handed the bound table runs a copy compiled against those constants
// (flattened, joint loops unrolled), in which they fold away with results
// bit-identical to the generic code: a product with a raw 0 adds exactly 0
// to a detail::Acc sum, and one with 1.0 (raw 2^F) adds (2^F b) >> 4, the
// same value as the shift b << (F - 4) the compiler emits for it.
//
// To bind: specialise BoundParams<S, N> with kParams = &table, before any
// model header is instantiated (firmware/app/control_main.cpp).
#pragma once

#include <utility>

#include "model/chain_params.hpp"

#if defined(__GNUC__)
#define TAUQ_BOUND_FLATTEN __attribute__((flatten, noinline))
#define TAUQ_JOINT_STEP_INLINE inline __attribute__((always_inline))
#else
#define TAUQ_BOUND_FLATTEN
#define TAUQ_JOINT_STEP_INLINE inline
#endif

namespace tauq::model {

template <typename S, int N>
struct BoundParams {
    static constexpr const ChainParams<S, N>* kParams = nullptr;
};

// p is the bound table (so its entries may be read as constants).
template <typename S, int N>
constexpr bool is_bound(const ChainParams<S, N>& p) {
    if constexpr (BoundParams<S, N>::kParams == nullptr) {
        (void)p;
        return false;
    } else {
        return &p == BoundParams<S, N>::kParams;
    }
}

namespace detail {

template <int N, bool kDescending, typename F, int... I>
TAUQ_JOINT_STEP_INLINE void each_joint_unrolled(F& step, std::integer_sequence<int, I...>) {
    (step(kDescending ? N - 1 - I : I), ...);
}

// step(i) for i = 0 .. N-1 (descending: N-1 .. 0): over joints, or over a
// 3-vector's entries. kUnrolled (the bound copy): one inlined step per i,
// each with i a constant, so that entries of a bound table fold; otherwise
// one loop (no flash per step).
template <bool kUnrolled, int N, bool kDescending, typename F>
TAUQ_JOINT_STEP_INLINE void for_index(F&& step) {
    if constexpr (kUnrolled) {
        each_joint_unrolled<N, kDescending>(step, std::make_integer_sequence<int, N>{});
    } else if constexpr (kDescending) {
        for (int i = N - 1; i >= 0; --i) step(i);
    } else {
        for (int i = 0; i < N; ++i) step(i);
    }
}

}  // namespace detail
}  // namespace tauq::model
