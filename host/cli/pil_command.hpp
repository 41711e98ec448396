// `tauq pil SCENARIO.yaml [--board B] [-o DIR] [--qemu PATH] [--image ELF] [--duration S]`:
// one processor-in-the-loop run (host/runner/pil_runner.hpp): the robot's
// Cortex-M3 control image in QEMU against the ODE plant. Writes the same
// DIR/log.csv and DIR/metrics.json as `tauq sil` (default DIR:
// out/pil/<scenario name>); exit 0 when every expect: bound passes, 1 when
// one fails, 2 on bad input or a failed run (protocol error, timeout).
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace tauq::cli {

void add_pil_command(CLI::App& app);

// The robot's control image on a board: build/target/<board>/<robot>/tauq-fw.elf
// next to this tauq (build/host/bin/tauq), or under $TAUQ_TARGET_DIR/<board>.
std::string default_image(const std::string& board, const std::string& robot);
// SIGINT, SIGTERM and SIGHUP kill every QEMU this process started, then end it.
void reap_qemu_on_signals();
// "\r  NN %" on stderr: a long run's progress.
void show_progress(double fraction);

}  // namespace tauq::cli
