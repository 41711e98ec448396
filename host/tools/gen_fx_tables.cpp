// Writes the constant tables of the fixed-point math (firmware/fx/trig.hpp) as
// a header. Computed here, on the host, in long double, so that the firmware
// itself contains no floating point at all.
#include <cmath>
#include <cstdio>

#include "generated_header.hpp"
#include <cstdlib>

namespace {

constexpr int kTableBits = 8;  // 256 intervals per quarter wave / per unit ratio
constexpr long double kPi = 3.141592653589793238462643383279502884L;

long long round_ll(long double v) { return std::llround(v); }

}  // namespace

int main(int argc, char** argv) {
    std::FILE* out = tauq::tools::open_generated_header(argc, argv, "host/tools/gen_fx_tables.cpp");
    if (!out) return 2;
    const int n = 1 << kTableBits;
    std::fprintf(out,
                 "namespace tauq::fx::tables {\n"
                 "constexpr int kTableBits = %d;\n"
                 "// pi * 2^61\n"
                 "constexpr int64_t kPiQ61 = %lldLL;\n"
                 "// 2^33 / (2 pi): radians (Q-F) times this, >> (F + 1) = binary angle\n"
                 "constexpr int64_t kRadToBam33 = %lldLL;\n",
                 kTableBits, round_ll(kPi * std::ldexp(1.0L, 61)),
                 round_ll(std::ldexp(1.0L, 33) / (2 * kPi)));
    std::fprintf(out, "// sin(i * (pi/2) / %d) in Q30, i = 0..%d\n", n, n);
    std::fprintf(out, "constexpr int32_t kSinQ30[%d] = {\n", n + 1);
    for (int i = 0; i <= n; ++i)
        std::fprintf(out, "%ld,%s", static_cast<long>(round_ll(std::sin(kPi / 2 * i / n) * std::ldexp(1.0L, 30))),
                     i % 8 == 7 ? "\n" : " ");
    std::fprintf(out, "};\n// atan(i / %d) in Q30, i = 0..%d\n", n, n);
    std::fprintf(out, "constexpr int32_t kAtanQ30[%d] = {\n", n + 1);
    for (int i = 0; i <= n; ++i)
        std::fprintf(out, "%ld,%s", static_cast<long>(round_ll(std::atan(static_cast<long double>(i) / n) *
                                                                std::ldexp(1.0L, 30))),
                     i % 8 == 7 ? "\n" : " ");
    std::fprintf(out, "};\n}  // namespace tauq::fx::tables\n");
    return std::fclose(out) == 0 ? 0 : 1;
}
