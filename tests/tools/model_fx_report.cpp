// Prints the fixed-point (Q16.16) vs double error of the model algorithms for
// every built-in robot: the table in docs/fixed-point.md. Run: make model-fx-report
#include <cstdio>

#include "support/model_fx_error.hpp"

namespace {

template <int N>
void row(const char* name) {
    auto e = tauq::test::model_fx_error<N>(std::string("plant/robots/") + name + ".urdf", 5000, 7);
    std::printf("| %s | %d | %.1e | %.1e | %.1e | %.1e | %.1e | %u |\n", name, e.samples, e.tau_rel.quantile(0.5),
                e.tau_rel.quantile(0.95), e.tau_rel.quantile(1.0), e.grav_rel.quantile(0.95), e.ee_pos.quantile(0.95),
                e.saturations);
}

}  // namespace

int main() {
    std::printf("| robot | states | RNEA tau rel. err p50 | p95 | max | g(q) rel. err p95 | EE position err p95 (m) | saturated states |\n");
    std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
    row<3>("rrr3");
    row<2>("planar2");
    row<4>("rprp4");
    row<3>("omni3");
    row<7>("iiwa14");
    return 0;
}
