// Square root of Fixed<F>, exactly rounded, integer arithmetic only.
#pragma once

#include <cstdint>

#include "fx/fixed.hpp"

namespace tauq::fx {

namespace detail {

// floor(sqrt(v)), digit by digit (two bits of v per result bit), starting at
// the highest set bit pair so small inputs take few iterations.
constexpr uint32_t isqrt64(uint64_t v) {
    if (v == 0) return 0;
    uint64_t bit = uint64_t{1} << ((63 - __builtin_clzll(v)) & ~1);
    uint64_t rem = v;
    uint64_t root = 0;
    while (bit != 0) {
        if (rem >= root + bit) {
            rem -= root + bit;
            root = (root >> 1) + bit;
        } else {
            root >>= 1;
        }
        bit >>= 2;
    }
    return static_cast<uint32_t>(root);
}

}  // namespace detail

// sqrt(x) rounded to nearest; x < 0 gives 0 and raises kDomain.
template <int F>
constexpr Fixed<F> sqrt(Fixed<F> x) {
    if (x.raw() < 0) {
        raise(kDomain);
        return Fixed<F>(0);
    }
    const uint64_t v = static_cast<uint64_t>(x.raw()) << F;
    uint64_t r = detail::isqrt64(v);
    if (v - r * r > r) ++r;  // v > r^2 + r  <=>  v > (r + 1/2)^2 for integers
    return Fixed<F>::from_raw(static_cast<int32_t>(r));
}

}  // namespace tauq::fx
