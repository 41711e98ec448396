// `--substeps`: see substeps_option.hpp.
#include "host/cli/substeps_option.hpp"

#include <CLI/CLI.hpp>

#include "host/cli/input_error.hpp"

namespace tauq::cli {

void add_substeps_option(CLI::App* cmd, SubstepsOption* o) {
    cmd->add_option("--substeps", o->substeps,
                    "plant steps per control tick, 1..1000 (default: the scenario's plant.substeps, else 4 for the ODE "
                    "plant, 1 RK4 step for the reference plant); "
                    "fewer run faster and less accurately")
        ->check(CLI::Range(1, 1000));
}

std::string apply_substeps(const SubstepsOption& o, scenario::Scenario* sc) {
    if (o.substeps == 0) return "";
    if (o.substeps < 1 || o.substeps > 1000) throw InputError("--substeps: must be in 1..1000");
    const int was = scenario::plant_substeps(sc->plant);
    sc->plant.substeps = o.substeps;
    return "plant: " + std::to_string(o.substeps) + " substep(s) per tick (--substeps; the scenario's: " +
           std::to_string(was) + ")";
}

}  // namespace tauq::cli
