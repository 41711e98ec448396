// `tauq sweep report DIR [-o OUT]` (docs/sweeps.md "Report"): from
// DIR/manifest.json and DIR/results/*/ it writes OUT (default DIR/report)
// all at once: summary.json (pass rate with its 95 % Wilson interval,
// overall and per grid point; each metric's median and worst; the worst
// runs and their run files), table.csv (one row per finished run: index,
// verdict, group, parameter values, metrics), figures/<metric>.png (the
// metric against each parameter, matplotlib scatter via
// host/plot/sweep_plot.py) and index.html.
#pragma once

namespace CLI {
class App;
}

namespace tauq::cli {

void add_sweep_report_command(CLI::App& sweep);

}  // namespace tauq::cli
