// libFuzzer harness for the scenario loader (host/scenario/): the input is
// the text of a scenario file. A malformed file must end in a ScenarioError
// (or the URDF loader's ModelError for its robot): anything else escaping,
// a crash, or an ASan/UBSan report is a finding. A ScenarioError must name
// the file and a line ("fuzz.yaml:LINE:..."). Robots come from plant/robots:
// run from the repository root. tests/fuzz/README.md: building, running.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "host/scenario/scenario_loader.hpp"
#include "plant/urdf_chain.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        tauq::scenario::load_scenario_text(text, "fuzz.yaml");
    } catch (const tauq::scenario::ScenarioError& e) {
        if (std::strncmp(e.what(), "fuzz.yaml:", 10) != 0) {
            std::fprintf(stderr, "fuzz_scenario: error without file:line: %s\n", e.what());
            std::abort();
        }
    } catch (const tauq::plant::ModelError&) {
        // the robot's URDF (a path the scenario named) did not load: reported with its path
    }
    return 0;
}

#ifdef TAUQ_FUZZ_MAIN
#include <fstream>
#include <sstream>
// Without libFuzzer (g++): runs each file named on the command line once.
int main(int argc, char** argv) {
    for (int a = 1; a < argc; ++a) {
        std::ifstream f(argv[a], std::ios::binary);
        std::stringstream ss;
        ss << f.rdbuf();
        const std::string s = ss.str();
        LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(s.data()), s.size());
    }
    std::printf("fuzz_scenario: %d input(s) ok\n", argc - 1);
    return 0;
}
#endif
