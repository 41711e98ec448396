// `tauq sweep`: see sweep_command.hpp.
#include "host/cli/sweep_command.hpp"

#include <CLI/CLI.hpp>

#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "host/cli/child_runs.hpp"
#include "host/cli/input_error.hpp"
#include "host/cli/model_command.hpp"
#include "host/cli/sweep_report.hpp"
#include "host/runner/sil_runner.hpp"
#include "host/scenario/expectations.hpp"
#include "host/scenario/scenario_loader.hpp"
#include "host/sil/json.hpp"
#include "host/sil/metrics.hpp"
#include "host/sil/run_log.hpp"
#include "host/sweep/plan.hpp"
#include "host/sweep/sweep_dir.hpp"

extern char** environ;

namespace tauq::cli {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kIncomplete = 1;  // an engine ended with runs unfinished

sweep::SweepDir open_dir(const std::string& dir) {
    try {
        return sweep::open_sweep_dir(dir);
    } catch (const std::runtime_error& e) {
        throw InputError(e.what());
    }
}

scenario::LoadOptions load_options() {
    scenario::LoadOptions o;
    o.robots_dir = robots_dir();
    return o;
}

// ---------------------------------------------------------------------------
// plan

struct PlanOptions {
    std::string file, out;
};

void plan(const PlanOptions& o) {
    sweep::Sweep s;
    sweep::Plan p;
    try {
        s = sweep::load_sweep(o.file);
        p = sweep::make_plan(s, load_options(), (fs::path(o.out) / "runs").string());
    } catch (const scenario::ScenarioError& e) {
        throw InputError(e.what());
    }
    bool written = false;
    try {
        written = sweep::write_plan(p, o.out);
    } catch (const std::runtime_error& e) {
        throw InputError(e.what());
    }
    std::cout << "sweep " << s.name << ": " << p.runs.size() << " runs (" << s.grid_points() << " grid points x "
              << s.samples << " samples, seed " << s.seed << "), " << p.columns.size() << " values each; " << o.out
              << (written ? "" : " (already planned, unchanged)") << '\n';
}

// ---------------------------------------------------------------------------
// run one

struct RunOptions {
    std::string dir;
    long index = -1;  // -1: from the environment
    bool local = false;
    int jobs = -1;
    double timeout_s = 0;  // 0: the sweep's
};

// I from --index, else $SLURM_ARRAY_TASK_ID, else GNU Parallel's {#} ($PARALLEL_SEQ, 1-based).
long index_of(const RunOptions& o, const sweep::SweepDir& d) {
    long i = o.index;
    std::string from = "--index";
    const auto env_number = [](const char* name, long& out) {
        const char* v = std::getenv(name);
        if (v == nullptr || *v == '\0') return false;
        char* end = nullptr;
        out = std::strtol(v, &end, 10);
        if (*end != '\0') throw InputError(std::string("$") + name + ": '" + v + "' is not a whole number");
        return true;
    };
    if (i < 0) {
        long seq = 0;
        if (env_number("SLURM_ARRAY_TASK_ID", i)) {
            from = "$SLURM_ARRAY_TASK_ID";
        } else if (env_number("PARALLEL_SEQ", seq)) {
            i = seq - 1;
            from = "$PARALLEL_SEQ - 1";
        } else {
            throw InputError("no run index: give --index I, or run under a Slurm array ($SLURM_ARRAY_TASK_ID) or GNU "
                             "Parallel ($PARALLEL_SEQ), or use --local");
        }
    }
    if (i < 0 || i >= d.runs)
        throw InputError(from + ": run " + std::to_string(i) + " is not in the sweep (0.." + std::to_string(d.runs - 1) + ")");
    return i;
}

std::string verdict_of(const std::string& result_dir) {
    std::ifstream in(fs::path(result_dir) / "result.json");
    std::ostringstream t;
    t << in.rdbuf();
    try {
        const sil::JsonValue v = sil::parse_json(t.str(), result_dir);
        if (const sil::JsonValue* x = v.find("verdict")) return x->string;
    } catch (const std::exception&) {
    }
    return "?";
}

long max_rss_kb() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return u.ru_maxrss;  // KiB on Linux
}

