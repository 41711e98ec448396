#include "host/runner/scenario_program.hpp"

// Before any Eigen header: the firmware's Eigen configuration.
#include "fx/eigen.hpp"
#include "app/commands.hpp"
#include "control/friction.hpp"
#include "fx/generic.hpp"
#include "proto/configure_items.hpp"
#include "proto/trajectory_items.hpp"
#include "control/gain_design.hpp"
#include "model/ik.hpp"
#include "model/kinematics.hpp"
#include "model/params_convert.hpp"
#include "proto/error.hpp"
#include "traj/cartesian_path.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "host/dof_dispatch.hpp"
#include "plant/urdf_chain.hpp"

namespace tauq::runner {
namespace {

namespace cfg = proto::config;
namespace trj = proto::trajectory;
using scenario::Scenario;

// A wire value, raw Q16.16 (or Q11.20: G = 20, a Cartesian path's geometry).
template <int G = 16>
int32_t raw(double v) {
    const int32_t r = fx::to_raw_q<G>(v);
    if (r == INT32_MAX || r == INT32_MIN || !std::isfinite(v))
        throw std::runtime_error("value " + std::to_string(v) + " does not fit Q" + std::to_string(31 - G) + "." +
                                 std::to_string(G));
    return r;
}
double real(int32_t raw) { return fx::from_raw_q16<double>(raw); }
int32_t ticks_of(double seconds, uint32_t rate) { return static_cast<int32_t>(std::llround(seconds * rate)); }

// The program of one scenario for an N-joint robot.
class Program {
public:
    virtual ~Program() = default;
    virtual sil::TickRecord record(int64_t k, const std::vector<double>& q, const std::vector<double>& qd,
                                   const proto::Telemetry& t) const = 0;
    std::vector<double> q0_, qd0_, step_target_;
    std::vector<std::string> notes_;
    std::vector<Command> commands_;
    std::vector<ScheduledCommand> scheduled_;
};

template <int N>
class ProgramN final : public Program {
public:
    explicit ProgramN(const Scenario& sc) : sc_(sc), pd_(plant::to_params<N>(sc.chain)) {
        initial_q(pd_);
        configure(pd_);
        reference(pd_);
        emit(command(proto::MsgType::kStart), "START");
        schedule();
    }

    sil::TickRecord record(int64_t k, const std::vector<double>& q, const std::vector<double>& qd,
                           const proto::Telemetry& t) const override {
        sil::TickRecord r;
        r.t = static_cast<double>(k) / sc_.rate_hz;
        r.q = q;
        r.qd = qd;
        r.q_des.resize(N);
        r.qd_des.resize(N);
        r.tau.resize(N);
        r.tau_raw.resize(N);
        for (int i = 0; i < N; ++i) {
            const auto j = static_cast<std::size_t>(i);
            r.q_des[j] = real(t.q_des[i]);
            r.qd_des[j] = real(t.qd_des[i]);
            r.tau[j] = real(t.tau[i]);
            r.tau_raw[j] = t.tau[i];
        }
        r.e_norm = real(t.e_norm);
        r.state = app::state_name(static_cast<app::State>(t.state));
        r.fault = t.fault;
        ee(pd_, r.q, r.x);
        ee_reference(pd_, k, r);
        return r;
    }

private:
    void emit(const proto::Message& m, const std::string& what) { commands_.push_back({m, what}); }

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


