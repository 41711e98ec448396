// The built-in robots' parameters for tests: plant/robots/NAME.urdf through
// the loader (tests run from the repository root).
#pragma once

#include <string>

#include "model/chain_params.hpp"
#include "plant/urdf_chain.hpp"

namespace tauq::test {

template <int N>
model::ChainParams<double, N> robot(const char* name) {
    return plant::to_params<N>(plant::load_chain(std::string("plant/robots/") + name + ".urdf"));
}

}  // namespace tauq::test