void run_one(const sweep::SweepDir& d, long i) {
    if (d.finished(i)) {
        std::cout << "run " << i << ": already finished (" << verdict_of(d.result_dir(i)) << "), not rerun\n";
        return;
    }
    const Clock::time_point t0 = Clock::now();
    scenario::Scenario sc;
    try {
        sc = scenario::load_scenario(d.run_file(i), load_options());
    } catch (const scenario::ScenarioError& e) {
        throw InputError(e.what());
    }
    const fs::path tmp = sweep::temporary_result_dir(d, i);
    std::error_code ec;
    fs::remove_all(tmp, ec);
    fs::create_directories(tmp, ec);
    if (ec) throw std::runtime_error("cannot create " + tmp.string() + ": " + ec.message());

    std::string verdict = "error", error;
    std::vector<std::string> failures;
    double sil_wall = 0;
    try {
        const runner::RunResult r = runner::run_sil(sc, sc.scalar);
        sil_wall = r.info.wall_time_s;
        const sil::RunMetrics m = sil::compute_metrics(r.log, r.info);
        m.write_metrics_json((tmp / "metrics.json").string());
        if (d.keep_logs) r.log.write_csv((tmp / "log.csv").string());
        const std::vector<scenario::CheckResult> checks = scenario::evaluate(sc.expect, sil::to_expectation_metrics(m));
        for (const scenario::CheckResult& c : checks)
            if (!c.pass) failures.push_back(c.line);
        verdict = failures.empty() ? "pass" : "fail";
    } catch (const std::exception& e) {  // diverged plant, NACKed configuration, ...: the run's outcome
        error = e.what();
    }
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    std::string j = "{\n  \"index\": " + std::to_string(i) + ",\n  \"run_file\": " +
                    sil::json_quote(fs::absolute(d.run_file(i)).lexically_normal().string()) + ",\n  \"verdict\": " +
                    sil::json_quote(verdict) + ",\n  \"failures\": [";
    for (size_t k = 0; k < failures.size(); ++k) j += (k ? ", " : "") + sil::json_quote(failures[k]);
    j += "],\n  \"error\": " + sil::json_quote(error) + ",\n  \"sil_wall_s\": " + sil::json_number(sil_wall) +
         ",\n  \"run_wall_s\": " + sil::json_number(wall) + ",\n  \"max_rss_kb\": " + std::to_string(max_rss_kb()) +
         ",\n  \"pid\": " + std::to_string(getpid()) + "\n}\n";
    sil::write_file_atomic((tmp / "result.json").string(), j);
    fs::rename(tmp, d.result_dir(i), ec);
    if (ec) {  // another process finished it first (rename onto a non-empty directory fails)
        fs::remove_all(tmp, ec);
        if (d.finished(i)) {
            std::cout << "run " << i << ": finished meanwhile by another process (" << verdict_of(d.result_dir(i))
                      << "); this one discarded\n";
            return;
        }
        throw std::runtime_error("cannot move the results of run " + std::to_string(i) + " into " + d.result_dir(i));
    }
    std::cout << "run " << i << ": " << verdict << (error.empty() ? "" : " (" + error + ")") << ", " << sil::json_number(wall)
              << " s -> " << d.result_dir(i) << '\n';
    for (const std::string& f : failures) std::cout << "  " << f << '\n';
}

// ---------------------------------------------------------------------------
// run --local: the suite's pool of child processes

volatile std::sig_atomic_t g_stop = 0;
void on_stop_signal(int) { g_stop = 1; }

struct Counts {
    long pass = 0, fail = 0, error = 0, unfinished = 0;
};

Counts count(const sweep::SweepDir& d) {
    Counts c;
    for (long i = 0; i < d.runs; ++i) {
        if (!d.finished(i)) {
            ++c.unfinished;
            continue;
        }
        const std::string v = verdict_of(d.result_dir(i));
        (v == "pass" ? c.pass : v == "fail" ? c.fail : c.error)++;
    }
    return c;
}