    static proto::Message command(proto::MsgType type) {
        proto::Message m{};
        m.type = type;
        return m;
    }
    // One CONFIGURE item or TRAJECTORY kind (proto/configure_items.hpp, proto/trajectory_items.hpp).
    template <class Item>
    void stage(const Item& item, const std::string& what) {
        proto::Message m = command(proto::MsgType::kConfigure);
        if (!proto::encode_item(item, N, &m.configure.params)) throw std::runtime_error(what + ": too many values");
        emit(m, "CONFIGURE " + what);
    }
    template <class Item>
    static proto::Message trajectory_message(const Item& item, const std::string& what) {
        proto::Message m = command(proto::MsgType::kTrajectory);
        if (!proto::encode_item(item, N, &m.trajectory.params)) throw std::runtime_error(what + ": too many values");
        return m;
    }
    template <class Item>
    void traj(const Item& item, const std::string& what) {
        emit(trajectory_message(item, what), "TRAJECTORY " + what);
    }
    // Per-joint wire values (raw Q16.16).
    void joints(const std::vector<double>& x, int32_t (&out)[proto::kMaxJoints]) const {
        for (int i = 0; i < N; ++i) out[i] = raw(x.at(static_cast<size_t>(i)));
    }
    void joints(const scenario::Gain& g, int32_t (&out)[proto::kMaxJoints]) const {
        for (int i = 0; i < N; ++i) out[i] = raw(g.at(static_cast<size_t>(i)));
    }
    template <class Item, class V>
    Item joint_item(const V& values) const {
        Item item{};
        joints(values, item.v);
        return item;
    }
    // One task gain for the three position axes.
    template <class Item>
    static Item position_gain(int32_t v) {
        Item item{};
        item.count = 3;
        for (int i = 0; i < 3; ++i) item.v[i] = v;
        return item;
    }
    template <class Item>
    static Item with_ticks(int32_t t) {
        Item item{};
        item.ticks = t;
        return item;
    }
    const scenario::Gain& gain(const char* name) const {
        const auto it = sc_.controller.gains.find(name);
        if (it == sc_.controller.gains.end())
            throw std::runtime_error("controller." + std::string(name) + " is required for " + sc_.controller.kind);
        return it->second;
    }

    // The scenario's supervisor limits (absent: the firmware's defaults).
    void supervisor(const model::ChainParams<double, N>& pd) {
        const scenario::SupervisorOptions& o = sc_.supervisor;
        const auto ticks = [&](double s) { return ticks_of(s, sc_.rate_hz); };
        if (o.velocity_limit)
            stage(joint_item<cfg::LimitVelocity>(*o.velocity_limit), "supervisor.velocity_limit");
        if (o.position_margin)  // < 0: off
            stage(cfg::LimitPositionMargin{*o.position_margin < 0 ? raw(-1) : raw(*o.position_margin)},
                  "supervisor.position_margin");
        if (o.following_error)
            stage(joint_item<cfg::LimitFollowing>(*o.following_error), "supervisor.following_error");
        if (o.task_following_error)
            stage(cfg::LimitTaskFollowing{raw(*o.task_following_error)}, "supervisor.task_following_error");
        if (o.saturation_s) stage(with_ticks<cfg::LimitSaturation>(ticks(*o.saturation_s)), "supervisor.saturation_s");
        if (o.encoder_jump) stage(joint_item<cfg::LimitEncoderJump>(*o.encoder_jump), "supervisor.encoder_jump");
        if (o.encoder_stuck_s) {
            cfg::LimitEncoderStuck x = with_ticks<cfg::LimitEncoderStuck>(ticks(*o.encoder_stuck_s));
            for (int i = 0; i < N; ++i) x.speed[i] = raw(pd.joints[i].qd_max / 20);  // the firmware's default speeds
            stage(x, "supervisor.encoder_stuck_s");
        }
        if (o.stop_decel) stage(joint_item<cfg::StopDecel>(*o.stop_decel), "supervisor.stop_decel");
        if (o.stop_timeout_s) stage(with_ticks<cfg::StopTimeout>(ticks(*o.stop_timeout_s)), "supervisor.stop_timeout_s");
        if (o.arithmetic) stage(cfg::ArithmeticMonitor{*o.arithmetic ? 1 : 0}, "supervisor.arithmetic");
        if (o.comm_timeout_s)
            stage(with_ticks<cfg::LimitCommTimeout>(ticks(*o.comm_timeout_s)), "supervisor.comm_timeout_s");
        if (o.stop_jerk) stage(joint_item<cfg::StopJerk>(*o.stop_jerk), "supervisor.stop_jerk");
    }

