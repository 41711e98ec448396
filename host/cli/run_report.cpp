#include "host/cli/run_report.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "host/cli/input_error.hpp"
#include "host/scenario/expectations.hpp"
#include "host/sil/metrics.hpp"

namespace tauq::cli {

namespace fs = std::filesystem;

void report_run(const scenario::Scenario& sc, const runner::SilResult& r, const std::string& out) {
    const fs::path dir(out);
    const sil::RunMetrics m = sil::compute_metrics(r.log, r.info);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError("cannot create " + dir.string() + ": " + ec.message());
    r.log.write_csv((dir / "log.csv").string());
    m.write_metrics_json((dir / "metrics.json").string());

    const std::vector<scenario::CheckResult> checks = scenario::evaluate(sc.expect, sil::to_expectation_metrics(m));
    int failed = 0;
    for (const scenario::CheckResult& c : checks) failed += c.pass ? 0 : 1;
    double rms = 0;
    for (double v : m.rms_joint_error_rad) rms = std::fmax(rms, v);
    for (const std::string& note : r.notes) std::cout << "  " << note << '\n';
    char line[512];
    std::snprintf(line, sizeof line,
                  "%s: %s %s %s, %.3f s (%llu ticks) in %.2f s (%.3gx real time); max rms joint error %.3g rad, "
                  "final EE error %.3g m, state %s; expect: %zu passed, %d failed -> %s\n",
                  sc.name.c_str(), sc.robot.c_str(), r.info.controller.c_str(), r.info.scalar.c_str(), m.duration_s,
                  static_cast<unsigned long long>(m.ticks), r.info.wall_time_s,
                  r.info.wall_time_s > 0 ? m.duration_s / r.info.wall_time_s : 0.0, rms, m.final_ee_error_m,
                  m.final_state.c_str(), checks.size() - static_cast<size_t>(failed), failed, dir.string().c_str());
    std::cout << line;
    for (const scenario::CheckResult& c : checks)
        if (!c.pass) std::cout << "  " << c.line << '\n';
    std::cout.flush();
    if (failed > 0) throw CLI::RuntimeError(1);
}

}  // namespace tauq::cli
