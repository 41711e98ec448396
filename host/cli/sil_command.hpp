// `tauq sil SCENARIO.yaml [-o DIR] [--scalar fixed|double|float]`: one SIL
// run (host/runner/sil_runner.hpp). Writes DIR/log.csv and DIR/metrics.json
// (default DIR: out/<scenario name>), prints a one-line summary and every
// failing `expect:` bound; exit 0 when all bounds pass, 1 when one fails,
// 2 on bad input or a run the firmware refused.
#pragma once

namespace CLI {
class App;
}

namespace tauq::cli {

void add_sil_command(CLI::App& app);

}  // namespace tauq::cli
