// Controller update cost in double: rrr3, omni3, iiwa14 (see bench_controllers.hpp).
#include "fx/eigen.hpp"
// after fx/eigen.hpp (the firmware's Eigen configuration comes first)
#include "bench/bench_controllers.hpp"
#include "bench/robot_tables.hpp"
#include "robots/iiwa14.gen.hpp"
#include "robots/omni3.gen.hpp"
#include "robots/rrr3.gen.hpp"

namespace {

namespace r = tauq::robots;
using tauq::bench::register_controllers;
using tauq::bench::robot_tables;
using S = double;

const bool registered = [] {
    register_controllers<S, 3>("rrr3", r::rrr3::kParams, robot_tables<S>(r::rrr3::kParams, r::rrr3::kParamsQ16));
    register_controllers<S, 3>("omni3", r::omni3::kParams, robot_tables<S>(r::omni3::kParams, r::omni3::kParamsQ16));
    register_controllers<S, 7>("iiwa14", r::iiwa14::kParams,
                               robot_tables<S>(r::iiwa14::kParams, r::iiwa14::kParamsQ16));
    return true;
}();

}  // namespace