    // `commands:`: each sent before its tick of the run.
    void schedule() {
        for (const scenario::TimedCommand& c : sc_.commands) {
            const int64_t tick = ticks_of(c.at_s, sc_.rate_hz);
            const std::string at = " at " + std::to_string(c.at_s) + " s";
            proto::Message m{};
            std::string what;
            if (c.kind == scenario::TimedCommand::Kind::kStop) {
                m = command(proto::MsgType::kStop);
                m.stop.category = static_cast<uint8_t>(c.stop_category);
                what = "STOP " + std::to_string(c.stop_category);
            } else if (c.kind == scenario::TimedCommand::Kind::kJointMove) {
                trj::JointMove x{};
                x.profile = profile_index("scurve");
                x.duration_ticks = 0;
                joints(c.values, x.q1);
                move_limits(c.limits, x.limits);
                m = trajectory_message(x, "joint_move");
                what = "TRAJECTORY joint_move";
            } else {
                trj::JointVelocity x{};
                joints(c.values, x.v);
                move_limits(c.limits, x.limits);
                m = trajectory_message(x, "joint_velocity");
                what = "TRAJECTORY joint_velocity";
            }
            scheduled_.push_back({tick, {m, what + at}});
        }
    }

    void configure(const model::ChainParams<double, N>& pd) {
        // Sensing first: encoder resolution and the rate estimate.
        cfg::Encoders counts{};
        for (int i = 0; i < N; ++i) {
            const bool prismatic = pd.joints[i].type == model::JointType::kPrismatic;
            const int64_t c = prismatic ? sc_.plant.counts_per_m : sc_.plant.counts_per_rev;
            if (c <= 0 || c > 2147483647) throw std::runtime_error("plant.encoder: counts out of the int32 range");
            counts.v[i] = static_cast<int32_t>(c);
        }
        stage(counts, "encoders");
        stage(cfg::Sensors{sc_.sensors.kind == scenario::SensorKind::kIdeal ? 1 : 0, raw(sc_.sensors.cutoff_hz)},
              "sensors");
        stage(cfg::Telemetry{1}, "telemetry");
        supervisor(pd);

        const scenario::Controller& c = sc_.controller;
        const std::string& kind = c.kind;
        const app::ScenarioController* row = app::find_scenario_controller(kind.c_str());
        if (row == nullptr) throw std::runtime_error("controller kind '" + kind + "' is not supported by tauq sil");
        const app::ControllerKind ck = row->kind;
        int variant = row->variant, anti_windup = 1;
        task_ = app::is_task_space(ck);
        if (kind == "pid") {
            if (c.has("wn")) {
                pid_design(pd);
            } else {
                stage(joint_item<cfg::Kp>(gain("kp")), "kp");
                stage(joint_item<cfg::Ki>(c.has("ki") ? gain("ki") : scenario::Gain{{0}}), "ki");
                stage(joint_item<cfg::Kd>(c.has("kd") ? gain("kd") : scenario::Gain{{0}}), "kd");
                // kd on the error (kd (qd_d - qd), as the seeds write it): the PID differentiates the
                // measurement, so kd qd_d is fed forward.
                stage(joint_item<cfg::FfVel>(c.has("kd") ? gain("kd") : scenario::Gain{{0}}), "kd qd_d");
            }
        } else if (kind == "p" || kind == "pd" || kind == "pd_gravity") {
            stage(joint_item<cfg::Kp>(gain("kp")), "kp");
            stage(joint_item<cfg::Kd>(kind == "p" || !c.has("kd") ? scenario::Gain{{0}} : gain("kd")), "kd");
        } else if (kind == "computed_torque") {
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
                stage(joint_item<cfg::Kp>(kp), "kp");
                stage(joint_item<cfg::Kd>(kd), "kd");
            } else {
                stage(joint_item<cfg::Kp>(gain("kp")), "kp");
                stage(joint_item<cfg::Kd>(gain("kd")), "kd");
            }
        } else if (kind == "os_id" || kind == "impedance") {
            if (N != 3 && !(kind == "os_id" && N >= 6))
                throw std::runtime_error(kind + " runs on 3-joint arms" + (kind == "os_id" ? " or arms of 6+ joints" : ""));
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
            cfg::TaskKp kpr{};
            cfg::TaskKd kdr{};
            kpr.count = kdr.count = 6;
            for (size_t i = 0; i < 6; ++i) kpr.v[i] = raw(kp[i]), kdr.v[i] = raw(kd[i]);
            stage(kpr, "task kp");
            stage(kdr, "task kd");
            if (kind == "impedance") {
                cfg::TaskMd m{};
                for (size_t i = 0; i < 3; ++i) m.md[i] = raw(md.at(i < md.values.size() ? i : 0));
                stage(m, "md");
            } else {
                stage(cfg::TaskVmax{raw(c.has("vmax") ? gain("vmax").at(0) : 0)}, "vmax");
                stage(cfg::NullDamping{raw(c.has("kn") ? gain("kn").at(0) : 0)}, "kn");
            }
        } else if (kind == "clik" || kind == "js_id_ik") {
            variant = c.loop == "closed" || (c.loop.empty() && kind == "clik") ? 1 : 0;
            stage(joint_item<cfg::Kp>(gain("kp")), "kp");
            stage(joint_item<cfg::Kd>(gain("kd")), "kd");
            const double kpt = c.has("kp_task") ? gain("kp_task").at(0) : 0, kdt = c.has("kd_task") ? gain("kd_task").at(0) : 0;
            stage(position_gain<cfg::TaskKp>(raw(kpt)), "kp_task");
            stage(position_gain<cfg::TaskKd>(raw(kdt)), "kd_task");
            stage(cfg::NullDamping{raw(c.has("kn") ? gain("kn").at(0) : 0)}, "kn");
        } else if (kind.rfind("task_", 0) == 0) {
            stage(joint_item<cfg::Kp>(gain("kp")), "kp");
            stage(joint_item<cfg::Kd>(gain("kd")), "kd");
            const double k = gain("kp_task").at(0);
            stage(position_gain<cfg::TaskKp>(raw(k)), "kp_task");
            if (!c.rest.empty()) stage(joint_item<cfg::RestPose>(c.rest), "rest");
            stage(cfg::RestGain{raw(c.has("k_rest") ? gain("k_rest").at(0) : 1)}, "k_rest");
            stage(cfg::TaskAxes{static_cast<int32_t>(c.task_axes)}, "task_axes");
            // `lambda`: a constant damping (J J^T + lambda^2 1), as seed 003's dFact = lambda^2.
            if (c.has("lambda")) stage(cfg::TaskDamping{0, 0, raw(gain("lambda").at(0))}, "lambda");
        } else {
            throw std::runtime_error("controller kind '" + kind + "' is not supported by tauq sil");
        }
        friction(pd);
        stage(cfg::Controller{static_cast<int32_t>(ck), variant, anti_windup}, "controller " + kind);
    }

