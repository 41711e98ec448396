// What the session's tick loop keeps (host/runner/session.cpp).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "proto/messages.hpp"

namespace tauq::runner {

// What the tick loop keeps per tick, in flat arrays sized by the joint count
// (about 100 bytes a tick for 3 joints): the plant's state before the tick
// and the telemetry fields of the log. The records and their derived
// columns (forward kinematics, the Cartesian reference) are built after the
// loop, which keeps its memory growth (first touches of pages) small.
class TickSamples {
public:
    TickSamples(int n, int64_t ticks) : n_(static_cast<std::size_t>(n)) {
        const auto k = static_cast<std::size_t>(std::max<int64_t>(ticks, 0));
        state_.reserve(k * 2 * n_);
        refs_.reserve(k * 3 * n_);
        tail_.reserve(k);
    }
    void add(const std::vector<double>& q, const std::vector<double>& qd, const proto::Telemetry& t) {
        state_.insert(state_.end(), q.begin(), q.begin() + static_cast<std::ptrdiff_t>(n_));
        state_.insert(state_.end(), qd.begin(), qd.begin() + static_cast<std::ptrdiff_t>(n_));
        refs_.insert(refs_.end(), t.q_des, t.q_des + n_);
        refs_.insert(refs_.end(), t.qd_des, t.qd_des + n_);
        refs_.insert(refs_.end(), t.tau, t.tau + n_);
        tail_.push_back({t.e_norm, t.fault, t.state});
    }
    std::size_t size() const { return tail_.size(); }
    // Tick k's plant state and telemetry.
    void get(std::size_t k, std::vector<double>& q, std::vector<double>& qd, proto::Telemetry& t) const {
        const double* s = state_.data() + k * 2 * n_;
        q.assign(s, s + n_);
        qd.assign(s + n_, s + 2 * n_);
        const int32_t* r = refs_.data() + k * 3 * n_;
        t = proto::Telemetry{};
        t.n = static_cast<uint8_t>(n_);
        std::copy_n(r, n_, t.q_des);
        std::copy_n(r + n_, n_, t.qd_des);
        std::copy_n(r + 2 * n_, n_, t.tau);
        t.e_norm = tail_[k].e_norm;
        t.fault = tail_[k].fault;
        t.state = tail_[k].state;
    }

private:
    struct Tail {
        int32_t e_norm;
        uint16_t fault;
        uint8_t state;
    };
    std::size_t n_;
    std::vector<double> state_;
    std::vector<int32_t> refs_;
    std::vector<Tail> tail_;
};

}  // namespace tauq::runner
