// `tauq replay DIR [-o FILE.html] [--rate HZ] [--robot R]`: one
// self-contained HTML page that animates the arm of a SIL run (link frames
// by FK of the logged q with the firmware's model code), with play/pause,
// a time slider, speed control, the measured and desired EE paths and a
// readout of time, EE error, error norm and state (host/report/replay_page).
// docs/plots.md.
#pragma once

namespace CLI {
class App;
}

namespace tauq::cli {

void add_replay_command(CLI::App& app);

}  // namespace tauq::cli
