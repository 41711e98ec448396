#include "host/runner/sil_runner.hpp"

#include <stdexcept>
#include <string>

#include "host/dof_dispatch.hpp"
#include "host/runner/memory_transport.hpp"
#include "model/number_format.hpp"
#include "plant/urdf_chain.hpp"

namespace tauq::runner {

RunResult run_sil(const scenario::Scenario& sc, scenario::Scalar scalar, void (*progress)(double)) {
    SessionOptions o;
    o.scalar = scalar;
    std::optional<RunResult> result;
    const bool built = with_dof(RobotDofs{}, sc.dof, [&](auto dof) {
        constexpr int N = decltype(dof)::value;
        const model::ChainParams<double, N> pd = plant::to_params<N>(sc.chain);
        const auto run = [&](auto scalar_tag) {
            using S = typename decltype(scalar_tag)::type;
            MemoryTransport<S, N> firmware(pd, sc.robot, sc.rate_hz);
            result.emplace(run_session(sc, o, firmware, progress));
        };
        switch (scalar) {
            case scenario::Scalar::kDouble: run(std::common_type<double>{}); break;
            case scenario::Scalar::kFloat: run(std::common_type<float>{}); break;
            case scenario::Scalar::kFixed:
                // the robot's own format, from its ranges (model/number_format.hpp), as on the target
                if (model::control_frac_bits(pd) == model::kFineFracBits)
                    run(std::common_type<fx::Fixed<model::kFineFracBits>>{});
                else
                    run(std::common_type<fx::Fixed<model::kCoarseFracBits>>{});
                break;
        }
    });
    if (!built)
        throw std::runtime_error("tauq sil runs robots of " + dof_list(RobotDofs{}) + " joints; " + sc.robot + " has " +
                                 std::to_string(sc.dof));
    return std::move(*result);
}

}  // namespace tauq::runner