    // controller.friction (firmware/control/friction.hpp): model takes the
    // robot file's viscous and Coulomb friction (offset 0, the firmware's band).
    void friction(const model::ChainParams<double, N>& pd) {
        const scenario::FrictionSpec& f = sc_.controller.friction;
        if (f.mode == "off") return;
        std::vector<double> v = f.viscous, c = f.coulomb, o = f.offset, b = f.band;
        if (f.mode == "model") {
            v.clear(), c.clear();
            for (int i = 0; i < N; ++i) v.push_back(pd.joints[i].viscous), c.push_back(pd.joints[i].coulomb);
            o.assign(N, 0.0);
            b.assign(N, control::default_friction_band<double>());
        }
        cfg::Friction x{};
        x.on = 1;
        joints(v, x.viscous), joints(c, x.coulomb), joints(o, x.offset), joints(b, x.band);
        stage(x, "friction");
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
        stage(joint_item<cfg::Kp>(kp), "kp");
        stage(joint_item<cfg::Ki>(ki), "ki");
        stage(joint_item<cfg::Kd>(kd), "kd");
        stage(joint_item<cfg::FfVel>(ffv), "ff_vel");
        stage(joint_item<cfg::FfAcc>(ffa), "ff_acc");
    }

    static int profile_index(const std::string& p) {
        if (p == "trapezoid") return 0;
        if (p == "cubic") return 1;
        if (p == "quintic") return 2;
        if (p == "scurve") return 3;
        throw std::runtime_error("reference.profile '" + p + "' unknown");
    }
    void move_limits(const scenario::MoveLimits& l, trj::MoveLimits& out) const {
        // Absent limits: generous defaults (the duration sets the pace), each
        // inside the narrowest number format's range (Q11.20 holds +-2048).
        const scenario::Gain dv{{100}}, da{{1000}}, dj{{2000}};
        joints(l.vmax ? *l.vmax : dv, out.vmax);
        joints(l.amax ? *l.amax : da, out.amax);
        joints(l.jmax ? *l.jmax : dj, out.jmax);
    }

