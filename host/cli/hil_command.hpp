// `tauq hil SCENARIO (--port DEVICE | --qemu-board BOARD) [--baud B] [-o DIR]`:
// one hardware-in-the-loop run (host/runner/hil_runner.hpp, docs/hil.md): the
// free-running control image on a board over a serial device, or in QEMU
// started without -icount with its UART on a pty, against the ODE plant in
// wall-clock real time. Writes DIR/log.csv, DIR/metrics.json and DIR/link.json
// as `tauq sil` does, and DIR/timing.json (default DIR: out/hil/<scenario
// name>). Exit 0 when every expect: bound passes, 1 when one fails or the
// firmware fell silent, 2 on bad input (a link budget that does not fit) or a
// failed run.
#pragma once

namespace CLI {
class App;
}

namespace tauq::cli {

void add_hil_command(CLI::App& app);

}  // namespace tauq::cli
