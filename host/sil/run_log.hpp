// The per-tick record of a SIL run (what `tauq sil` writes as DIR/log.csv,
// issue 6 item 7) and the log that holds them. SI units, radians; the
// Cartesian columns are NaN when the run has no Cartesian reference.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tauq::sil {

// One control tick. Joint vectors have the robot's DOF entries.
struct TickRecord {
    double t = 0;                  // s since the start of the run
    std::vector<double> q, qd;     // measured joint position (rad or m) and rate
    std::vector<double> q_des, qd_des;
    std::vector<double> tau;       // commanded torque, N·m (N for prismatic joints)
    std::vector<int32_t> tau_raw;  // the fixed-point integers as sent to the motors
    double x[3] = {0, 0, 0};       // end-effector position, m, base frame
    double x_des[3] = {0, 0, 0};   // its reference (NaN: no Cartesian reference)
    double e_norm = 0;             // the controller's error norm
    std::string state;             // supervisor state, lower case
    uint16_t fault = 0;            // latched fault bits (firmware/app/fault_codes.hpp)
};

class RunLog {
public:
    explicit RunLog(int dof);

    int dof() const { return dof_; }

    // Throws std::invalid_argument when a joint vector does not have dof entries.
    void add(const TickRecord& r);
    void add(TickRecord&& r);  // the same, taking r's vectors instead of copying them
    // Room for `ticks` records: no regrowth (and copying of every record) during a run.
    void reserve(std::size_t ticks) { records_.reserve(ticks); }
    const std::vector<TickRecord>& records() const { return records_; }

    // The CSV of docs/metrics.md: header t,q1..qN,...,e_norm,state; doubles
    // %.9g, tau_raw as integers. Written to path + ".tmp" and renamed, so an
    // interrupted run leaves no half file; throws std::runtime_error naming
    // the file.
    void write_csv(const std::string& path) const;

private:
    void check(const TickRecord& r) const;  // throws when a joint vector has the wrong size
    int dof_;
    std::vector<TickRecord> records_;
};

// Writes `text` to path + ".tmp", then renames it to path (all or nothing).
// Throws std::runtime_error "cannot write FILE: reason".
void write_file_atomic(const std::string& path, const std::string& text);

}  // namespace tauq::sil
