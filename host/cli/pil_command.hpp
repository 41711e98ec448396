// `tauq pil SCENARIO.yaml [--board B] [-o DIR] [--qemu PATH] [--image ELF] [--duration S]`:
// one processor-in-the-loop run (host/runner/pil_runner.hpp): the robot's
// Cortex-M3 control image in QEMU against the ODE plant. Writes the same
// DIR/log.csv and DIR/metrics.json as `tauq sil` (default DIR:
// out/pil/<scenario name>); exit 0 when every expect: bound passes, 1 when
// one fails, 2 on bad input or a failed run (protocol error, timeout).
#pragma once

namespace CLI {
class App;
}

namespace tauq::cli {

void add_pil_command(CLI::App& app);

}  // namespace tauq::cli
