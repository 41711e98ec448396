// Writes the expected results of the firmware self-test (firmware/app/selftest.cpp),
// computed here in long double from the definitions (round to nearest, ties away
// from zero, saturate), independently of the firmware's integer code.
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "generated_header.hpp"

namespace {

constexpr int kF = 16;
constexpr long double kOne = 65536.0L;
constexpr long double kPi = 3.141592653589793238462643383279502884L;

struct Rounded {
    int32_t raw;
    bool saturated;
};

// Nearest raw value of v (in units of 1 LSB), ties away from zero, clamped.
Rounded to_raw(long double v_lsb) {
    const long double r = v_lsb >= 0 ? std::floor(v_lsb + 0.5L) : -std::floor(-v_lsb + 0.5L);
    if (r > 2147483647.0L) return {INT32_MAX, true};
    if (r < -2147483648.0L) return {INT32_MIN, true};
    return {static_cast<int32_t>(r), false};
}

int32_t q16(long double v) { return to_raw(v * kOne).raw; }

uint32_t lcg_state = 12345u;
int32_t lcg_raw(int32_t span) {  // uniform-ish raw in [-span, span]
    lcg_state = lcg_state * 1664525u + 1013904223u;
    return static_cast<int32_t>(static_cast<int64_t>(lcg_state % (2u * static_cast<uint32_t>(span) + 1u)) - span);
}

void emit_binary(std::FILE* out, const char* name, const int32_t (*pairs)[2], int n, char op) {
    std::fprintf(out, "constexpr BinaryCase %s[] = {\n", name);
    for (int i = 0; i < n; ++i) {
        const long double a = pairs[i][0], b = pairs[i][1];
        Rounded r{};
        bool div0 = false;
        switch (op) {
        case '+': r = to_raw(a + b); break;
        case '*': r = to_raw(a * b / kOne); break;
        case '/':
            if (b == 0) {
                r = {a >= 0 ? INT32_MAX : INT32_MIN, false};
                div0 = true;
            } else {
                r = to_raw(a * kOne / b);
            }
            break;
        }
        std::fprintf(out, "    {%ld, %ld, %ld, %s},\n", static_cast<long>(pairs[i][0]), static_cast<long>(pairs[i][1]),
                     static_cast<long>(r.raw), (r.saturated || div0) ? "true" : "false");
    }
    std::fprintf(out, "};\n");
}

}  // namespace

