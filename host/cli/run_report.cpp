#include "host/cli/run_report.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <utility>

#include "host/cli/input_error.hpp"
#include "host/scenario/expectations.hpp"
#include "host/sil/metrics.hpp"
#include "host/sil/run_log.hpp"

namespace tauq::cli {

namespace fs = std::filesystem;

namespace {

// link.json: what the host's link faults did to the SENSOR frames and what
// the firmware counted (its STATUS report), so a test can hold the two together.
void write_link_counts(const runner::RunResult& r, const fs::path& dir) {
    const proto::StatusReport& f = r.firmware;
    const runner::RunResult::Injected& i = r.injected;
    std::string s = "{\n  \"injected\": {\"dropped\": " + std::to_string(i.dropped) +
                    ", \"corrupted\": " + std::to_string(i.corrupted) + ", \"delayed\": " + std::to_string(i.delayed) +
                    ", \"duplicated\": " + std::to_string(i.duplicated) + "},\n  \"firmware\": {";
    const std::pair<const char*, uint32_t> fields[] = {
        {"acked", f.acked}, {"bad_payload", f.bad_payload}, {"bad_state", f.bad_state}, {"bad_value", f.bad_value},
        {"busy", f.busy}, {"unknown_kind", f.unknown_kind}, {"rx_messages", f.rx_messages},
        {"rx_rejected", f.rx_rejected}, {"rx_overrun", f.rx_overrun}, {"rx_cobs", f.rx_cobs},
        {"rx_truncated", f.rx_truncated}, {"rx_bad_crc", f.rx_bad_crc}, {"rx_wrong_version", f.rx_wrong_version},
        {"rx_wrong_length", f.rx_wrong_length}, {"rx_unknown_type", f.rx_unknown_type},
        {"rx_bad_payload", f.rx_bad_payload}, {"seq_gaps", f.seq_gaps}, {"seq_lost", f.seq_lost},
        {"seq_duplicates", f.seq_duplicates}, {"seq_stale", f.seq_stale}, {"samples", f.samples},
        {"samples_lost", f.samples_lost}, {"samples_stale", f.samples_stale}};
    bool first = true;
    for (const auto& [name, value] : fields) {
        s += std::string(first ? "" : ", ") + "\"" + name + "\": " + std::to_string(value);
        first = false;
    }
    s += "}\n}\n";
    sil::write_file_atomic((dir / "link.json").string(), s);
}

}  // namespace

void report_run(const scenario::Scenario& sc, const runner::RunResult& r, const std::string& out) {
    const fs::path dir(out);
    const sil::RunMetrics m = sil::compute_metrics(r.log, r.info);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw InputError("cannot create " + dir.string() + ": " + ec.message());
    r.log.write_csv((dir / "log.csv").string());
    m.write_metrics_json((dir / "metrics.json").string());
    write_link_counts(r, dir);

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
