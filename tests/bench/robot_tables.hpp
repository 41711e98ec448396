// A built-in robot's parameter tables in scalar S, as the firmware uses
// them: the generated double and Q16.16 tables themselves (build/gen/robots),
// and for float a converted copy made once and kept for the whole process
// (controllers hold a pointer to their model).
#pragma once

#include "fx/eigen.hpp"
#include "fx/generic.hpp"
#include "model/params_convert.hpp"

namespace tauq::bench {

template <typename S, int N>
const model::ChainParams<S, N>& robot_tables(const model::ChainParams<double, N>& pd,
                                             const model::ChainParams<fx::q16, N>& pq) {
    if constexpr (fx::kIsFixed<S>) {
        return pq;
    } else if constexpr (sizeof(S) == sizeof(double)) {
        return pd;
    } else {
        static_assert(sizeof(S) == sizeof(float), "double, float or Q16.16");
        return *new model::ChainParams<S, N>(  // one per robot, never freed
            model::convert_params<S>(pd, [](double v) { return static_cast<S>(v); }));
    }
}

}  // namespace tauq::bench
