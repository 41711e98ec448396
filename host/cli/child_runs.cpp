// Parallel child processes with timeouts: see child_runs.hpp.
#include "host/cli/child_runs.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace tauq::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct Running {
    size_t job;
    pid_t pid;
    Clock::time_point start;
    bool killed = false;
};

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Spawns job j; on failure fills r.error.
pid_t spawn(const ChildJob& job, ChildResult& r) {
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, job.output_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
    posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
    std::vector<char*> argv;
    for (const std::string& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    if (rc != 0) {
        r.error = "cannot run " + job.argv[0] + ": " + std::strerror(rc);
        return -1;
    }
    r.started = true;
    return pid;
}

}  // namespace

void run_children(const std::vector<ChildJob>& jobs, int parallel, double timeout_s,
                  const std::function<void(size_t, const ChildResult&)>& on_done,
                  const volatile std::sig_atomic_t* cancel) {
    std::vector<Running> running;
    size_t next = 0;
    while (next < jobs.size() || !running.empty()) {
        if (cancel != nullptr && *cancel != 0) {
            for (const Running& c : running) kill(c.pid, SIGKILL);
            for (const Running& c : running) waitpid(c.pid, nullptr, 0);
            return;
        }
        while (next < jobs.size() && running.size() < static_cast<size_t>(parallel)) {
            ChildResult r;
            const Clock::time_point start = Clock::now();
            const pid_t pid = spawn(jobs[next], r);
            if (pid < 0) {
                on_done(next++, r);
                continue;
            }
            running.push_back({next++, pid, start});
        }
        bool reaped = false;
        for (size_t k = 0; k < running.size();) {
            Running& c = running[k];
            int status = 0;
            const pid_t got = waitpid(c.pid, &status, WNOHANG);
            if (got == 0) {
                if (!c.killed && seconds_since(c.start) > timeout_s) {
                    kill(c.pid, SIGKILL);  // reaped on a later pass
                    c.killed = true;
                }
                ++k;
                continue;
            }
            ChildResult r;
            r.started = true;
            r.timed_out = c.killed;
            r.wall_s = seconds_since(c.start);
            if (got > 0 && WIFEXITED(status)) r.exit_status = WEXITSTATUS(status);
            if (got > 0 && WIFSIGNALED(status)) r.signal = WTERMSIG(status);
            if (got < 0) r.error = std::string("waitpid: ") + std::strerror(errno);
            const size_t job = c.job;
            running.erase(running.begin() + static_cast<long>(k));
            on_done(job, r);
            reaped = true;
        }
        // Polling keeps this simple (no SIGCHLD handler); 5 ms is nothing next to a run.
        if (!reaped && !running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

std::string self_executable() {
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) throw std::runtime_error("cannot find the tauq executable (/proc/self/exe): " + ec.message());
    return self.string();
}

}  // namespace tauq::cli