std::string counts_line(const sweep::SweepDir& d, const Counts& c) {
    return d.name + ": " + std::to_string(d.runs) + " runs: " + std::to_string(c.pass) + " pass, " +
           std::to_string(c.fail) + " fail, " + std::to_string(c.error) + " error, " + std::to_string(c.unfinished) +
           " unfinished";
}

void run_local(const RunOptions& o, const sweep::SweepDir& d) {
    if (o.jobs != -1 && o.jobs < 1) throw InputError("-j: expected at least 1 parallel run, got " + std::to_string(o.jobs));
    const unsigned cores = std::thread::hardware_concurrency();
    const int parallel = o.jobs != -1 ? o.jobs : static_cast<int>(cores > 0 ? cores : 1);
    const double timeout = o.timeout_s > 0 ? o.timeout_s : d.timeout_s;
    const int stale = sweep::remove_stale_temporaries(d);
    const std::vector<long> todo = d.unfinished();
    std::cerr << d.name << ": " << d.runs << " runs, " << d.runs - static_cast<long>(todo.size()) << " finished before"
              << (stale ? ", " + std::to_string(stale) + " interrupted ones cleared" : "") << "; running "
              << todo.size() << ", " << parallel << " at a time\n";
    std::vector<ChildJob> jobs;
    const std::string self = self_executable();
    for (long i : todo) {
        ChildJob j;
        j.argv = {self, "sweep", "run", d.dir, "--index", std::to_string(i)};
        j.output_path = d.log_file(i);
        jobs.push_back(j);
    }
    struct sigaction sa{};
    sa.sa_handler = on_stop_signal;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    // Each child's wall time, spawn to reap: the single-run times the engine's overhead is measured against.
    std::ofstream times(fs::path(d.dir) / "logs" / ("engine-" + std::to_string(getpid()) + ".tsv"));
    times << "index\twall_s\texit\tsignal\n";
    const bool terminal = isatty(STDERR_FILENO) != 0;
    size_t done = 0;
    long failed_tasks = 0;
    run_children(
        jobs, parallel, timeout,
        [&](size_t k, const ChildResult& r) {
            const long i = todo[k];
            times << i << '\t' << r.wall_s << '\t' << r.exit_status << '\t' << r.signal << '\n';
            const bool ok = r.started && r.exit_status == 0 && d.finished(i);
            if (!ok) ++failed_tasks;
            char line[256];
            std::snprintf(line, sizeof line, "[%zu/%zu] run %ld %s %.2f s", ++done, jobs.size(), i,
                          ok ? verdict_of(d.result_dir(i)).c_str()
                             : (r.timed_out ? "TIMEOUT" : "TASK FAILED (see " + d.log_file(i) + ")").c_str(),
                          r.wall_s);
            if (terminal) {
                std::cerr << "\r\033[K" << line << (done == jobs.size() ? "\n" : "") << std::flush;
            } else {
                std::cerr << line << '\n';
            }
        },
        &g_stop);
    times.close();
    std::cerr << d.name << ": engine peak RSS " << max_rss_kb() << " KiB\n";  // its own, not its runs'
    const Counts c = count(d);
    if (g_stop) std::cerr << (terminal ? "\n" : "") << d.name << ": interrupted; the finished runs are kept, run again to resume\n";
    std::cout << counts_line(d, c) << '\n';
    if (c.unfinished > 0 || failed_tasks > 0) {
        std::cout.flush();
        throw CLI::RuntimeError(kIncomplete);
    }
}

void run(const RunOptions& o) {
    const sweep::SweepDir d = open_dir(o.dir);
    if (o.local) {
        if (o.index >= 0) throw InputError("--local runs every unfinished run; give --index or --local, not both");
        run_local(o, d);
        return;
    }
    if (o.jobs != -1) throw InputError("-j goes with --local");
    run_one(d, index_of(o, d));
}

// ---------------------------------------------------------------------------
// parallel: GNU Parallel

struct ParallelOptions {
    std::string dir;
    int jobs = -1;
    std::string program = "parallel";
    std::vector<std::string> extra;
};

