#include "host/runner/fault_injector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "fx/generic.hpp"

namespace tauq::runner {

bool sil_injects(const std::string& kind) {
    static const std::vector<std::string> kinds{"encoder_stuck", "encoder_jump", "encoder_noise",       "encoder_dropout",
                                                "torque_loss",   "torque_weak",  "actuator_saturation", "impact_force",
                                                "payload_change"};
    return std::find(kinds.begin(), kinds.end(), kind) != kinds.end();
}

bool link_fault(const std::string& kind) { return kind.rfind("frame_", 0) == 0; }

FaultInjector::FaultInjector(hal::sil::Backend& inner, const plant::Plant& plant, const scenario::Scenario& sc)
    : inner_(inner), plant_(plant), half_tick_(0.5 / sc.rate_hz), rng_(sc.plant.seed + 1) {
    for (const auto& j : sc.chain.joints) effort_.push_back(j.tau_max);
    constexpr double kForever = std::numeric_limits<double>::infinity();
    for (const scenario::Fault& f : sc.faults) {
        if (link_fault(f.kind)) continue;  // the session's (link_faults.hpp)
        if (!sil_injects(f.kind))
            throw std::runtime_error("fault '" + f.kind + "' is not injected by this version of tauq (docs/safety.md)");
        if (f.kind == "impact_force" || f.kind == "payload_change") continue;  // the plant's (run_plant.cpp)
        Active a;
        a.fault = f;
        a.joint = static_cast<unsigned>(f.joint.value_or(1) - 1);
        const double fallback = f.kind == "encoder_noise" ? 0.05 : kForever;
        a.t_end = f.t_s + param(f, "duration_s", fallback);
        faults_.push_back(a);
    }
}

double FaultInjector::param(const scenario::Fault& f, const char* name, double fallback) const {
    const auto it = f.params.find(name);
    return it == f.params.end() ? fallback : it->second;
}

bool FaultInjector::on(const Active& a) const {
    const double t = plant_.time();
    return t >= a.fault.t_s - half_tick_ && t < a.t_end - half_tick_;
}

bool FaultInjector::read_encoders(int32_t* counts, unsigned n) const {
    bool valid = inner_.read_encoders(counts, n);
    for (Active& a : faults_) {
        if (a.joint >= n || !on(a)) continue;
        const std::string& k = a.fault.kind;
        int32_t& c = counts[a.joint];
        if (k == "encoder_stuck") {
            if (!a.captured) a.frozen = c, a.captured = true;
            c = a.frozen;
        } else if (k == "encoder_jump") {
            c += static_cast<int32_t>(param(a.fault, "counts", 50000));
        } else if (k == "encoder_noise") {
            const double amp = param(a.fault, "counts", 200000);
            c += static_cast<int32_t>(std::llround(std::uniform_real_distribution<double>(-amp, amp)(rng_)));
        } else if (k == "encoder_dropout") {
            valid = false;
        }
    }
    return valid;
}

bool FaultInjector::read_velocities(int32_t* rate_raw, unsigned n) const { return inner_.read_velocities(rate_raw, n); }

void FaultInjector::apply_torques(const int32_t* torque_raw, unsigned n) {
    int32_t tau[hal::kMaxJoints] = {};
    for (unsigned j = 0; j < n && j < hal::kMaxJoints; ++j) tau[j] = torque_raw[j];
    for (const Active& a : faults_) {
        if (a.joint >= n || !on(a)) continue;
        const std::string& k = a.fault.kind;
        int32_t& t = tau[a.joint];
        if (k == "torque_loss") {
            t = 0;
        } else if (k == "torque_weak") {
            t = static_cast<int32_t>(std::llround(t * param(a.fault, "factor", 0.3)));
        } else if (k == "actuator_saturation") {
            const double lim = param(a.fault, "limit", param(a.fault, "limit_fraction", 0.05) * effort_.at(a.joint)) * fx::kQ16Scale;
            t = static_cast<int32_t>(std::clamp<double>(t, -lim, lim));
        }
    }
    inner_.apply_torques(tau, n);
}

}  // namespace tauq::runner
