// `tauq hil`: see hil_command.hpp.
#include "host/cli/hil_command.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <unistd.h>

#include "host/cli/input_error.hpp"
#include "host/cli/model_command.hpp"
#include "host/cli/pil_command.hpp"
#include "host/cli/run_report.hpp"
#include "host/runner/hil_runner.hpp"
#include "host/runner/hil_timing.hpp"
#include "host/runner/link_budget.hpp"
#include "host/scenario/scenario_loader.hpp"
#include "host/sil/run_log.hpp"

namespace tauq::cli {
namespace {

namespace fs = std::filesystem;

struct HilCliOptions {
    std::string file, out, port, board, qemu = "qemu-system-arm", image, cut_how = "close";
    uint32_t baud = 3'000'000;
    double duration_s = 0, timeout_s = 5, give_up_s = 2, cut_at_s = -1, cut_ms = 50;
    bool no_pace = false, no_fifo = false;
};

void run(const HilCliOptions& o) {
    scenario::LoadOptions options;
    options.robots_dir = robots_dir();
    scenario::Scenario sc = scenario::load_scenario(o.file, options);
    if (o.port.empty() == o.board.empty()) throw InputError("give one of --port DEVICE or --qemu-board BOARD");
    runner::HilOptions ho;
    ho.port = o.port;
    if (!o.board.empty()) {
        ho.board = runner::find_target_board(o.board);
        if (ho.board == nullptr)
            throw InputError("--qemu-board: '" + o.board + "' is not one of " + runner::target_board_names());
        // build/target/<board>/<robot>/tauq-fw.elf: the PIL image.
        ho.image = o.image.empty() ? default_image(ho.board->name, sc.robot) : o.image;
        std::error_code ec;
        if (!fs::is_regular_file(ho.image, ec))
            throw InputError("no control image " + ho.image + " for robot " + sc.robot +
                             " (build it with `make firmware`, or give --image ELF)");
    }
    const runner::LinkBudget budget = runner::link_budget(sc.dof, sc.rate_hz, o.baud);
    if (!budget.fits()) throw InputError("the link budget does not fit: " + budget.advice());
    if (o.duration_s < 0) throw InputError("--duration: must be positive (s)");
    if (o.duration_s > 0) ho.duration_s = o.duration_s;
    if (o.timeout_s <= 0) throw InputError("--timeout: must be positive (s)");
    if (o.give_up_s <= 0) throw InputError("--give-up: must be positive (s)");
    if (o.cut_how != "close" && o.cut_how != "sigstop") throw InputError("--cut-how: close or sigstop");
    if (o.cut_at_s >= 0 && (o.cut_ms <= 0 || o.cut_ms > 10000)) throw InputError("--cut-ms: in (0, 10000]");
    ho.qemu = o.qemu;
    ho.baud = o.baud;
    ho.pace = !o.no_pace;
    ho.reply_timeout_s = o.timeout_s;
    ho.give_up_s = o.give_up_s;
    ho.cut_at_s = o.cut_at_s;
    ho.cut_s = o.cut_ms / 1000;
    ho.cut_how = o.cut_how;
    ho.sched_fifo = !o.no_fifo;
    const fs::path dir = o.out.empty() ? fs::path("out") / "hil" / sc.name : fs::path(o.out);
    reap_qemu_on_signals();
    const bool tty = isatty(STDERR_FILENO) != 0 && sc.ticks >= 2000;
    runner::RunResult r = runner::run_hil(sc, ho, tty ? show_progress : nullptr);
    if (tty) std::fprintf(stderr, "\r        \r");
    std::error_code mk;
    fs::create_directories(dir, mk);
    sil::write_file_atomic((dir / "timing.json").string(), runner::timing_json(*r.timing, r.firmware));
    const runner::HilTiming& t = *r.timing;
    std::printf("  HIL %u Hz over %u baud: %llu SENSOR sent, %llu unanswered, %llu ACTUATOR late, %llu lost; "
                "firmware %u periods, %u missed, %u ticks late, %u without a new sample\n",
                sc.rate_hz, o.baud, static_cast<unsigned long long>(t.to_firmware.sent),
                static_cast<unsigned long long>(t.to_firmware.unanswered),
                static_cast<unsigned long long>(t.to_host.late), static_cast<unsigned long long>(t.to_host.lost),
                r.firmware.periods, r.firmware.periods_missed, r.firmware.ticks_late, r.firmware.samples_missing);
    scenario::Scenario judged = sc;
    if ((ho.duration_s && *ho.duration_s * sc.rate_hz < static_cast<double>(sc.ticks)) || t.gave_up) {
        judged.expect.clear();
        std::printf("  a shortened run: the scenario's expect: bounds are not evaluated\n");
    }
    report_run(judged, r, dir.string());
    if (t.gave_up) throw CLI::RuntimeError(1);
}

}  // namespace

void add_hil_command(CLI::App& app) {
    auto o = std::make_shared<HilCliOptions>();
    CLI::App* cmd = app.add_subcommand(
        "hil",
        "run one scenario hardware-in-the-loop: the free-running control image (its own timer) over a serial "
        "port, the ODE plant in wall-clock real time; DIR/log.csv, metrics.json, link.json as `tauq sil`, and "
        "DIR/timing.json (docs/hil.md)");
    cmd->add_option("scenario", o->file, "scenario file (YAML, docs/scenario-format.md; SI units, radians)")->required();
    cmd->add_option("--port", o->port, "serial device of a board running tauq-fw.elf (e.g. /dev/ttyACM0, a pty)");
    cmd->add_option("--qemu-board", o->board,
                    "start QEMU on this board without -icount, its UART on a pty (" + runner::target_board_names() +
                        "); QEMU is always stopped");
    cmd->add_option("--baud", o->baud, "serial rate, 8N1 (default 3000000); the host paces its writes to it");
    cmd->add_option("-o,--out", o->out, "output directory (default: out/hil/<scenario name>)");
    cmd->add_option("--qemu", o->qemu, "QEMU system emulator (default: qemu-system-arm on PATH)");
    cmd->add_option("--image", o->image,
                    "control image ELF for --qemu-board (default: build/target/<board>/<robot>/tauq-fw.elf)");
    cmd->add_option("--duration", o->duration_s,
                    "run only the first S seconds (default: all; a shorter run skips its expect: bounds)");
    cmd->add_option("--timeout", o->timeout_s, "seconds to wait for each command's reply (default 5)");
    cmd->add_option("--give-up", o->give_up_s,
                    "end the run when the firmware sends nothing for S seconds (default 2; exit 1)");
    cmd->add_option("--cut-at", o->cut_at_s, "cut the link S seconds into the run (a fault test)");
    cmd->add_option("--cut-ms", o->cut_ms, "how long the cut lasts, ms (default 50)");
    cmd->add_option("--cut-how", o->cut_how,
                    "close: the port closed and reopened; sigstop: QEMU stopped (SIGSTOP) and continued (default close)");
    cmd->add_flag("--no-pace", o->no_pace, "do not pace writes to the baud (a real UART whose hardware does)");
    cmd->add_flag("--no-fifo", o->no_fifo, "do not ask for SCHED_FIFO");
    cmd->footer(
        "A rate, joint count and baud whose frames do not fit one control period are refused (exit 2) with what "
        "would fit. The firmware latches comm_loss when SENSOR frames stop; the host plant runs on.");
    cmd->callback([o] { run(*o); });
}

}  // namespace tauq::cli
