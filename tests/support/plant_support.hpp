// Shared by the plant tests: the plant names they use, the built-in robots
// as plant::Chain, and a plant's state vectors as fixed-size Eigen vectors.
#pragma once

#include <string>
#include <vector>

#include "fx/eigen.hpp"
#include "model/spatial.hpp"
#include "plant/ode_plant.hpp"
#include "plant/plant_options.hpp"
#include "plant/reference_plant.hpp"
#include "plant/urdf_chain.hpp"

namespace tauq::test {

using model::VecN;
using plant::Chain;
using plant::OdePlant;
using plant::Plant;
using plant::PlantOptions;
using plant::ReferencePlant;

// plant/robots/NAME.urdf (tests run from the repository root).
inline plant::Chain chain_of(const char* name) {
    return plant::load_chain(std::string("plant/robots/") + name + ".urdf");
}

template <int N>
model::VecN<double, N> vec(const std::vector<double>& v) {
    return Eigen::Map<const model::VecN<double, N>>(v.data());
}

}  // namespace tauq::test