int main(int argc, char** argv) {
    std::FILE* out = tauq::tools::open_generated_header(argc, argv, "host/tools/gen_selftest_vectors.cpp");
    if (!out) return 2;
    std::fprintf(out,
                 "namespace tauq::app::selftest_vectors {\n"
                 "struct BinaryCase { int32_t a, b, expect; bool flagged; };\n"
                 "struct TrigCase { int32_t x, sin, cos; };\n"
                 "struct Atan2Case { int32_t y, x, angle; };\n"
                 "struct SqrtCase { int32_t x, root; };\n");

    int32_t pairs[24][2] = {
        {65536, 65536}, {98304, -43690}, {-1, 1}, {INT32_MAX, 2 * 65536}, {INT32_MIN, -65536},
        {INT32_MIN, 65536}, {32768, 1}, {-32768, 1}, {123456789, -987}, {3, 21845},
    };
    int n = 10;
    for (; n < 24; ++n) pairs[n][0] = lcg_raw(40 << 16), pairs[n][1] = lcg_raw(40 << 16);
    emit_binary(out, "kAdd", pairs, n, '+');
    emit_binary(out, "kMul", pairs, n, '*');
    int32_t div_pairs[24][2];
    for (int i = 0; i < n; ++i) div_pairs[i][0] = pairs[i][0], div_pairs[i][1] = pairs[i][1];
    div_pairs[2][1] = 0;   // +-/0
    div_pairs[6][1] = 0;
    div_pairs[7][1] = 0;
    emit_binary(out, "kDiv", div_pairs, n, '/');

    const long double angles[] = {0, kPi / 2, -kPi / 2, kPi, -kPi, 2 * kPi, kPi / 4, -3 * kPi / 4, 1, -2.5L,
                                  100, -1000, 12345.678L};
    std::fprintf(out, "constexpr TrigCase kTrig[] = {\n");
    for (long double a : angles) {
        const int32_t x = q16(a);
        const long double xq = x / kOne;  // the angle the firmware actually sees
        std::fprintf(out, "    {%ld, %ld, %ld},\n", static_cast<long>(x), static_cast<long>(q16(std::sin(xq))),
                     static_cast<long>(q16(std::cos(xq))));
    }
    std::fprintf(out, "};\n");

    // Q11.20 (iiwa14, omni3): the second-order interpolation, 0.54 LSB.
    const long double angles_q20[] = {0, kPi / 2, -kPi / 2, kPi, -kPi, 2 * kPi, kPi / 4, -3 * kPi / 4, 1, -2.5L,
                                      0.123456L, 100, -1000, 2000.5L};
    std::fprintf(out, "constexpr TrigCase kTrigQ20[] = {\n");
    for (long double a : angles_q20) {
        const long double one = 1 << 20;
        const int32_t x = to_raw(a * one).raw;
        const long double xq = x / one;
        std::fprintf(out, "    {%ld, %ld, %ld},\n", static_cast<long>(x), static_cast<long>(to_raw(std::sin(xq) * one).raw),
                     static_cast<long>(to_raw(std::cos(xq) * one).raw));
    }
    std::fprintf(out, "};\n");

    const long double yx[][2] = {{0, 1}, {1, 0}, {0, -1}, {-1, 0}, {1, 1}, {-1, -1}, {1e-4L, -1}, {-1e-4L, -1},
                                 {3, 4}, {-5, 12}, {200, -0.001L}, {0.5L, 0.25L}};
    std::fprintf(out, "constexpr Atan2Case kAtan2[] = {\n");
    for (const auto& c : yx) {
        const int32_t y = q16(c[0]), x = q16(c[1]);
        std::fprintf(out, "    {%ld, %ld, %ld},\n", static_cast<long>(y), static_cast<long>(x),
                     static_cast<long>(q16(std::atan2(y / kOne, x / kOne))));
    }
    std::fprintf(out, "};\n");

    const int32_t roots[] = {0, 1, 2, 65536, 131072, 1 << 20, 123456789, INT32_MAX, 7, 3000000};
    std::fprintf(out, "constexpr SqrtCase kSqrt[] = {\n");
    for (int32_t r : roots)
        std::fprintf(out, "    {%ld, %ld},\n", static_cast<long>(r), static_cast<long>(q16(std::sqrt(r / kOne))));
    std::fprintf(out, "};\n");

    // A well-conditioned SPD system A x = b, solved here by Cramer's rule.
    const long double A[3][3] = {{4, 1, 0.5L}, {1, 3, 0.25L}, {0.5L, 0.25L, 2}};
    const long double b[3] = {1, -2, 0.5L};
    int32_t Aq[3][3], bq[3];
    long double Ad[3][3], bd[3];
    for (int i = 0; i < 3; ++i) {
        bq[i] = q16(b[i]);
        bd[i] = bq[i] / kOne;
        for (int j = 0; j < 3; ++j) Aq[i][j] = q16(A[i][j]), Ad[i][j] = Aq[i][j] / kOne;
    }
    auto det = [](const long double m[3][3]) {
        return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
               m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
    };
    const long double d = det(Ad);
    std::fprintf(out, "constexpr int32_t kSolveA[9] = {");
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) std::fprintf(out, "%ld, ", static_cast<long>(Aq[i][j]));
    std::fprintf(out, "};\nconstexpr int32_t kSolveB[3] = {%ld, %ld, %ld};\nconstexpr int32_t kSolveX[3] = {",
                 static_cast<long>(bq[0]), static_cast<long>(bq[1]), static_cast<long>(bq[2]));
    for (int k = 0; k < 3; ++k) {
        long double m[3][3];
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) m[i][j] = j == k ? bd[i] : Ad[i][j];
        std::fprintf(out, "%ld, ", static_cast<long>(q16(det(m) / d)));
    }
    std::fprintf(out, "};\n}  // namespace tauq::app::selftest_vectors\n");
    return std::fclose(out) == 0 ? 0 : 1;
}
