// `--substeps N` of `tauq sil` and `tauq pil`: the ODE plant's integration
// steps per control tick for this run, instead of the scenario's
// plant.substeps. Fewer run faster and less accurately (docs/plant.md has
// the convergence figures); more make a reference for a convergence check.
#pragma once

#include <string>

#include "host/scenario/scenario.hpp"

namespace CLI {
class App;
}

namespace tauq::cli {

struct SubstepsOption {
    int substeps = 0;  // 0: the scenario's
};

void add_substeps_option(CLI::App* cmd, SubstepsOption* o);
// Sets sc->plant.substeps when given and returns the note the run prints
// ("" when not given); throws InputError outside 1..1000.
std::string apply_substeps(const SubstepsOption& o, scenario::Scenario* sc);

}  // namespace tauq::cli
