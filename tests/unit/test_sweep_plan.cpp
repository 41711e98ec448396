// Sweep planning (host/sweep/): field paths, the counter-based draws (their
// moments against the distributions', determinism), the Wilson interval
// against published values, and a plan's shape: run count, grid order,
// common random numbers, values inside their ranges, [*] expansion.
// Run from the repository root.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include "host/sweep/draws.hpp"
#include "host/sweep/plan.hpp"
#include "host/sweep/wilson.hpp"
#include "host/sweep/yaml_path.hpp"

#include "support/cmocka.hpp"

namespace sw = tauq::sweep;

namespace {

bool path_fails(const std::string& p) {
    try {
        sw::parse_path(p);
    } catch (const std::invalid_argument&) {
        return true;
    }
    return false;
}

void paths(void** /*state*/) {
    const auto s = sw::parse_path("plant.perturb.com_offset[1][2]");
    assert_int_equal(static_cast<int>(s.size()), 5);
    assert_string_equal(s[2].key.c_str(), "com_offset");
    assert_int_equal(s[3].index, 1);
    assert_int_equal(s[4].index, 2);
    assert_true(sw::parse_path("a.b[*]").back().every());
    for (const char* bad : {"", "a.", "[0]", "a[x]", "a[", "a..b", "a-b", "a[1]b"}) {
        if (!path_fails(bad)) std::fprintf(stderr, "'%s' parsed\n", bad);
        assert_true(path_fails(bad));
    }
    YAML::Node doc = YAML::Load("controller: {kp: 1}\nplant: {perturb: {mass_scale: [1, 1, 1]}}\n");
    const auto all = sw::expand(doc, sw::parse_path("plant.perturb.mass_scale[*]"));
    assert_int_equal(static_cast<int>(all.size()), 3);
    assert_string_equal(all[2].c_str(), "plant.perturb.mass_scale[2]");
    sw::set(doc, sw::parse_path("plant.perturb.mass_scale[1]"), YAML::Node("0.9"));
    sw::set(doc, sw::parse_path("plant.encoder.noise_counts"), YAML::Node("2"));  // maps created
    assert_string_equal(doc["plant"]["perturb"]["mass_scale"][1].Scalar().c_str(), "0.9");
    assert_string_equal(doc["plant"]["encoder"]["noise_counts"].Scalar().c_str(), "2");
    bool threw = false;
    try {
        sw::expand(doc, sw::parse_path("controller.kp[0]"));  // a single value
    } catch (const std::invalid_argument&) {
        threw = true;
    }
    assert_true(threw);
}

void draws(void** /*state*/) {
    const int n = 200000;
    double su = 0, su2 = 0, sn = 0, sn2 = 0, sn4 = 0;
    for (int i = 0; i < n; ++i) {
        const double u = sw::unit_draw(42, static_cast<uint64_t>(i), 3, 0);
        const double z = sw::normal_draw(42, static_cast<uint64_t>(i), 3, 0);
        assert_true(u > 0 && u < 1);
        su += u, su2 += u * u, sn += z, sn2 += z * z, sn4 += z * z * z * z;
    }
    const double mu = su / n, vu = su2 / n - mu * mu, mn = sn / n, vn = sn2 / n - mn * mn, k4 = sn4 / n;
    std::printf("# %d draws: uniform mean %.4f var %.5f (1/2, 1/12 = %.5f); normal mean %.4f var %.4f 4th moment %.3f (0, 1, 3)\n",
                n, mu, vu, 1.0 / 12, mn, vn, k4);
    // Five standard errors of each estimate.
    assert_true(std::fabs(mu - 0.5) < 5 * std::sqrt(1.0 / 12 / n));
    assert_true(std::fabs(vu - 1.0 / 12) < 5 * std::sqrt(1.0 / 180 / n));
    assert_true(std::fabs(mn) < 5 / std::sqrt(n));
    assert_true(std::fabs(vn - 1) < 5 * std::sqrt(2.0 / n));
    assert_true(std::fabs(k4 - 3) < 5 * std::sqrt(96.0 / n));
    assert_true(sw::unit_draw(1, 2, 3, 4) == sw::unit_draw(1, 2, 3, 4));
    assert_true(sw::unit_draw(1, 2, 3, 4) != sw::unit_draw(1, 2, 3, 5));
    assert_true(sw::unit_draw(1, 2, 3, 4) != sw::unit_draw(2, 2, 3, 4));
}

// Closed forms of the Wilson interval: k = 0 -> [0, z²/(n + z²)], k = n -> [n/(n + z²), 1];
// k = n/2 -> 1/2 ± z/(1 + z²/n)·sqrt(1/(4n) + z²/(4n²)) (0.26340 at n = 10).
void wilson(void** /*state*/) {
    const auto a = sw::wilson_interval(0, 10), b = sw::wilson_interval(5, 10), c = sw::wilson_interval(10, 10);
    std::printf("# Wilson 95 %%: 0/10 [%.4f, %.4f], 5/10 [%.4f, %.4f], 10/10 [%.4f, %.4f]\n", a.first, a.second,
                b.first, b.second, c.first, c.second);
    assert_true(a.first == 0 && std::fabs(a.second - 0.27753) < 1e-5);
    assert_true(std::fabs(b.first - 0.23659) < 1e-5 && std::fabs(b.second - 0.76341) < 1e-5);
    assert_true(std::fabs(c.first - 0.72247) < 1e-5 && std::fabs(c.second - 1) < 1e-12);
}

void a_plan(void** /*state*/) {
    char dir[] = "/tmp/tauq_sweep_XXXXXX";
    assert_non_null(mkdtemp(dir));
    const std::string base = std::string(dir) + "/base.yaml";
    std::ofstream(base) << "robot: rrr3\nduration_s: 0.1\ninitial: {q: [0, 0, 0]}\ncontroller: {kind: pd, kp: 1, kd: 1}\n"
                           "reference: {kind: step, q: [0, 0, 0]}\n";
    const std::string text = "base: base.yaml\nseed: 9\nsamples: 50\nset: {plant.perturb.mass_scale: [1, 1, 1]}\n"
                             "parameters:\n"
                             "  - {path: controller.kp, values: [1, 2]}\n"
                             "  - {path: controller.kd, linspace: [0.5, 1.5, 3]}\n"
                             "  - {path: \"plant.perturb.mass_scale[*]\", normal: [1, 0.05]}\n"
                             "  - {path: plant.payload_kg, log_uniform: [0.001, 10]}\n";
    const sw::Sweep s = sw::load_sweep_text(text, std::string(dir) + "/s.yaml");
    tauq::scenario::LoadOptions o;
    const sw::Plan p = sw::make_plan(s, o, std::string(dir) + "/runs");
    assert_int_equal(static_cast<int>(p.runs.size()), 2 * 3 * 50);
    assert_int_equal(static_cast<int>(p.columns.size()), 6);
    // Grid order: kp slowest, then kd; the same draws at every grid point.
    assert_string_equal(p.runs[0].values[0].c_str(), "1");
    assert_string_equal(p.runs[150].values[0].c_str(), "2");
    assert_string_equal(p.runs[50].values[1].c_str(), "1");
    for (int i = 0; i < 50; ++i)
        for (size_t c = 2; c < 6; ++c) assert_string_equal(p.runs[i].values[c].c_str(), p.runs[250 + i].values[c].c_str());
    double mean_log = 0;
    std::set<std::string> distinct;
    for (int i = 0; i < 50; ++i) {
        const double kg = std::stod(p.runs[i].values[5]);
        assert_true(kg >= 0.001 && kg <= 10);
        mean_log += std::log10(kg) / 50;
        distinct.insert(p.runs[i].values[2]);
    }
    assert_int_equal(static_cast<int>(distinct.size()), 50);
    std::printf("# log-uniform 1e-3..10: mean log10 of 50 draws %.3f (-1 expected, sd of the mean %.3f)\n", mean_log,
                4 / std::sqrt(12.0 * 50));
    assert_true(std::fabs(mean_log + 1) < 4 * 4 / std::sqrt(12.0 * 50));
    // Planning again gives the same text.
    const sw::Plan q = sw::make_plan(s, o, std::string(dir) + "/runs");
    for (size_t i = 0; i < p.runs.size(); ++i) assert_string_equal(p.runs[i].yaml.c_str(), q.runs[i].yaml.c_str());
    assert_string_equal(sw::manifest_json(p).c_str(), sw::manifest_json(q).c_str());
    unlink(base.c_str());
    rmdir(dir);
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(paths),
        cmocka_unit_test(draws),
        cmocka_unit_test(wilson),
        cmocka_unit_test(a_plan),
    };
    return cmocka_run_group_tests(tests, nullptr, nullptr);
}
