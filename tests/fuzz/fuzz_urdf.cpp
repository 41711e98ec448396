// libFuzzer harness for the URDF loader (plant/urdf_chain): the input is the
// text of a URDF file, written to a per-process file in /dev/shm (the loader
// reads paths) and loaded as a chain. A malformed file must end in a
// ModelError naming the file; anything else escaping, a crash, or an
// ASan/UBSan report is a finding. urdfdom's console messages are silenced.
// tests/fuzz/README.md: building, running.
#include <unistd.h>

#include <console_bridge/console.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "plant/urdf_chain.hpp"

namespace {
std::string scratch_path() {
    static const std::string path = "/dev/shm/tauq_fuzz_urdf_" + std::to_string(getpid()) + ".urdf";
    return path;
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
    const std::string path = scratch_path();
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(data, 1, size, f);
    std::fclose(f);
    try {
        const tauq::plant::Chain c = tauq::plant::load_chain(path);
        if (c.dof() <= 0) {
            std::fprintf(stderr, "fuzz_urdf: a chain without movable joints was accepted\n");
            std::abort();
        }
    } catch (const tauq::plant::ModelError& e) {
        if (std::strncmp(e.what(), path.c_str(), path.size()) != 0) {
            std::fprintf(stderr, "fuzz_urdf: error without the file name: %s\n", e.what());
            std::abort();
        }
    }
    std::remove(path.c_str());
    return 0;
}

#ifdef TAUQ_FUZZ_MAIN
#include <fstream>
#include <sstream>
// Without libFuzzer (g++): runs each file named on the command line once.
int main(int argc, char** argv) {
    LLVMFuzzerInitialize(nullptr, nullptr);
    for (int a = 1; a < argc; ++a) {
        std::ifstream in(argv[a], std::ios::binary);
        std::stringstream ss;
        ss << in.rdbuf();
        const std::string s = ss.str();
        LLVMFuzzerTestOneInput(reinterpret_cast<const uint8_t*>(s.data()), s.size());
    }
    std::printf("fuzz_urdf: %d input(s) ok\n", argc - 1);
    return 0;
}
#endif
