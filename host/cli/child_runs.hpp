// Runs commands as child processes (posix_spawn), at most N at a time, each
// with its stdout and stderr in a file and a wall-clock timeout after which
// it is killed (SIGKILL, by its pid). Used by `tauq suite` and
// `tauq sweep run --local`.
#pragma once

#include <csignal>
#include <functional>
#include <string>
#include <vector>

namespace tauq::cli {

struct ChildJob {
    std::vector<std::string> argv;  // argv[0] is the program (a path; not looked up in PATH)
    std::string output_path;        // stdout and stderr go here (truncated)
};

struct ChildResult {
    bool started = false;    // false: posix_spawn failed (error says why)
    bool timed_out = false;  // killed after the timeout
    int exit_status = -1;    // the exit status when it exited, else -1
    int signal = 0;          // the signal that ended it, else 0
    double wall_s = 0;       // from spawn to reaped
    std::string error;       // why it did not start
};

// Runs every job, `parallel` (>= 1) at a time, in order; calls on_done(i, r)
// in this thread as job i finishes. Returns when all have been reaped.
// When *cancel becomes non-zero (a signal handler's flag), starts no more
// jobs, kills the running ones (SIGKILL, by pid), reaps them (on_done not
// called for them) and returns.
void run_children(const std::vector<ChildJob>& jobs, int parallel, double timeout_s,
                  const std::function<void(size_t, const ChildResult&)>& on_done,
                  const volatile std::sig_atomic_t* cancel = nullptr);

// This executable (/proc/self/exe), to run its own subcommands as children.
std::string self_executable();

}  // namespace tauq::cli
