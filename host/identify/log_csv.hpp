// Reading identification logs (docs/identification.md, "Log format"): a CSV
// file with a header row naming the columns; identification reads
//   t            s, constant sample period
//   q1 .. qN     joint positions, rad (m)
//   tau1 .. tauN joint torques applied, N m (N)
//   state        optional: only rows in state "run" are used (the first
//                contiguous block of them), as `tauq sil` / `pil` / `hil` log
// and ignores every other column, so a log of `tauq sil` and a real robot's
// CSV with just t, q and tau columns read the same way.
#pragma once

#include <string>

#include "host/identify/identification.hpp"

namespace tauq::identify {

// Throws std::runtime_error "FILE:LINE: column 'q3': 'x' is not a number"
// (or naming the missing column) on bad input.
Log read_log(const std::string& path, int dof);

}  // namespace tauq::identify
