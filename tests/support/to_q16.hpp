// Double vectors to Q16.16 (host tests only), entry by entry, rounded.
#pragma once

#include "fx/eigen.hpp"

namespace tauq::test {

template <int R>
Eigen::Matrix<fx::q16, R, 1> to_q16(const Eigen::Matrix<double, R, 1>& v) {
    return v.unaryExpr([](double x) { return fx::q16::from_double(x); }).eval();
}

}  // namespace tauq::test