    void reference(const model::ChainParams<double, N>& pd) {
        const scenario::Reference& r = sc_.reference;
        const uint32_t rate = sc_.rate_hz;
        if (r.start_s > 0) traj(trj::StartDelay{ticks_of(r.start_s, rate)}, "start delay");
        switch (r.kind) {
            case scenario::ReferenceKind::kStep: {
                if (task_) {
                    if (!r.ee) throw std::runtime_error("reference.q: a task-space controller needs reference.ee");
                    ee_hold_ = *r.ee;
                    traj(trj::EeHold{{raw<20>((*r.ee)[0]), raw<20>((*r.ee)[1]), raw<20>((*r.ee)[2])}}, "step ee");
                    break;
                }
                step_target_ = r.ee ? solve_ik(pd, *r.ee, q0_, "reference.ee") : r.q;
                trj::Hold h{};
                joints(step_target_, h.q);
                traj(h, "step");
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
                trj::JointMove m{};
                m.profile = profile_index(r.profile);
                m.duration_ticks = r.duration_s ? ticks_of(*r.duration_s, rate) : 0;
                joints(r.q, m.q1);
                move_limits(r.limits, m.limits);
                traj(m, "joint_move");
                break;
            }
            case scenario::ReferenceKind::kWaypoints: {
                trj::WaypointsBegin b{};
                b.profile = profile_index(r.profile);
                b.start_hold_ticks = ticks_of(r.initial_hold_s, rate);
                move_limits(r.limits, b.limits);
                traj(b, "waypoints");
                for (const scenario::WaypointSpec& p : r.points) {
                    trj::Waypoint w{};
                    w.hold_ticks = ticks_of(p.hold_s, rate);
                    w.duration_ticks = p.duration_s ? ticks_of(*p.duration_s, rate) : 0;
                    joints(p.q, w.q);
                    traj(w, "waypoint");
                }
                traj(trj::WaypointsEnd{}, "waypoints end");
                break;
            }
            case scenario::ReferenceKind::kSinusoid: {
                trj::Sinusoid v{};
                const std::vector<double> zero(N, 0.0);
                joints(r.offset.empty() ? q0_ : r.offset, v.offset);
                joints(r.amplitude.empty() ? zero : r.amplitude, v.amplitude);
                joints(r.freq_hz.empty() ? zero : r.freq_hz, v.freq_hz);
                joints(r.phase.empty() ? zero : r.phase, v.phase);
                traj(v, "sinusoid");
                break;
            }
            case scenario::ReferenceKind::kFourier: {
                const int harmonics = static_cast<int>(r.fourier_a.front().size());
                const double w = 2 * M_PI / r.period_s;
                std::vector<double> offset = r.offset;
                if (offset.empty()) {  // from an IK-solved start: begin at q0
                    offset = q0_;
                    for (int i = 0; i < N; ++i)
                        for (int l = 0; l < harmonics; ++l)
                            offset[static_cast<size_t>(i)] += r.fourier_b[static_cast<size_t>(i)][static_cast<size_t>(l)] / (w * (l + 1));
                }
                trj::FourierBegin begin{};
                begin.period_ticks = ticks_of(r.period_s, rate);
                begin.harmonics = harmonics;
                joints(offset, begin.q0);
                traj(begin, "fourier");
                for (int l = 0; l < harmonics; ++l) {
                    trj::FourierHarmonic h{};
                    h.l = l;
                    for (int i = 0; i < N; ++i) {
                        const auto u = static_cast<size_t>(i), k = static_cast<size_t>(l);
                        h.a[i] = raw(r.fourier_a[u][k]), h.b[i] = raw(r.fourier_b[u][k]);
                    }
                    traj(h, "fourier harmonic " + std::to_string(l));
                }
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
        const trj::PathProfile pp{profile, duration, accel, raw(amax)};
        trj::Line line{};
        trj::Circle arc{};
        static_cast<trj::PathProfile&>(line) = pp;
        static_cast<trj::PathProfile&>(arc) = pp;
        traj::TrajError e;
        if (!circle) {
            const model::Vec3<double> to((*r.to)[0], (*r.to)[1], (*r.to)[2]);
            for (int i = 0; i < 3; ++i) line.to[i] = raw<20>(to(i));
            e = m.path.configure_line(p0, to);
        } else {
            const scenario::Vec3 c = r.centre ? *r.centre : scenario::Vec3{0, 0, 0};
            const scenario::Vec3 n = r.normal ? *r.normal : scenario::Vec3{1, 0, 0};
            arc.radius = raw<20>(r.centre ? 0.0 : *r.radius);
            for (int i = 0; i < 3; ++i) arc.centre[i] = raw<20>(c[static_cast<size_t>(i)]);
            for (int i = 0; i < 3; ++i) arc.normal[i] = raw<20>(n[static_cast<size_t>(i)]);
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
        if (circle) {
            traj(arc, "circle");
        } else {
            traj(line, "line");
        }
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
    model::ChainParams<double, N> pd_;
    bool task_ = false;
    std::optional<scenario::Vec3> ee_hold_;
    std::unique_ptr<traj::CartesianMove<double>> mirror_;
};

std::unique_ptr<Program> make_program(const Scenario& sc) {
    std::unique_ptr<Program> p;
    if (!with_dof(RobotDofs{}, sc.dof, [&](auto dof) { p = std::make_unique<ProgramN<decltype(dof)::value>>(sc); }))
        throw std::runtime_error("tauq runs robots of " + dof_list(RobotDofs{}) + " joints; " + sc.robot + " has " +
                                 std::to_string(sc.dof));
    return p;
}

}  // namespace

struct ScenarioProgram::Impl {
    const Scenario& sc;
    std::unique_ptr<Program> program;
};

ScenarioProgram::ScenarioProgram(const Scenario& sc) : impl_(new Impl{sc, make_program(sc)}) {}
ScenarioProgram::~ScenarioProgram() = default;

const std::vector<double>& ScenarioProgram::q0() const { return impl_->program->q0_; }
const std::vector<double>& ScenarioProgram::qd0() const { return impl_->program->qd0_; }
const std::vector<Command>& ScenarioProgram::commands() const { return impl_->program->commands_; }
const std::vector<ScheduledCommand>& ScenarioProgram::scheduled() const { return impl_->program->scheduled_; }
const std::vector<std::string>& ScenarioProgram::notes() const { return impl_->program->notes_; }

sil::TickRecord ScenarioProgram::record(int64_t k, const std::vector<double>& q, const std::vector<double>& qd,
                                        const proto::Telemetry& t) const {
    return impl_->program->record(k, q, qd, t);
}

sil::RunInfo ScenarioProgram::info(scenario::Scalar scalar, double wall_time_s, const std::string& final_state,
                                   uint64_t torque_saturation_ticks) const {
    const Scenario& sc = impl_->sc;
    const Program& p = *impl_->program;
    sil::RunInfo info;
    info.scenario = sc.name;
    info.robot = sc.robot;
    info.controller = sc.controller.kind + (sc.controller.variant.empty() ? "" : "/" + sc.controller.variant);
    info.scalar = scenario::scalar_name(scalar);
    info.duration_s = sc.duration_s;
    info.ticks = static_cast<uint64_t>(sc.ticks);
    info.plant_substeps = scenario::plant_substeps(sc.plant);
    info.wall_time_s = wall_time_s;
    info.step_reference = sc.reference.kind == scenario::ReferenceKind::kStep && !p.step_target_.empty();
    if (info.step_reference) {
        info.q_start = p.q0_;
        info.q_target = p.step_target_;
    }
    info.final_state = final_state;
    for (const scenario::Fault& f : sc.faults) {
        const int64_t k = std::llround(f.t_s * sc.rate_hz);
        if (info.fault_tick < 0 || k < info.fault_tick) info.fault_tick = k;
    }
    info.torque_saturation_ticks = torque_saturation_ticks;
    return info;
}

const char* error_text(uint8_t code) { return proto::error_name(static_cast<proto::Error>(code)); }

}  // namespace tauq::runner
