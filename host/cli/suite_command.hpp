// `tauq suite DIR -o OUT [-j N] [--scalar fixed|double|float] [--timeout S]`:
// validates every DIR/*.yaml (sorted) with the scenario loader (any invalid
// file: its errors on stderr, exit 2, nothing run), then runs
// `tauq sil FILE -o OUT/<stem> [--scalar S]` for each as a child process,
// at most N at a time (default: the number of cores), killing a run after
// the timeout (default 600 s; counted as an error). Progress on stderr (one
// updating line on a terminal, else one line per finished run). Reads each
// OUT/<stem>/metrics.json, evaluates the scenario's expect: bounds on it and
// writes OUT/summary.md and OUT/summary.json (atomically). Exit status 0 when
// every run passed, 1 when an expectation failed or a run errored, 2 on bad
// input.
//
// Test hook: $TAUQ_SIL_COMMAND, when set and not empty, is the program run
// instead of `<this tauq> sil` (one executable path, given the same
// arguments FILE -o DIR [--scalar S]); tests/cli/fake_tauq_sil.sh is one.
#pragma once

namespace CLI {
class App;
}

namespace tauq::cli {

void add_suite_command(CLI::App& app);

}  // namespace tauq::cli
