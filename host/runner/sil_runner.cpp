#include "host/runner/sil_runner.hpp"

// Before any Eigen header: the firmware's Eigen configuration.
#include "fx/eigen.hpp"
#include "app/application.hpp"
#include "control/gain_design.hpp"
#include "model/ik.hpp"
#include "model/kinematics.hpp"
#include "model/params_convert.hpp"
#include "proto/endpoint.hpp"
#include "traj/cartesian_path.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <memory>
#include <optional>
#include <stdexcept>

#include "plant/ode_plant.hpp"
#include "plant/payload.hpp"
#include "plant/plant_backend.hpp"
#include "sil/sil.hpp"

namespace tauq::runner {
namespace {

using app::ConfigItem;
using app::TrajItem;
using scenario::Scenario;

// ---------------------------------------------------------------------------
// The in-memory link: bytes the host sends to the firmware and back.

class MemoryLink final : public hal::sil::Link {
public:
    std::deque<uint8_t> to_firmware, to_host;
    std::size_t read(uint8_t* buf, std::size_t cap) override {  // the firmware's link_read
        std::size_t n = 0;
        for (; n < cap && !to_firmware.empty(); ++n) {
            buf[n] = to_firmware.front();
            to_firmware.pop_front();
        }
        return n;
    }
    std::size_t write(const uint8_t* data, std::size_t len) override {  // the firmware's link_write
        to_host.insert(to_host.end(), data, data + len);
        return len;
    }
};

const char* error_text(uint8_t code) {
    switch (static_cast<proto::Error>(code)) {
        case proto::Error::kBadState: return "bad state";
        case proto::Error::kBadValue: return "bad value";
        case proto::Error::kUnknownKind: return "unknown kind";
        case proto::Error::kBadPayload: return "bad payload";
        case proto::Error::kBusy: return "busy";
        case proto::Error::kBadCrc: return "bad CRC";
        default: return "protocol error";
    }
}

int32_t raw(double v) {
    const double r = std::round(v * 65536.0);
    if (!(std::fabs(r) < 2147483647.0)) throw std::runtime_error("value " + std::to_string(v) + " does not fit Q16.16");
    return static_cast<int32_t>(r);
}
int32_t ticks_of(double seconds, uint32_t rate) { return static_cast<int32_t>(std::llround(seconds * rate)); }

// The plant behind the HAL, plus joint torques that act on the arm whatever
// the firmware commands (scenario `disturbances: joint_torque`).
class DisturbedBackend final : public hal::sil::Backend {
public:
    DisturbedBackend(plant::PlantBackend& inner, const plant::Plant& plant, std::vector<scenario::Disturbance> loads)
        : inner_(inner), plant_(plant), loads_(std::move(loads)) {}
    unsigned joint_count() const override { return inner_.joint_count(); }
    void read_encoders(int32_t* counts, unsigned n) const override { inner_.read_encoders(counts, n); }
    bool read_velocities(int32_t* rate_raw, unsigned n) const override { return inner_.read_velocities(rate_raw, n); }
    void apply_torques(const int32_t* torque_raw, unsigned n) override {
        int32_t sum[hal::kMaxJoints] = {};
        const double t = plant_.time();
        for (unsigned j = 0; j < n && j < hal::kMaxJoints; ++j) {
            double extra = 0;
            for (const scenario::Disturbance& d : loads_)
                if (t >= d.start_s && t < d.end_s) extra += d.value[j];
            sum[j] = static_cast<int32_t>(torque_raw[j] + std::llround(extra * 65536.0));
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

// ---------------------------------------------------------------------------

template <typename S, int N>
class Run {
public:
    Run(const Scenario& sc, scenario::Scalar scalar) : sc_(sc), scalar_(scalar) {}

    SilResult go(void (*progress)(double)) {
        const model::ChainParams<double, N> pd = plant::to_params<N>(sc_.chain);
        const model::ChainParams<S, N> ps = model::convert_params<S>(pd, [](double v) { return to_s(v); });
        initial_q(pd);

        plant::PlantOptions opts = plant_options();
        const double ee_offset[3] = {0, 0, 0};
        const plant::Chain body = sc_.plant.payload_kg > 0 ? plant::with_payload(sc_.chain, sc_.plant.payload_kg, ee_offset)
                                                           : sc_.chain;
        plant::OdePlant plant(body, opts);
        plant.reset(q0_.data(), qd0_.empty() ? nullptr : qd0_.data());
        plant::PlantBackend backend(plant);
        std::vector<scenario::Disturbance> loads;
        for (const scenario::Disturbance& d : sc_.disturbances)
            if (d.kind == "joint_torque") loads.push_back(d);
        DisturbedBackend disturbed(backend, plant, loads);
        MemoryLink link;
        link_ = &link;
        hal::sil::bind(&disturbed);
        hal::sil::bind_link(&link);
        hal::sil::set_tick_hz(sc_.rate_hz);
        struct Unbind {
            ~Unbind() {
                hal::sil::bind(nullptr);
                hal::sil::bind_link(nullptr);
            }
        } unbind;

        auto firmware = std::make_unique<app::Application<S, N>>(ps, sc_.rate_hz, 0);
        app_ = firmware.get();
        app_->tick();  // the firmware's first look at the encoders
        handshake();
        configure(pd);
        reference(pd);
        send(command(proto::MsgType::kStart), "START");

        SilResult result(N);
        result.notes = notes_;
        uint64_t saturated_ticks = 0;
        std::string state = "idle";
        const auto t0 = std::chrono::steady_clock::now();
        for (int64_t k = 0; k < sc_.ticks; ++k) {
            sil::TickRecord r;
            r.t = static_cast<double>(k) / sc_.rate_hz;
            r.q = plant.q();
            r.qd = plant.qd();
            app_->tick();
            proto::Message tel{};
            if (app_->telemetry(&tel)) fw_.send(&tel);
            const proto::Telemetry t = receive_telemetry();
            for (int i = 0; i < N; ++i) {
                r.q_des.push_back(t.q_des[i] / 65536.0);
                r.qd_des.push_back(t.qd_des[i] / 65536.0);
                r.tau.push_back(t.tau[i] / 65536.0);
                r.tau_raw.push_back(t.tau[i]);
            }
            r.e_norm = t.e_norm / 65536.0;
            r.state = app::state_name(static_cast<app::State>(t.state));
            state = r.state;
            if (app_->saturated() != 0) ++saturated_ticks;
            ee(pd, r.q, r.x);
            ee_reference(pd, k, r);
            result.log.add(r);
            backend.tick();
            if (plant.diverged()) throw std::runtime_error("the plant diverged at t = " + std::to_string(r.t) + " s");
            if (progress != nullptr && k % 1000 == 0) progress(static_cast<double>(k) / static_cast<double>(sc_.ticks));
        }
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

        sil::RunInfo& info = result.info;
        info.scenario = sc_.name;
        info.robot = sc_.robot;
        info.controller = sc_.controller.kind + (sc_.controller.variant.empty() ? "" : "/" + sc_.controller.variant);
        info.scalar = scenario::scalar_name(scalar_);
        info.duration_s = sc_.duration_s;
        info.ticks = static_cast<uint64_t>(sc_.ticks);
        info.wall_time_s = wall;
        info.step_reference = sc_.reference.kind == scenario::ReferenceKind::kStep && !step_target_.empty();
        if (info.step_reference) {
            info.q_start = q0_;
            info.q_target = step_target_;
        }
        info.final_state = state;
        info.torque_saturation_ticks = saturated_ticks;
        return result;
    }

private:
    static S to_s(double v) {
        if constexpr (fx::kIsFixed<S>) {
            return S::from_double(v);
        } else {
            return static_cast<S>(v);
        }
    }

    void initial_q(const model::ChainParams<double, N>& pd) {
        q0_ = sc_.initial.q;
        if (sc_.initial.ee) q0_ = solve_ik(pd, *sc_.initial.ee, sc_.initial.ik_guess, "initial.ee");
        qd0_ = sc_.initial.qd;
        if (static_cast<int>(q0_.size()) != N) throw std::runtime_error("initial.q: wrong number of joints");
    }

    std::vector<double> solve_ik(const model::ChainParams<double, N>& pd, const scenario::Vec3& target,
                                 const std::vector<double>& guess, const char* what) {
        model::VecN<double, N> q_init = model::VecN<double, N>::Zero();
        for (int i = 0; i < N && i < static_cast<int>(guess.size()); ++i) q_init(i) = guess[static_cast<size_t>(i)];
        const model::IkResult<double, N> r =
            model::ik_position(pd, model::Vec3<double>(target[0], target[1], target[2]), q_init);
        if (r.status != model::IkStatus::kConverged)
            throw std::runtime_error(std::string(what) + ": IK did not reach the target (error " +
                                     std::to_string(r.position_error) + " m)");
        std::vector<double> q(r.q.data(), r.q.data() + N);
        std::string text = std::string(what) + " solved by IK: q =";
        for (double v : q) text += " " + std::to_string(v);
        notes_.push_back(text);
        return q;
    }

    plant::PlantOptions plant_options() const {
        plant::PlantOptions o;
        o.control_period = 1.0 / sc_.rate_hz;
        o.substeps = sc_.plant.substeps;
        o.counts_per_rev = static_cast<double>(sc_.plant.counts_per_rev);
        o.counts_per_metre = static_cast<double>(sc_.plant.counts_per_m);
        o.noise_counts = sc_.plant.noise_counts;
        o.seed = sc_.plant.seed;
        o.viscous = sc_.plant.viscous;
        o.coulomb = sc_.plant.coulomb;
        int forces = 0;
        for (const scenario::Disturbance& d : sc_.disturbances) {
            if (d.kind == "joint_torque") continue;  // DisturbedBackend
            if (d.kind != "ee_force")
                throw std::runtime_error("disturbance '" + d.kind + "' is not supported by tauq sil yet");
            if (++forces > 1) throw std::runtime_error("tauq sil supports one ee_force disturbance per run");
            for (int i = 0; i < 3; ++i) o.wrench.force[i] = d.value[static_cast<size_t>(i)];
            o.wrench.t_start = d.start_s;
            o.wrench.t_end = std::isinf(d.end_s) ? 1e300 : d.end_s;
        }
        return o;
    }

    // --- protocol ----------------------------------------------------------------
    static proto::Message command(proto::MsgType type) {
        proto::Message m{};
        m.type = type;
        return m;
    }
    static proto::Message block(proto::MsgType type, uint8_t kind, const std::vector<int32_t>& values) {
        proto::Message m = command(type);
        proto::ParamBlock& b = type == proto::MsgType::kConfigure ? m.configure.params : m.trajectory.params;
        if (values.size() > proto::kMaxParams) throw std::runtime_error("too many parameters in one block");
        b.kind = kind;
        b.count = static_cast<uint8_t>(values.size());
        for (size_t i = 0; i < values.size(); ++i) b.values[i] = values[i];
        return m;
    }

    // Host -> firmware -> host: the firmware handles every whole frame it
    // received and answers; returns the reply.
    proto::Message send(proto::Message m, const std::string& what) {
        const std::size_t len = host_.encode_next(&m);
        if (len == 0) throw std::runtime_error(what + ": cannot encode the frame");
        link_->to_firmware.insert(link_->to_firmware.end(), host_.tx_data(), host_.tx_data() + len);
        proto::Message in{}, reply{};
        for (;;) {
            const proto::RxEvent ev = fw_.poll(&in);
            if (ev == proto::RxEvent::kNone) break;
            if (ev == proto::RxEvent::kMessage) {
                app_->handle(in, &reply);
                fw_.send(&reply);
            } else if (ev == proto::RxEvent::kRejected) {
                throw std::runtime_error(what + ": the firmware rejected the frame (" +
                                         error_text(static_cast<uint8_t>(fw_.rx_error())) + ")");
            }
        }
        proto::Message got{};
        if (!next_from_firmware(&got)) throw std::runtime_error(what + ": no reply from the firmware");
        if (got.type == proto::MsgType::kNack)
            throw std::runtime_error(what + ": the firmware refused it (NACK: " + error_text(got.nack.error) + ")");
        if (got.type != proto::MsgType::kAck && got.type != proto::MsgType::kHello)
            throw std::runtime_error(what + ": unexpected reply");
        return got;
    }

    bool next_from_firmware(proto::Message* out) {
        while (!link_->to_host.empty()) {
            const uint8_t byte = link_->to_host.front();
            link_->to_host.pop_front();
            const proto::RxEvent ev = host_.feed(byte, out);
            if (ev == proto::RxEvent::kMessage) return true;
            if (ev == proto::RxEvent::kRejected) throw std::runtime_error("a corrupt frame from the firmware");
            if (ev == proto::RxEvent::kRepeat) throw std::runtime_error("a repeated frame from the firmware");
        }
        return false;
    }

    proto::Telemetry receive_telemetry() {
        proto::Message m{};
        if (!next_from_firmware(&m) || m.type != proto::MsgType::kTelemetry)
            throw std::runtime_error("tick " + std::to_string(app_->ticks()) + ": no TELEMETRY from the firmware");
        if (host_.seq_event() == proto::SeqEvent::kGap) throw std::runtime_error("a sequence gap in the telemetry");
        return m.telemetry;
    }

    void handshake() {
        const proto::Message h = send(command(proto::MsgType::kHello), "HELLO");
        if (h.type != proto::MsgType::kHello || h.hello.dof != N || h.hello.tick_hz != sc_.rate_hz)
            throw std::runtime_error("HELLO: the firmware does not match the scenario (DOF, rate)");
    }

    void stage(ConfigItem item, const std::vector<int32_t>& v, const char* name) {
        send(block(proto::MsgType::kConfigure, static_cast<uint8_t>(item), v), std::string("CONFIGURE ") + name);
    }
    std::vector<int32_t> per_joint(const scenario::Gain& g) const {
        std::vector<int32_t> v;
        for (int i = 0; i < N; ++i) v.push_back(raw(g.at(static_cast<size_t>(i))));
        return v;
    }
    std::vector<int32_t> per_joint(const std::vector<double>& x) const {
        std::vector<int32_t> v;
        for (int i = 0; i < N; ++i) v.push_back(raw(x.at(static_cast<size_t>(i))));
        return v;
    }
    const scenario::Gain& gain(const char* name) const {
        const auto it = sc_.controller.gains.find(name);
        if (it == sc_.controller.gains.end())
            throw std::runtime_error("controller." + std::string(name) + " is required for " + sc_.controller.kind);
        return it->second;
    }

    void configure(const model::ChainParams<double, N>& pd) {
        // Sensing first: encoder resolution and the rate estimate.
        std::vector<int32_t> counts;
        for (int i = 0; i < N; ++i) {
            const bool prismatic = pd.joints[i].type == model::JointType::kPrismatic;
            const int64_t c = prismatic ? sc_.plant.counts_per_m : sc_.plant.counts_per_rev;
            if (c <= 0 || c > 2147483647) throw std::runtime_error("plant.encoder: counts out of the int32 range");
            counts.push_back(static_cast<int32_t>(c));
        }
        stage(ConfigItem::kEncoders, counts, "encoders");
        stage(ConfigItem::kSensors, {sc_.sensors.kind == scenario::SensorKind::kIdeal ? 1 : 0, raw(sc_.sensors.cutoff_hz)},
              "sensors");
        stage(ConfigItem::kTelemetry, {1}, "telemetry");

        const scenario::Controller& c = sc_.controller;
        const std::string& kind = c.kind;
        app::ControllerKind ck = app::ControllerKind::kNone;
        int variant = 0, anti_windup = 1;
        if (kind == "pid") {
            ck = app::ControllerKind::kPid;
            if (c.has("wn")) {
                pid_design(pd);
            } else {
                stage(ConfigItem::kKp, per_joint(gain("kp")), "kp");
                stage(ConfigItem::kKi, per_joint(c.has("ki") ? gain("ki") : scenario::Gain{{0}}), "ki");
                stage(ConfigItem::kKd, per_joint(c.has("kd") ? gain("kd") : scenario::Gain{{0}}), "kd");
            }
        } else if (kind == "p" || kind == "pd" || kind == "pd_gravity") {
            ck = kind == "pd_gravity" ? app::ControllerKind::kPdGravity : app::ControllerKind::kPd;
            stage(ConfigItem::kKp, per_joint(gain("kp")), "kp");
            stage(ConfigItem::kKd, per_joint(kind == "p" || !c.has("kd") ? scenario::Gain{{0}} : gain("kd")), "kd");
        } else if (kind == "computed_torque") {
            ck = app::ControllerKind::kComputedTorque;
            variant = c.variant == "gravity" ? 1 : (c.variant == "decentralized" ? 2 : 0);
            if (c.has("wn")) {
                std::vector<double> kp, kd;
                for (int i = 0; i < N; ++i) {
                    control::SecondOrderGains<double> g{};
                    const size_t k = static_cast<size_t>(i);
                    if (control::second_order_gains(gain("wn").at(k), c.has("zeta") ? gain("zeta").at(k) : 1.0, g) !=
                        control::ControlStatus::kOk)
                        throw std::runtime_error("controller.wn / zeta must be positive");
                    kp.push_back(g.kp);
                    kd.push_back(g.kd);
                }
                stage(ConfigItem::kKp, per_joint(kp), "kp");
                stage(ConfigItem::kKd, per_joint(kd), "kd");
            } else {
                stage(ConfigItem::kKp, per_joint(gain("kp")), "kp");
                stage(ConfigItem::kKd, per_joint(gain("kd")), "kd");
            }
        } else if (kind == "os_id" || kind == "impedance") {
            if (N != 3 && !(kind == "os_id" && N >= 6))
                throw std::runtime_error(kind + " runs on 3-joint arms" + (kind == "os_id" ? " or arms of 6+ joints" : ""));
            ck = kind == "os_id" ? app::ControllerKind::kOpSpace : app::ControllerKind::kImpedance;
            task_ = true;
            const scenario::Gain md = c.has("md") ? gain("md") : scenario::Gain{{1}};
            std::vector<double> kp, kd;
            for (size_t i = 0; i < 6; ++i) {
                const double m = kind == "impedance" ? md.at(i % 3 < md.values.size() ? i % 3 : 0) : 1.0;
                if (c.has("wn")) {
                    control::SecondOrderGains<double> g{};
                    const size_t k = i < gain("wn").values.size() ? i : 0;
                    if (control::second_order_gains(gain("wn").at(k), c.has("zeta") ? gain("zeta").at(k) : 1.0, g) !=
                        control::ControlStatus::kOk)
                        throw std::runtime_error("controller.wn / zeta must be positive");
                    kp.push_back(m * g.kp);
                    kd.push_back(m * g.kd);
                } else {
                    kp.push_back(gain("kp").at(i < gain("kp").values.size() ? i : 0));
                    kd.push_back(gain("kd").at(i < gain("kd").values.size() ? i : 0));
                }
            }
            std::vector<int32_t> kpr, kdr;
            for (size_t i = 0; i < 6; ++i) kpr.push_back(raw(kp[i])), kdr.push_back(raw(kd[i]));
            stage(ConfigItem::kTaskKp, kpr, "task kp");
            stage(ConfigItem::kTaskKd, kdr, "task kd");
            if (kind == "impedance") {
                std::vector<int32_t> m;
                for (size_t i = 0; i < 3; ++i) m.push_back(raw(md.at(i < md.values.size() ? i : 0)));
                stage(ConfigItem::kTaskMd, m, "md");
            } else {
                stage(ConfigItem::kTaskVmax, {raw(c.has("vmax") ? gain("vmax").at(0) : 0)}, "vmax");
                stage(ConfigItem::kNullDamping, {raw(c.has("kn") ? gain("kn").at(0) : 0)}, "kn");
            }
        } else if (kind == "clik" || kind == "js_id_ik") {
            ck = app::ControllerKind::kIkComputedTorque;
            task_ = true;
            variant = c.loop == "closed" || (c.loop.empty() && kind == "clik") ? 1 : 0;
            stage(ConfigItem::kKp, per_joint(gain("kp")), "kp");
            stage(ConfigItem::kKd, per_joint(gain("kd")), "kd");
            const double kpt = c.has("kp_task") ? gain("kp_task").at(0) : 0, kdt = c.has("kd_task") ? gain("kd_task").at(0) : 0;
            stage(ConfigItem::kTaskKp, {raw(kpt), raw(kpt), raw(kpt)}, "kp_task");
            stage(ConfigItem::kTaskKd, {raw(kdt), raw(kdt), raw(kdt)}, "kd_task");
            stage(ConfigItem::kNullDamping, {raw(c.has("kn") ? gain("kn").at(0) : 0)}, "kn");
        } else if (kind.rfind("task_", 0) == 0) {
            ck = app::ControllerKind::kTaskKinematic;
            task_ = true;
            variant = kind == "task_jt" ? 0 : kind == "task_pinv" ? 1 : kind == "task_dpinv" ? 2 : 3;
            stage(ConfigItem::kKp, per_joint(gain("kp")), "kp");
            stage(ConfigItem::kKd, per_joint(gain("kd")), "kd");
            const double k = gain("kp_task").at(0);
            stage(ConfigItem::kTaskKp, {raw(k), raw(k), raw(k)}, "kp_task");
            if (!c.rest.empty()) stage(ConfigItem::kRestPose, per_joint(c.rest), "rest");
            stage(ConfigItem::kRestGain, {raw(c.has("k_rest") ? gain("k_rest").at(0) : 1)}, "k_rest");
            stage(ConfigItem::kTaskAxes, {static_cast<int32_t>(c.task_axes)}, "task_axes");
            // `lambda`: a constant damping (J J^T + lambda^2 1), as seed 003's dFact = lambda^2.
            if (c.has("lambda")) stage(ConfigItem::kTaskDamping, {0, 0, raw(gain("lambda").at(0))}, "lambda");
        } else {
            throw std::runtime_error("controller kind '" + kind + "' is not supported by tauq sil");
        }
        send(block(proto::MsgType::kConfigure, static_cast<uint8_t>(ConfigItem::kController), {int32_t(ck), variant, anti_windup}),
             "CONFIGURE controller " + kind);
    }

    // Seed 002 eq. 3-7: Km = 1/F, Tm = B/F with B = diag M(0), F the joint's
    // viscous friction. The eq. 7 feedforward makes the designed loop track
    // q_d exactly on the linear model B q'' + F q' = u of eq. 2; in the
    // firmware's parallel PID that is the model's own inverse,
    // u_ff = F qd_d + B qdd_d (= qd_d / Km + Tm / Km qdd_d), plus kd qd_d since
    // the PID differentiates the measurement. (Eq. 7's q* applied to a PID on
    // the error would lead q_d by qd_d / Kp: eq. 5 is the transfer function of
    // a position loop around a PI velocity loop, whose reference path has no
    // PID zero.)
    void pid_design(const model::ChainParams<double, N>& pd) {
        const model::VecN<double, N> b = control::mass_diagonal_at_zero(pd);
        std::vector<double> kp, ki, kd, ffv, ffa;
        for (int i = 0; i < N; ++i) {
            const size_t k = static_cast<size_t>(i);
            control::JointMotorModel<double> jm{};
            control::DecentralizedPidGains<double> g{};
            if (control::joint_motor_model(b(i), pd.joints[i].viscous, jm) != control::ControlStatus::kOk)
                throw std::runtime_error("pid with wn: joint " + std::to_string(i + 1) +
                                         " needs positive inertia and viscous friction in the robot file");
            if (control::design_decentralized_pid(jm.km, jm.tm, gain("wn").at(k),
                                                  sc_.controller.has("zeta") ? gain("zeta").at(k) : 1.0,
                                                  g) != control::ControlStatus::kOk)
                throw std::runtime_error("pid: wn and zeta must be positive");
            kp.push_back(g.kp);
            ki.push_back(g.ki);
            kd.push_back(g.kd);
            const bool ff = sc_.controller.feedforward;
            ffv.push_back(g.kd + (ff ? 1 / jm.km : 0));
            ffa.push_back(ff ? jm.tm / jm.km : 0);
        }
        stage(ConfigItem::kKp, per_joint(kp), "kp");
        stage(ConfigItem::kKi, per_joint(ki), "ki");
        stage(ConfigItem::kKd, per_joint(kd), "kd");
        stage(ConfigItem::kFfVel, per_joint(ffv), "ff_vel");
        stage(ConfigItem::kFfAcc, per_joint(ffa), "ff_acc");
    }

    static int profile_index(const std::string& p) {
        if (p == "trapezoid") return 0;
        if (p == "cubic") return 1;
        if (p == "quintic") return 2;
        if (p == "scurve") return 3;
        throw std::runtime_error("reference.profile '" + p + "' unknown");
    }
    void append_limits(const scenario::MoveLimits& l, std::vector<int32_t>& v) const {
        // Absent limits: generous defaults (the duration sets the pace).
        const scenario::Gain dv{{100}}, da{{1000}}, dj{{10000}};
        for (const scenario::Gain* g : {l.vmax ? &*l.vmax : &dv, l.amax ? &*l.amax : &da, l.jmax ? &*l.jmax : &dj}) {
            const std::vector<int32_t> x = per_joint(*g);
            v.insert(v.end(), x.begin(), x.end());
        }
    }
    void traj(TrajItem item, const std::vector<int32_t>& v, const char* name) {
        send(block(proto::MsgType::kTrajectory, static_cast<uint8_t>(item), v), std::string("TRAJECTORY ") + name);
    }

    void reference(const model::ChainParams<double, N>& pd) {
        const scenario::Reference& r = sc_.reference;
        const uint32_t rate = sc_.rate_hz;
        if (r.start_s > 0) traj(TrajItem::kStartDelay, {ticks_of(r.start_s, rate)}, "start delay");
        switch (r.kind) {
            case scenario::ReferenceKind::kStep: {
                if (task_) {
                    if (!r.ee) throw std::runtime_error("reference.q: a task-space controller needs reference.ee");
                    ee_hold_ = *r.ee;
                    traj(TrajItem::kEeHold, {raw((*r.ee)[0]), raw((*r.ee)[1]), raw((*r.ee)[2])}, "step ee");
                    break;
                }
                step_target_ = r.ee ? solve_ik(pd, *r.ee, q0_, "reference.ee") : r.q;
                traj(TrajItem::kHold, per_joint(step_target_), "step");
                break;
            }
            case scenario::ReferenceKind::kLine:
            case scenario::ReferenceKind::kCircle: {
                if (!task_) throw std::runtime_error("reference." + std::string(scenario::reference_name(r.kind)) +
                                                     ": needs a task-space controller (os_id, impedance)");
                cartesian_path(pd);
                break;
            }
            case scenario::ReferenceKind::kJointMove: {
                std::vector<int32_t> v = {profile_index(r.profile), r.duration_s ? ticks_of(*r.duration_s, rate) : 0};
                const std::vector<int32_t> q = per_joint(r.q);
                v.insert(v.end(), q.begin(), q.end());
                append_limits(r.limits, v);
                traj(TrajItem::kJointMove, v, "joint_move");
                break;
            }
            case scenario::ReferenceKind::kWaypoints: {
                std::vector<int32_t> v = {profile_index(r.profile), ticks_of(r.initial_hold_s, rate)};
                append_limits(r.limits, v);
                traj(TrajItem::kWaypointsBegin, v, "waypoints");
                for (const scenario::WaypointSpec& p : r.points) {
                    std::vector<int32_t> w = {ticks_of(p.hold_s, rate), p.duration_s ? ticks_of(*p.duration_s, rate) : 0};
                    const std::vector<int32_t> q = per_joint(p.q);
                    w.insert(w.end(), q.begin(), q.end());
                    traj(TrajItem::kWaypoint, w, "waypoint");
                }
                traj(TrajItem::kWaypointsEnd, {}, "waypoints end");
                break;
            }
            case scenario::ReferenceKind::kSinusoid: {
                std::vector<int32_t> v = per_joint(r.offset.empty() ? q0_ : r.offset);
                for (const std::vector<double>* x : {&r.amplitude, &r.freq_hz, &r.phase}) {
                    const std::vector<int32_t> y = per_joint(x->empty() ? std::vector<double>(N, 0.0) : *x);
                    v.insert(v.end(), y.begin(), y.end());
                }
                traj(TrajItem::kSinusoid, v, "sinusoid");
                break;
            }
            default:
                throw std::runtime_error(std::string("reference kind '") + scenario::reference_name(r.kind) +
                                         "' is not supported by tauq sil yet (step, joint_move, waypoints, sinusoid are)");
        }
    }

    // The line or circle: to the firmware, and its double twin for the log's x_des.
    void cartesian_path(const model::ChainParams<double, N>& pd) {
        const scenario::Reference& r = sc_.reference;
        const uint32_t rate = sc_.rate_hz;
        double start[3];
        ee(pd, q0_, start);
        if (r.from && std::hypot((*r.from)[0] - start[0], (*r.from)[1] - start[1], (*r.from)[2] - start[2]) > 1e-3)
            throw std::runtime_error("reference.from must be the end effector's start position (" +
                                     std::to_string(start[0]) + ", " + std::to_string(start[1]) + ", " +
                                     std::to_string(start[2]) + ")");
        const int profile = profile_index(r.profile);
        if (profile == 3) throw std::runtime_error("reference.profile: scurve is for joint moves");
        const int32_t duration = ticks_of(*r.duration_s, rate);
        const int32_t accel = r.accel_time_s ? ticks_of(*r.accel_time_s, rate) : 0;
        const double amax = r.amax ? *r.amax : 0;
        const bool circle = r.kind == scenario::ReferenceKind::kCircle;
        const model::Vec3<double> p0(start[0], start[1], start[2]);
        traj::CartesianMove<double> m;
        m.rate_hz = rate;
        std::vector<int32_t> v = {profile, duration, accel, raw(amax)};
        traj::TrajError e;
        if (!circle) {
            const model::Vec3<double> to((*r.to)[0], (*r.to)[1], (*r.to)[2]);
            for (int i = 0; i < 3; ++i) v.push_back(raw(to(i)));
            e = m.path.configure_line(p0, to);
        } else {
            const scenario::Vec3 c = r.centre ? *r.centre : scenario::Vec3{0, 0, 0};
            const scenario::Vec3 n = r.normal ? *r.normal : scenario::Vec3{1, 0, 0};
            v.push_back(raw(r.centre ? 0.0 : *r.radius));
            for (double x : c) v.push_back(raw(x));
            for (double x : n) v.push_back(raw(x));
            e = r.centre ? m.path.configure_circle(p0, model::Vec3<double>(c[0], c[1], c[2]),
                                                   model::Vec3<double>(n[0], n[1], n[2]))
                         : m.path.configure_circle(p0, *r.radius);
        }
        if (e != traj::TrajError::kOk) throw std::runtime_error(std::string("reference: ") + traj::error_name(e));
        if (profile == 0) {
            e = accel > 0 ? m.profile.set_trapezoid(static_cast<traj::Tick>(duration), static_cast<traj::Tick>(accel))
                          : traj::plan_trapezoid_accel(m.path.length(), amax, rate, static_cast<traj::Tick>(duration),
                                                       m.profile);
        } else {
            e = profile == 1 ? m.profile.set_cubic(static_cast<traj::Tick>(duration))
                             : m.profile.set_quintic(static_cast<traj::Tick>(duration));
        }
        if (e != traj::TrajError::kOk) throw std::runtime_error(std::string("reference profile: ") + traj::error_name(e));
        traj(circle ? TrajItem::kCircle : TrajItem::kLine, v, circle ? "circle" : "line");
        mirror_ = std::make_unique<traj::CartesianMove<double>>(m);
    }

    // x_des of tick k: the Cartesian reference (its double twin), else FK(q_des).
    void ee_reference(const model::ChainParams<double, N>& pd, int64_t k, sil::TickRecord& r) const {
        const int64_t delay = ticks_of(sc_.reference.start_s, sc_.rate_hz);
        if (ee_hold_ || mirror_) {
            double start[3];
            ee(pd, q0_, start);
            for (int i = 0; i < 3; ++i) r.x_des[i] = start[i];
            if (k < delay) return;
            if (ee_hold_) {
                for (int i = 0; i < 3; ++i) r.x_des[i] = (*ee_hold_)[static_cast<size_t>(i)];
            } else {
                const traj::CartesianSample<double> c = mirror_->sample(static_cast<traj::Tick>(k - delay));
                for (int i = 0; i < 3; ++i) r.x_des[i] = c.p(i);
            }
            return;
        }
        ee(pd, r.q_des, r.x_des);
    }

    static void ee(const model::ChainParams<double, N>& pd, const std::vector<double>& q, double (&x)[3]) {
        model::VecN<double, N> v;
        for (int i = 0; i < N; ++i) v(i) = q[static_cast<size_t>(i)];
        const model::Vec3<double> p = model::forward_kinematics(pd, v).ee_pos;
        for (int i = 0; i < 3; ++i) x[i] = p(i);
    }

    const Scenario& sc_;
    scenario::Scalar scalar_;
    std::vector<double> q0_, qd0_, step_target_;
    std::vector<std::string> notes_;
    bool task_ = false;
    std::optional<scenario::Vec3> ee_hold_;
    std::unique_ptr<traj::CartesianMove<double>> mirror_;
    MemoryLink* link_ = nullptr;
    app::Application<S, N>* app_ = nullptr;
    proto::Endpoint host_, fw_;
};

template <int N>
SilResult run_n(const Scenario& sc, scenario::Scalar scalar, void (*progress)(double)) {
    switch (scalar) {
        case scenario::Scalar::kDouble: return Run<double, N>(sc, scalar).go(progress);
        case scenario::Scalar::kFloat: return Run<float, N>(sc, scalar).go(progress);
        case scenario::Scalar::kFixed: break;
    }
    return Run<fx::q16, N>(sc, scalar).go(progress);
}

}  // namespace

SilResult run_sil(const Scenario& sc, scenario::Scalar scalar, void (*progress)(double)) {
    switch (sc.dof) {
        case 2: return run_n<2>(sc, scalar, progress);
        case 3: return run_n<3>(sc, scalar, progress);
        case 4: return run_n<4>(sc, scalar, progress);
        case 7: return run_n<7>(sc, scalar, progress);
        default: throw std::runtime_error("tauq sil runs robots of 2, 3, 4 or 7 joints; " + sc.robot + " has " +
                                          std::to_string(sc.dof));
    }
}

}  // namespace tauq::runner
