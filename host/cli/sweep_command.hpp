// `tauq sweep plan|run|parallel|slurm|report` (docs/sweeps.md): robustness
// sweeps and Monte-Carlo campaigns over scenario fields, handed to the
// engines people run (this machine's pool, GNU Parallel, Slurm).
//   plan SWEEP.yaml -o DIR     DIR/runs/<i>.yaml, DIR/manifest.json (deterministic)
//   run DIR --index I          one run -> DIR/results/<i>/ (atomic; a finished index is not rerun);
//                              I from --index, $SLURM_ARRAY_TASK_ID or GNU Parallel's {#} ($PARALLEL_SEQ - 1)
//   run DIR --local [-j N]     every unfinished run, N at a time (the suite's pool)
//   parallel DIR [-j N] [-- OPTIONS]   GNU Parallel with --joblog, --resume-failed, --halt
//   slurm DIR [--max-running K] ...    DIR/sweep.sbatch, a job array (--array=...%K)
//   report DIR                 DIR/report/: summary.json, index.html, scatter figures
// Exit status 2 on bad input (nothing written).
#pragma once

namespace CLI {
class App;
}

namespace tauq::cli {

void add_sweep_command(CLI::App& app);

}  // namespace tauq::cli
