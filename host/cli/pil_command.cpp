// `tauq pil`: see pil_command.hpp.
#include "host/cli/pil_command.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <utility>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <unistd.h>

#include "host/cli/input_error.hpp"
#include "host/cli/model_command.hpp"
#include "host/cli/run_report.hpp"
#include "host/cli/substeps_option.hpp"
#include "host/runner/pil_runner.hpp"
#include "host/runner/qemu_process.hpp"
#include "host/runner/target_board.hpp"
#include "host/scenario/scenario_loader.hpp"
#include "host/sil/run_log.hpp"

namespace tauq::cli {
namespace {

namespace fs = std::filesystem;

struct PilCliOptions {
    std::string file;
    std::string out;
    std::string qemu = "qemu-system-arm";
    std::string image;  // empty: the built image of the scenario's robot
    int icount_shift = 0;
    double duration_s = 0;  // 0: the scenario's
    SubstepsOption substeps;
    double timeout_s = 5;
    bool gdb = false;
    std::string board = "mps2-an385";
    std::string machine;  // empty: the board's
    bool tick_cost = false;
};

// DIR/target_cost.json of a bench image's run: instructions per tick in RUN.
void write_tick_cost(const runner::RunResult& r, int shift, uint32_t timer_hz, const fs::path& dir) {
    std::vector<uint32_t> c = r.tick_counts;
    if (c.empty()) throw std::runtime_error("--tick-cost: no tick in RUN was measured");
    std::sort(c.begin(), c.end());
    double sum = 0;
    for (uint32_t v : c) sum += v;
    // The board timer counts timer_hz; under -icount shift=S one instruction is 2^S ns.
    const double per_count = 1e9 / static_cast<double>(timer_hz) / static_cast<double>(1 << shift);
    char text[512];
    std::snprintf(text, sizeof text,
                  "{\"icount_shift\": %d, \"instructions_per_count\": %g, \"ticks\": %zu, "
                  "\"instructions_mean\": %.0f, \"instructions_median\": %.0f, \"instructions_max\": %.0f, "
                  "\"saturated\": %s, \"stack_bytes\": %u}\n",
                  shift, per_count, c.size(), sum / static_cast<double>(c.size()) * per_count,
                  c[c.size() / 2] * per_count, c.back() * per_count, c.back() >= 0xFFFFu ? "true" : "false",
                  r.stack_bytes);
    sil::write_file_atomic((dir / "target_cost.json").string(), text);
}

}  // namespace

// build/target/<board>/<robot>/tauq-fw.elf next to this binary (build/host/bin/tauq),
// or under $TAUQ_TARGET_DIR/<board>.
std::string default_image(const std::string& board, const std::string& robot) {
    fs::path dir;
    if (const char* env = std::getenv("TAUQ_TARGET_DIR"); env != nullptr && *env != '\0') {
        dir = fs::path(env) / board;
    } else {
        std::error_code ec;
        const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
        dir = ec ? fs::path("build/target") / board : exe.parent_path() / ".." / ".." / "target" / board;
    }
    return (dir / robot / "tauq-fw.elf").lexically_normal().string();
}

namespace {

void on_signal(int sig) {
    runner::QemuProcess::kill_all_from_signal();
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

}  // namespace

void show_progress(double fraction) {
    std::fprintf(stderr, "\r  %3.0f %%", fraction * 100);
    std::fflush(stderr);
}

void reap_qemu_on_signals() {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) std::signal(sig, on_signal);
}

namespace {


void run(const PilCliOptions& o) {
    scenario::LoadOptions options;
    options.robots_dir = robots_dir();
    scenario::Scenario sc = scenario::load_scenario(o.file, options);
    const std::string substeps_note = apply_substeps(o.substeps, &sc);
    const runner::TargetBoard* board = runner::find_target_board(o.board);
    if (board == nullptr)
        throw InputError("--board: no board " + o.board + " (boards: " + runner::target_board_names() + ")");
    runner::PilOptions po;
    po.qemu = o.qemu;
    po.image = o.image.empty() ? default_image(board->name, sc.robot) : o.image;
    po.icount_shift = o.icount_shift;
    po.reply_timeout_s = o.timeout_s;
    po.gdb = o.gdb;
    po.machine = o.machine.empty() ? board->machine : o.machine;
    po.wait_ready_byte = board->announces_ready;
    po.tick_cost = o.tick_cost;
    if (o.gdb && o.timeout_s == 5) po.reply_timeout_s = 3600;  // a person at the debugger
    if (o.duration_s < 0) throw InputError("--duration: must be positive (s)");
    if (o.duration_s > 0) po.duration_s = o.duration_s;
    if (o.timeout_s <= 0) throw InputError("--timeout: must be positive (s)");
    if (o.icount_shift < 0 || o.icount_shift > 10) throw InputError("--icount-shift: 0..10");
    std::error_code ec;
    if (!fs::is_regular_file(po.image, ec))
        throw InputError("no control image " + po.image + " for robot " + sc.robot + " on " + board->name +
                         " (build it with `make firmware`, or give --image ELF)");
    const fs::path dir = o.out.empty() ? fs::path("out") / "pil" / sc.name : fs::path(o.out);
    reap_qemu_on_signals();
    if (o.gdb)
        std::fprintf(stderr, "QEMU starts halted; attach with:\n  gdb-multiarch %s -ex 'target remote localhost:1234'\n",
                     po.image.c_str());
    const bool tty = !o.gdb && isatty(STDERR_FILENO) != 0 && sc.ticks >= 2000;
    runner::RunResult r = runner::run_pil(sc, po, tty ? show_progress : nullptr);
    if (!substeps_note.empty()) r.notes.push_back(substeps_note);
    if (tty) std::fprintf(stderr, "\r        \r");
    std::error_code mk;
    fs::create_directories(dir, mk);
    if (o.tick_cost) write_tick_cost(r, o.icount_shift, board->tick_timer_hz, dir);
    // The expect: bounds are about the whole run: a shortened one is not judged by them.
    scenario::Scenario judged = sc;
    if (po.duration_s && *po.duration_s * sc.rate_hz < static_cast<double>(sc.ticks)) {
        judged.expect.clear();
        std::printf("  --duration %g s: the scenario's expect: bounds are not evaluated\n", *po.duration_s);
    }
    report_run(judged, r, dir.string());
}

}  // namespace

void add_pil_command(CLI::App& app) {
    auto o = std::make_shared<PilCliOptions>();
    CLI::App* cmd = app.add_subcommand(
        "pil",
        "run one scenario processor-in-the-loop: the robot's Cortex-M3 control image in QEMU (--board: mps2-an385 "
        "or netduino2) against the ODE plant, in lockstep over the board's first UART; DIR/log.csv, DIR/metrics.json "
        "as `tauq sil` writes them");
    cmd->add_option("scenario", o->file, "scenario file (YAML, docs/scenario-format.md; SI units, radians)")->required();
    cmd->add_option("-o,--out", o->out, "output directory (default: out/pil/<scenario name>)");
    cmd->add_option("--qemu", o->qemu, "QEMU system emulator (default: qemu-system-arm on PATH)");
    cmd->add_option("--image", o->image,
                    "control image ELF (default: build/target/<board>/<robot>/tauq-fw.elf next to this tauq, "
                    "or $TAUQ_TARGET_DIR/<board>/<robot>/tauq-fw.elf)");
    add_substeps_option(cmd, &o->substeps);
    cmd->add_option("--duration", o->duration_s, "run only the first S seconds of the scenario (default: all; a shorter run skips its expect: bounds)");
    cmd->add_option("--timeout", o->timeout_s, "seconds (host wall clock) to wait for each reply (default: 5)");
    cmd->add_option("--icount-shift", o->icount_shift, "QEMU -icount shift=S: one instruction = 2^S ns (default 0)");
    cmd->add_flag("--gdb", o->gdb,
                  "start QEMU halted with a gdb server on localhost:1234 (attach gdb-multiarch, then `continue`); "
                  "replies may take up to an hour unless --timeout says otherwise");
    cmd->add_option("--board", o->board,
                    "the board the image is built for: mps2-an385 (default; MPS2 FPGA, Cortex-M3) or netduino2 "
                    "(STM32F205, Cortex-M3); picks the default image, the QEMU machine and the tick timer's rate");
    cmd->add_option("--machine", o->machine, "QEMU machine (default: the board's; mps2-an386 for the M4F bench image)");
    cmd->add_flag("--tick-cost", o->tick_cost,
                  "the image is a bench build (make bench-target): write DIR/target_cost.json, instructions per "
                  "control tick in RUN counted with SysTick under -icount (instructions, not cycles)");
    cmd->footer(
        "The run fails (exit 2, with a dump of the last frames) on a CRC error, a sequence gap, a NACK or a reply "
        "missing for --timeout seconds; QEMU is always stopped. Only the fixed-point (Q16.16) build runs on the "
        "target: its tau_raw column equals tauq sil's on every tick (docs/pil.md).");
    cmd->callback([o] { run(*o); });
}

}  // namespace tauq::cli
