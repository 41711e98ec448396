// Writes a robot's chain parameters as constexpr tables for the firmware
// image: the URDF loaded on the host, then printed in double (exact, %.17g)
// and in Q16.16 raw integers (so the image needs no floating point).
//   gen_robot_params ROBOT.urdf NAME OUTPUT.hpp
#include <cstdio>
#include <exception>
#include <string>

#include "fx/fixed.hpp"
#include "plant/urdf_chain.hpp"

namespace {

using tauq::fx::q16;

struct Writer {
    std::FILE* out;
    bool fixed;

    void num(double v) {
        if (fixed)
            std::fprintf(out, "F(%ld)", static_cast<long>(q16::from_double(v).raw()));
        else
            std::fprintf(out, "%.17g", v);
    }
    void vec(const double (&v)[3]) {
        std::fprintf(out, "{");
        for (int k = 0; k < 3; ++k) {
            num(v[k]);
            std::fprintf(out, k < 2 ? ", " : "}");
        }
    }
    void mat(const double (&m)[3][3]) {
        std::fprintf(out, "{");
        for (int r = 0; r < 3; ++r) {
            vec(m[r]);
            std::fprintf(out, r < 2 ? ", " : "}");
        }
    }
    void table(const tauq::plant::Chain& c, const char* type, const char* name) {
        std::fprintf(out, "constexpr model::ChainParams<%s, kDof> %s = {\n    {\n", type, name);
        for (const auto& j : c.joints) {
            std::fprintf(out, "        {model::JointType::%s, ",
                         j.type == tauq::model::JointType::kPrismatic ? "kPrismatic" : "kRevolute");
            vec(j.xyz), std::fprintf(out, ", "), mat(j.rot), std::fprintf(out, ", "), vec(j.axis);
            std::fprintf(out, ",\n         "), num(j.mass), std::fprintf(out, ", "), vec(j.com);
            std::fprintf(out, ", "), mat(j.inertia), std::fprintf(out, ",\n         ");
            const double limits[] = {j.q_min, j.q_max, j.qd_max, j.tau_max, j.viscous, j.coulomb};
            for (int k = 0; k < 6; ++k) num(limits[k]), std::fprintf(out, k < 5 ? ", " : "},\n");
        }
        std::fprintf(out, "    },\n    ");
        vec(c.ee_xyz), std::fprintf(out, ",\n    "), mat(c.ee_rot), std::fprintf(out, ",\n    ");
        vec(c.gravity), std::fprintf(out, ",\n};\n");
    }
};

}  // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: %s ROBOT.urdf NAME OUTPUT.hpp\n", argv[0]);
        return 2;
    }
    tauq::plant::Chain chain;
    try {
        chain = tauq::plant::load_chain(argv[1]);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    }
    const std::string tmp = std::string(argv[3]) + ".tmp";
    std::FILE* out = std::fopen(tmp.c_str(), "w");
    if (!out) {
        std::perror(tmp.c_str());
        return 1;
    }
    std::fprintf(out,
                 "// Generated from %s by host/tools/gen_robot_params.cpp: do not edit.\n"
                 "#pragma once\n#include \"fx/fixed.hpp\"\n#include \"model/chain_params.hpp\"\n"
                 "namespace tauq::robots::%s {\nconstexpr int kDof = %d;\n",
                 argv[1], argv[2], chain.dof());
    Writer{out, false}.table(chain, "double", "kParams");
    std::fprintf(out, "namespace q16_raw {\nconstexpr fx::q16 F(int32_t raw) { return fx::q16::from_raw(raw); }\n");
    Writer{out, true}.table(chain, "fx::q16", "kParamsQ16");
    std::fprintf(out, "}  // namespace q16_raw\nusing q16_raw::kParamsQ16;\n}  // namespace tauq::robots::%s\n", argv[2]);
    if (std::fclose(out) != 0 || std::rename(tmp.c_str(), argv[3]) != 0) {
        std::perror(argv[3]);
        return 1;
    }
    return 0;
}
