// Prints the measured error of every fixed-point math routine (Q16.16, and
// sin/cos in Q11.20, in LSB of the format) as the Markdown table of
// docs/fixed-point.md. Run: make fx-report
#include <cstdio>

#include "support/fx_sweeps.hpp"

int main() {
    using namespace tauq::test;
    struct Row {
        const char* name;
        const char* domain;
        ErrorStats s;
    } rows[] = {
        {"sin", "[-4pi, 4pi], every 7th LSB + quadrant points", sweep_sin()},
        {"cos", "[-4pi, 4pi], every 7th LSB + quadrant points", sweep_cos()},
        {"sincos", "[-4pi, 4pi], as sin (the worse of the two)", sweep_sincos()},
        {"sin (large angles)", "whole Q16.16 range, step 1000003 LSB", sweep_sin_large()},
        {"sin, Q11.20", "[-4pi, 4pi], every 112th LSB + quadrant points", sweep_sin<20>()},
        {"cos, Q11.20", "[-4pi, 4pi], every 112th LSB + quadrant points", sweep_cos<20>()},
        {"sincos, Q11.20", "[-4pi, 4pi], as sin (the worse of the two)", sweep_sincos<20>()},
        {"sin (large angles), Q11.20", "whole Q11.20 range, step 1000003 LSB", sweep_sin_large<20>()},
        {"atan2", "rings r = 1e-3..2e4, 0.01 rad steps", sweep_atan2()},
        {"sqrt", "every LSB to 2^20, then geometric to INT32_MAX", sweep_sqrt()},
        {"wrap_angle", "whole Q16.16 range, step 65537 LSB", sweep_wrap()},
    };
    std::printf("| routine | inputs | samples | max error (LSB) | RMS error (LSB) |\n");
    std::printf("|---|---|---:|---:|---:|\n");
    for (const Row& r : rows)
        std::printf("| %s | %s | %lld | %.3Lf | %.3Lf |\n", r.name, r.domain, r.s.count, r.s.max_abs, r.s.rms());
    return 0;
}
