#include "host/runner/run_plant.hpp"

#include <cmath>
#include <stdexcept>
#include <memory>
#include <string>

#include "host/runner/fault_injector.hpp"
#include "plant/ode_plant.hpp"
#include "plant/reference_plant.hpp"
#include "plant/payload.hpp"
#include "plant/perturbation.hpp"
#include "plant/plant_backend.hpp"
#include "fx/generic.hpp"
#include "tauq/hal/hal.hpp"

namespace tauq::runner {
namespace {

class DisturbedBackend final : public hal::sil::Backend {
public:
    DisturbedBackend(plant::PlantBackend& inner, const plant::Plant& plant, std::vector<scenario::Disturbance> loads)
        : inner_(inner), plant_(plant), loads_(std::move(loads)) {}
    unsigned joint_count() const override { return inner_.joint_count(); }
    bool read_encoders(int32_t* counts, unsigned n) const override { return inner_.read_encoders(counts, n); }
    bool read_velocities(int32_t* rate_raw, unsigned n) const override { return inner_.read_velocities(rate_raw, n); }
    void apply_torques(const int32_t* torque_raw, unsigned n) override {
        int32_t sum[hal::kMaxJoints] = {};
        const double t = plant_.time();
        for (unsigned j = 0; j < n && j < hal::kMaxJoints; ++j) {
            double extra = 0;
            for (const scenario::Disturbance& d : loads_)
                if (t >= d.start_s && t < d.end_s) extra += d.value[j];
            sum[j] = static_cast<int32_t>(torque_raw[j] + fx::to_raw_q16(extra));
        }
        inner_.apply_torques(sum, n);
    }
    void disable() override { inner_.disable(); }
    void enable() override { inner_.enable(); }
    void set_brake(bool engaged) override { inner_.set_brake(engaged); }

private:
    plant::PlantBackend& inner_;
    const plant::Plant& plant_;
    std::vector<scenario::Disturbance> loads_;
};

plant::PlantOptions plant_options(const scenario::Scenario& sc) {
    plant::PlantOptions o;
    o.control_period = 1.0 / sc.rate_hz;
    o.substeps = scenario::plant_substeps(sc.plant);
    o.counts_per_rev = static_cast<double>(sc.plant.counts_per_rev);
    o.counts_per_metre = static_cast<double>(sc.plant.counts_per_m);
    o.noise_counts = sc.plant.noise_counts;
    o.seed = sc.plant.seed;
    o.viscous = sc.plant.viscous;
    o.coulomb = sc.plant.coulomb;
    int forces = 0;
    for (const scenario::Disturbance& d : sc.disturbances) {
        if (d.kind == "joint_torque") continue;  // DisturbedBackend
        if (d.kind != "ee_force")
            throw std::runtime_error("disturbance '" + d.kind + "' is not supported by tauq sil yet");
        if (++forces > 1) throw std::runtime_error("tauq sil supports one ee_force disturbance per run");
        for (int i = 0; i < 3; ++i) o.wrench.force[i] = d.value[static_cast<size_t>(i)];
        o.wrench.t_start = d.start_s;
        o.wrench.t_end = std::isinf(d.end_s) ? 1e300 : d.end_s;
    }
    // impact_force: params fx, fy, fz (N, base frame) for duration_s (default 0.05 s).
    for (const scenario::Fault& f : sc.faults) {
        if (f.kind != "impact_force") continue;
        if (++forces > 1) throw std::runtime_error("tauq sil supports one end-effector force (ee_force or impact_force) per run");
        const auto p = [&](const char* k, double fallback) {
            const auto it = f.params.find(k);
            return it == f.params.end() ? fallback : it->second;
        };
        o.wrench.force[0] = p("fx", 0);
        o.wrench.force[1] = p("fy", 0);
        o.wrench.force[2] = p("fz", 0);
        o.wrench.t_start = f.t_s;
        o.wrench.t_end = f.t_s + p("duration_s", 0.05);
    }
    return o;
}

// The scenario's engine (plant.engine): ODE, or the RK4 reference plant,
// which models neither Coulomb friction nor a payload picked up mid-run.
std::unique_ptr<plant::Plant> make_plant(const scenario::Scenario& sc, const plant::Chain& body) {
    if (sc.plant.engine == scenario::PlantEngine::kOde) return std::make_unique<plant::OdePlant>(body, plant_options(sc));
    for (double c : sc.plant.coulomb)
        if (c != 0) throw std::runtime_error("plant.engine reference has no Coulomb friction: use plant.engine ode");
    for (const scenario::Fault& f : sc.faults)
        if (f.kind == "payload_change")
            throw std::runtime_error("fault payload_change needs plant.engine ode (the reference plant's body is fixed)");
    return std::make_unique<plant::ReferencePlant>(body, plant_options(sc));
}

}  // namespace

struct RunPlant::Parts {
    Parts(const scenario::Scenario& sc, const plant::Chain& body, std::vector<scenario::Disturbance> loads)
        : plant(make_plant(sc, body)),
          backend(*plant),
          disturbed(backend, *plant, std::move(loads)),
          faults(disturbed, *plant, sc) {}
    std::unique_ptr<plant::Plant> plant;
    plant::PlantBackend backend;
    DisturbedBackend disturbed;
    FaultInjector faults;  // what the firmware's HAL reaches
    std::vector<scenario::Fault> payloads;  // payload_change faults still to come
};

namespace {
plant::Chain plant_body(const scenario::Scenario& sc) {
    const double ee_offset[3] = {0, 0, 0};
    // The model mismatch: plant.robot's body (default the firmware's), perturbed.
    const plant::Chain body = plant::perturbed(sc.plant.body ? *sc.plant.body : sc.chain, sc.plant.perturb);
    return sc.plant.payload_kg > 0 ? plant::with_payload(body, sc.plant.payload_kg, ee_offset) : body;
}
std::vector<scenario::Disturbance> joint_loads(const scenario::Scenario& sc) {
    std::vector<scenario::Disturbance> loads;
    for (const scenario::Disturbance& d : sc.disturbances)
        if (d.kind == "joint_torque") loads.push_back(d);
    return loads;
}
}  // namespace

RunPlant::RunPlant(const scenario::Scenario& sc, const std::vector<double>& q0, const std::vector<double>& qd0)
    : parts_(new Parts(sc, plant_body(sc), joint_loads(sc))) {
    parts_->plant->reset(q0.data(), qd0.empty() ? nullptr : qd0.data());
    for (const scenario::Fault& f : sc.faults) {
        if (f.kind != "payload_change") continue;
        const auto kg = f.params.find("kg");
        if (kg == f.params.end() || !(kg->second > 0))
            throw std::runtime_error("fault payload_change: params.kg (> 0, kg) is required");
        parts_->payloads.push_back(f);
    }
    half_tick_ = 0.5 / sc.rate_hz;
}
RunPlant::~RunPlant() = default;

hal::sil::Backend& RunPlant::backend() { return parts_->faults; }

void RunPlant::tick() {
    std::vector<scenario::Fault>& p = parts_->payloads;
    for (auto it = p.begin(); it != p.end();) {
        if (parts_->plant->time() >= it->t_s - half_tick_) {
            static_cast<plant::OdePlant&>(*parts_->plant).attach_payload(it->params.at("kg"));  // ODE only (make_plant)
            it = p.erase(it);
        } else {
            ++it;
        }
    }
    parts_->backend.tick();
    if (parts_->plant->diverged())
        throw std::runtime_error("the plant diverged at t = " + std::to_string(parts_->plant->time()) + " s");
}

const std::vector<double>& RunPlant::q() const { return parts_->plant->q(); }
const std::vector<double>& RunPlant::qd() const { return parts_->plant->qd(); }

}  // namespace tauq::runner