// Runs argv (looked up in PATH) with this process's stdio; returns its exit status.
int spawn_and_wait(const std::vector<std::string>& argv) {
    std::vector<char*> a;
    for (const std::string& s : argv) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    pid_t pid = -1;
    const int rc = posix_spawnp(&pid, a[0], nullptr, nullptr, a.data(), environ);
    if (rc != 0) throw InputError("cannot run " + argv[0] + ": " + std::strerror(rc));
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

void run_parallel(const ParallelOptions& o) {
    const sweep::SweepDir d = open_dir(o.dir);
    sweep::remove_stale_temporaries(d);
    const std::string dir = fs::absolute(d.dir).lexically_normal().string();
    std::vector<std::string> argv = {o.program, "--joblog", dir + "/parallel.joblog", "--resume-failed",
                                     "--halt", "now,fail=1", "--arg-file", dir + "/indices.txt"};
    if (o.jobs != -1) {
        if (o.jobs < 1) throw InputError("-j: expected at least 1 parallel run");
        argv.insert(argv.end(), {"-j", std::to_string(o.jobs)});
    }
    argv.insert(argv.end(), o.extra.begin(), o.extra.end());
    // One task per index; its output is kept per task as with the local engine.
    for (const std::string& a : {self_executable(), std::string("sweep"), std::string("run"), dir, std::string("--index"),
                                 std::string("{}")})
        argv.push_back(a);
    std::cerr << d.name << ": " << d.runs << " runs, " << d.runs - static_cast<long>(d.unfinished().size())
              << " finished before; GNU Parallel, joblog " << dir << "/parallel.joblog\n";
    std::cerr.flush();
    const int status = spawn_and_wait(argv);
    const Counts c = count(d);
    std::cout << counts_line(d, c) << '\n';
    if (status != 0 || c.unfinished > 0) {
        std::cout.flush();
        std::cerr << o.program << " exit status " << status << "\n";
        throw CLI::RuntimeError(status != 0 ? status : kIncomplete);
    }
}

// ---------------------------------------------------------------------------
// slurm: a job-array script

struct SlurmOptions {
    std::string dir;
    int max_running = 0;  // %K; 0: no limit
    std::string partition;
    int time_min = 0;  // 0: from the sweep's timeout
    std::string script;
    bool submit = false;
};

// "0-9,12,15-20": the indices as Slurm array ranges.
std::string array_ranges(const std::vector<long>& v) {
    std::string out;
    for (size_t k = 0; k < v.size();) {
        size_t e = k;
        while (e + 1 < v.size() && v[e + 1] == v[e] + 1) ++e;
        out += (out.empty() ? "" : ",") + std::to_string(v[k]) + (e > k ? "-" + std::to_string(v[e]) : "");
        k = e + 1;
    }
    return out;
}

void slurm(const SlurmOptions& o) {
    const sweep::SweepDir d = open_dir(o.dir);
    if (o.max_running < 0) throw InputError("--max-running: expected a number >= 1 (0: no limit)");
    if (o.time_min < 0) throw InputError("--time: expected minutes >= 1");
    const std::vector<long> todo = d.unfinished();
    if (todo.empty()) throw InputError(d.dir + ": every run is finished; nothing to submit");
    const std::string dir = fs::absolute(d.dir).lexically_normal().string();
    const std::string script = o.script.empty() ? dir + "/sweep.sbatch" : o.script;
    const int minutes = o.time_min > 0 ? o.time_min : static_cast<int>(std::ceil(d.timeout_s / 60.0));
    std::string array = todo.size() == static_cast<size_t>(d.runs) ? "0-" + std::to_string(d.runs - 1) : array_ranges(todo);
    if (o.max_running > 0) array += "%" + std::to_string(o.max_running);
    std::string s = "#!/bin/bash\n";
    s += "# tauq sweep " + d.name + ": " + std::to_string(todo.size()) + " of " + std::to_string(d.runs) +
         " runs as a Slurm job array, one run per task (written by `tauq sweep slurm`).\n";
    s += "# Submit: sbatch " + script + "   Then: tauq sweep report " + dir + "\n";
    s += "#SBATCH --job-name=tauq-" + d.name + "\n";
    s += "#SBATCH --array=" + array + "\n";
    s += "#SBATCH --output=" + dir + "/slurm/%A_%a.out\n";
    s += "#SBATCH --ntasks=1\n#SBATCH --cpus-per-task=1\n";
    s += "#SBATCH --time=" + std::to_string(minutes) + "\n";
    if (!o.partition.empty()) s += "#SBATCH --partition=" + o.partition + "\n";
    s += "# The task's index is $SLURM_ARRAY_TASK_ID; a finished index exits at once.\n";
    s += "exec " + self_executable() + " sweep run " + dir + "\n";
    std::error_code ec;
    fs::create_directories(fs::path(dir) / "slurm", ec);
    sil::write_file_atomic(script, s);
    fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add, ec);
    std::cout << script << ": --array=" << array << " (" << todo.size() << " tasks)\n";
    if (!o.submit) {
        std::cout << "submit with: sbatch " << script << '\n';
        return;
    }
    std::cout.flush();
    const int status = spawn_and_wait({"sbatch", script});
    if (status != 0) throw std::runtime_error("sbatch " + script + " failed (exit status " + std::to_string(status) + ")");
}

}  // namespace

