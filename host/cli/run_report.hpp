// What `tauq sil` and `tauq pil` do with a finished run: DIR/log.csv,
// DIR/metrics.json and DIR/link.json (each written whole or not at all), the one-line summary
// and every failing `expect:` bound on stdout. Throws CLI::RuntimeError(1)
// when a bound fails.
#pragma once

#include <string>

#include "host/runner/session.hpp"
#include "host/scenario/scenario.hpp"

namespace tauq::cli {

void report_run(const scenario::Scenario& sc, const runner::RunResult& r, const std::string& dir);

}  // namespace tauq::cli
