// The self-contained HTML page of `tauq replay`: the template
// host/report/replay_template.html (embedded in the binary at build time)
// with the run's frames as JSON in place of its data marker.
#pragma once

#include <string>

#include "host/report/run_record.hpp"
#include "plant/urdf_chain.hpp"

namespace tauq::report {

struct ReplayOptions {
    double rate_hz = 100;  // frames per second of run time kept from the log (the last record always)
};

// The page for `run` on `chain` (whose DOF must match the log's; throws
// RunReadError otherwise). Per frame: the arm from the measured q and the
// desired arm from q_des (link_points), the measured EE position (log x),
// the desired one (log x_des, or FK of q_des where the run has no Cartesian
// reference), |x - x_des|, e_norm and the state.
std::string replay_page(const RunRecord& run, const plant::Chain& chain, const ReplayOptions& options);

}  // namespace tauq::report