void add_sweep_command(CLI::App& app) {
    CLI::App* sweep = app.add_subcommand("sweep", "robustness sweeps and Monte-Carlo runs over scenario fields (docs/sweeps.md)");
    sweep->require_subcommand(1);

    auto po = std::make_shared<PlanOptions>();
    CLI::App* p = sweep->add_subcommand("plan", "expand SWEEP.yaml into DIR/runs/<i>.yaml and DIR/manifest.json (deterministic)");
    p->add_option("sweep", po->file, "sweep file (YAML, docs/sweeps.md)")->required();
    p->add_option("-o,--out", po->out, "directory of the planned sweep (must not exist, or hold this same plan)")->required();
    p->callback([po] { plan(*po); });

    auto ro = std::make_shared<RunOptions>();
    CLI::App* r = sweep->add_subcommand(
        "run", "run one index into DIR/results/<i>/ (atomically; a finished index is not rerun), or every unfinished one "
               "with --local; exit 0 once results are written, whatever the verdict");
    r->add_option("dir", ro->dir, "planned sweep directory")->required();
    r->add_option("--index", ro->index, "run index 0..N-1 (default: $SLURM_ARRAY_TASK_ID, else $PARALLEL_SEQ - 1)");
    r->add_flag("--local", ro->local, "run every unfinished index on this machine (the suite's process pool)");
    r->add_option("-j,--jobs", ro->jobs, "with --local: runs at a time (default: the number of cores)");
    r->add_option("--timeout", ro->timeout_s, "with --local: seconds a run may take before it is killed (default: the sweep's)");
    r->callback([ro] { run(*ro); });

    auto pa = std::make_shared<ParallelOptions>();
    CLI::App* g = sweep->add_subcommand(
        "parallel", "run every unfinished index with GNU Parallel (--joblog DIR/parallel.joblog --resume-failed --halt "
                    "now,fail=1); options after -- go to parallel");
    g->add_option("dir", pa->dir, "planned sweep directory")->required();
    g->add_option("-j,--jobs", pa->jobs, "parallel's -j (default: parallel's, one per core)");
    g->add_option("--parallel", pa->program, "the GNU Parallel program")->default_val("parallel");
    g->add_option("extra", pa->extra, "extra options for parallel (after --)");
    g->callback([pa] { run_parallel(*pa); });

    auto so = std::make_shared<SlurmOptions>();
    CLI::App* s = sweep->add_subcommand("slurm", "write DIR/sweep.sbatch: a Slurm job array, one unfinished index per task");
    s->add_option("dir", so->dir, "planned sweep directory")->required();
    s->add_option("--max-running", so->max_running, "at most K tasks at once (sbatch --array=...%K)");
    s->add_option("--partition", so->partition, "Slurm partition");
    s->add_option("--time", so->time_min, "minutes per task (default: the sweep's timeout_s)");
    s->add_option("--script", so->script, "where to write the script (default: DIR/sweep.sbatch)");
    s->add_flag("--submit", so->submit, "also submit it with sbatch");
    s->callback([so] { slurm(*so); });

    add_sweep_report_command(*sweep);
}

}  // namespace tauq::cli
