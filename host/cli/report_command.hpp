// `tauq report OUT [--comparisons FILE] [--python PY]`: after `tauq suite DIR
// -o OUT`, every scenario's figures (OUT/<name>/figures/*.png) and replay
// (OUT/<name>/replay.html), the comparison figures of the groups in
// host/report/comparisons.txt (OUT/compare/<group>/), and OUT/report.html
// tying them to the suite's table. `make run` ends with it. docs/plots.md.
#pragma once

namespace CLI {
class App;
}

namespace tauq::cli {

void add_report_command(CLI::App& app);

}  // namespace tauq::cli
