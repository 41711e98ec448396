// What the SIL run loop keeps of one tick (host/runner/sil_runner.cpp).
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "proto/messages.hpp"

namespace tauq::runner {

// What the run loop keeps of tick k: the plant's state before the tick and
// the telemetry fields of the log, in one fixed-size record (about 100 bytes
// for 3 joints, against about 440 for a sil::TickRecord with its six
// vectors). After the plant, the loop's largest cost was its memory growth:
// the first touch of a page costs about 13 us on the build machine (a VM).
// The log's records and their derived columns (forward kinematics, the
// Cartesian reference) are built from these after the loop.
template <int N>
struct TickSample {
    std::array<double, N> q{}, qd{};
    std::array<int32_t, N> q_des{}, qd_des{}, tau{};
    int32_t e_norm = 0;
    uint16_t fault = 0;
    uint8_t state = 0;

    // The plant's state of this tick (n = N entries each).
    void keep_state(const std::vector<double>& q_now, const std::vector<double>& qd_now) {
        std::copy_n(q_now.begin(), N, q.begin());
        std::copy_n(qd_now.begin(), N, qd.begin());
    }
    void keep(const proto::Telemetry& t) {
        std::copy_n(t.q_des, N, q_des.begin());
        std::copy_n(t.qd_des, N, qd_des.begin());
        std::copy_n(t.tau, N, tau.begin());
        e_norm = t.e_norm;
        fault = t.fault;
        state = t.state;
    }
    proto::Telemetry telemetry() const {
        proto::Telemetry t{};
        t.n = static_cast<uint8_t>(N);
        std::copy(q_des.begin(), q_des.end(), t.q_des);
        std::copy(qd_des.begin(), qd_des.end(), t.qd_des);
        std::copy(tau.begin(), tau.end(), t.tau);
        t.e_norm = e_norm;
        t.fault = fault;
        t.state = state;
        return t;
    }
};

}  // namespace tauq::runner
