// The constexpr tables generated into the image (build/gen/robots/*.gen.hpp)
// equal what the loader reads from the same URDF: bit for bit in double, and
// in Q16.16 equal to the loaded values rounded once.
#include <cstring>
#include <string>

#include "fx/fixed.hpp"
#include "model/params_convert.hpp"
#include "plant/urdf_chain.hpp"
#include "robots/iiwa14.gen.hpp"
#include "robots/omni3.gen.hpp"
#include "robots/planar2.gen.hpp"
#include "robots/rprp4.gen.hpp"
#include "robots/rrr3.gen.hpp"
#include "support/cmocka.hpp"

namespace {

using tauq::fx::q16;
using namespace tauq::model;

// Field by field: a struct with padding cannot be compared with memcmp.
template <typename S, int N>
bool same(const ChainParams<S, N>& a, const ChainParams<S, N>& b) {
    auto eq = [](const S* x, const S* y, int n) {
        for (int k = 0; k < n; ++k)
            if (!(x[k] == y[k])) return false;
        return true;
    };
    for (int i = 0; i < N; ++i) {
        const auto &x = a.joints[i], &y = b.joints[i];
        if (x.type != y.type || !eq(x.xyz, y.xyz, 3) || !eq(&x.rot[0][0], &y.rot[0][0], 9) || !eq(x.axis, y.axis, 3) ||
            !(x.mass == y.mass) || !eq(x.com, y.com, 3) || !eq(&x.inertia[0][0], &y.inertia[0][0], 9) ||
            !(x.q_min == y.q_min) || !(x.q_max == y.q_max) || !(x.qd_max == y.qd_max) || !(x.tau_max == y.tau_max) ||
            !(x.viscous == y.viscous) || !(x.coulomb == y.coulomb))
            return false;
    }
    return eq(a.ee_xyz, b.ee_xyz, 3) && eq(&a.ee_rot[0][0], &b.ee_rot[0][0], 9) && eq(a.gravity, b.gravity, 3);
}

template <int N>
void check(const char* name, const ChainParams<double, N>& table, const ChainParams<q16, N>& table_q16) {
    const auto loaded = tauq::plant::to_params<N>(tauq::plant::load_chain(std::string("plant/robots/") + name + ".urdf"));
    if (!same(table, loaded)) fail_msg("%s: generated double table differs from the loaded URDF", name);
    const auto rounded = convert_params<q16>(loaded, [](double v) { return q16::from_double(v); });
    if (!same(table_q16, rounded)) fail_msg("%s: generated Q16.16 table differs from the loaded URDF", name);
}

void test_tables_match_urdf(void**) {
    namespace r = tauq::robots;
    check<3>("rrr3", r::rrr3::kParams, r::rrr3::kParamsQ16);
    check<2>("planar2", r::planar2::kParams, r::planar2::kParamsQ16);
    check<4>("rprp4", r::rprp4::kParams, r::rprp4::kParamsQ16);
    check<3>("omni3", r::omni3::kParams, r::omni3::kParamsQ16);
    check<7>("iiwa14", r::iiwa14::kParams, r::iiwa14::kParamsQ16);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_tables_match_urdf)};
    return cmocka_run_group_tests_name("generated robot tables", tests, nullptr, nullptr);
}
