#include "host/runner/scenario_program.hpp"

// Before any Eigen header: the firmware's Eigen configuration.
#include "fx/eigen.hpp"
#include "app/commands.hpp"
#include "control/friction.hpp"
#include "control/gain_design.hpp"
#include "model/ik.hpp"
#include "model/kinematics.hpp"
#include "model/params_convert.hpp"
#include "proto/error.hpp"
#include "traj/cartesian_path.hpp"

#include <cmath>
#include <optional>
#include <stdexcept>

#include "plant/urdf_chain.hpp"

namespace tauq::runner {
namespace {

using app::ConfigItem;
using app::TrajItem;
using scenario::Scenario;

int32_t raw(double v) {
    const double r = std::round(v * 65536.0);
    if (!(std::fabs(r) < 2147483647.0)) throw std::runtime_error("value " + std::to_string(v) + " does not fit Q16.16");
    return static_cast<int32_t>(r);
}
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
};

template <int N>
class ProgramN final : public Program {
public:
    explicit ProgramN(const Scenario& sc) : sc_(sc), pd_(plant::to_params<N>(sc.chain)) {
        initial_q(pd_);
        configure(pd_);
        reference(pd_);
        emit(command(proto::MsgType::kStart), "START");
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
            r.q_des[j] = t.q_des[i] / 65536.0;
            r.qd_des[j] = t.qd_des[i] / 65536.0;
            r.tau[j] = t.tau[i] / 65536.0;
            r.tau_raw[j] = t.tau[i];
        }
        r.e_norm = t.e_norm / 65536.0;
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
    static proto::Message block(proto::MsgType type, uint8_t kind, const std::vector<int32_t>& values) {
        proto::Message m = command(type);
        proto::ParamBlock& b = type == proto::MsgType::kConfigure ? m.configure.params : m.trajectory.params;
        if (values.size() > proto::kMaxParams) throw std::runtime_error("too many parameters in one block");
        b.kind = kind;
        b.count = static_cast<uint8_t>(values.size());
        for (size_t i = 0; i < values.size(); ++i) b.values[i] = values[i];
        return m;
    }

    void stage(ConfigItem item, const std::vector<int32_t>& v, const char* name) {
        emit(block(proto::MsgType::kConfigure, static_cast<uint8_t>(item), v), std::string("CONFIGURE ") + name);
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

    // The scenario's supervisor limits (absent: the firmware's defaults).
    void supervisor(const model::ChainParams<double, N>& pd) {
        const scenario::SupervisorOptions& o = sc_.supervisor;
        const auto ticks = [&](double s) { return ticks_of(s, sc_.rate_hz); };
        if (o.velocity_limit) stage(ConfigItem::kLimitVelocity, per_joint(*o.velocity_limit), "supervisor.velocity_limit");
        if (o.position_margin)
            stage(ConfigItem::kLimitPositionMargin, {*o.position_margin < 0 ? -65536 : raw(*o.position_margin)},
                  "supervisor.position_margin");
        if (o.following_error)
            stage(ConfigItem::kLimitFollowing, per_joint(*o.following_error), "supervisor.following_error");
        if (o.task_following_error)
            stage(ConfigItem::kLimitTaskFollowing, {raw(*o.task_following_error)}, "supervisor.task_following_error");
        if (o.saturation_s) stage(ConfigItem::kLimitSaturation, {ticks(*o.saturation_s)}, "supervisor.saturation_s");
        if (o.encoder_jump) stage(ConfigItem::kLimitEncoderJump, per_joint(*o.encoder_jump), "supervisor.encoder_jump");
        if (o.encoder_stuck_s) {
            std::vector<int32_t> v{ticks(*o.encoder_stuck_s)};  // with the firmware's default speeds: v / 20
            for (int i = 0; i < N; ++i) v.push_back(raw(pd.joints[i].qd_max / 20));
            stage(ConfigItem::kLimitEncoderStuck, v, "supervisor.encoder_stuck_s");
        }
        if (o.stop_decel) stage(ConfigItem::kStopDecel, per_joint(*o.stop_decel), "supervisor.stop_decel");
        if (o.stop_timeout_s) stage(ConfigItem::kStopTimeout, {ticks(*o.stop_timeout_s)}, "supervisor.stop_timeout_s");
        if (o.arithmetic) stage(ConfigItem::kArithmeticMonitor, {*o.arithmetic ? 1 : 0}, "supervisor.arithmetic");
        if (o.comm_timeout_s) stage(ConfigItem::kLimitCommTimeout, {ticks(*o.comm_timeout_s)}, "supervisor.comm_timeout_s");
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
        supervisor(pd);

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
                // kd on the error (kd (qd_d - qd), as the seeds write it): the PID differentiates the
                // measurement, so kd qd_d is fed forward.
                stage(ConfigItem::kFfVel, per_joint(c.has("kd") ? gain("kd") : scenario::Gain{{0}}), "kd qd_d");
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
        friction(pd);
        emit(block(proto::MsgType::kConfigure, static_cast<uint8_t>(ConfigItem::kController), {int32_t(ck), variant, anti_windup}),
             "CONFIGURE controller " + kind);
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
        std::vector<int32_t> x;
        for (const std::vector<double>* p : {&v, &c, &o, &b}) {
            const std::vector<int32_t> r = per_joint(*p);
            x.insert(x.end(), r.begin(), r.end());
        }
        stage(ConfigItem::kFriction, x, "friction");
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
        emit(block(proto::MsgType::kTrajectory, static_cast<uint8_t>(item), v), std::string("TRAJECTORY ") + name);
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
                traj(TrajItem::kFourierBegin, {ticks_of(r.period_s, rate), harmonics}, "fourier");
                for (int i = 0; i < N; ++i) {
                    const auto u = static_cast<size_t>(i);
                    std::vector<int32_t> v = {i, raw(offset[u])};
                    for (double a : r.fourier_a[u]) v.push_back(raw(a));
                    for (double b : r.fourier_b[u]) v.push_back(raw(b));
                    traj(TrajItem::kFourierJoint, v, "fourier joint");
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
    model::ChainParams<double, N> pd_;
    bool task_ = false;
    std::optional<scenario::Vec3> ee_hold_;
    std::unique_ptr<traj::CartesianMove<double>> mirror_;
};

std::unique_ptr<Program> make_program(const Scenario& sc) {
    switch (sc.dof) {
        case 2: return std::make_unique<ProgramN<2>>(sc);
        case 3: return std::make_unique<ProgramN<3>>(sc);
        case 4: return std::make_unique<ProgramN<4>>(sc);
        case 7: return std::make_unique<ProgramN<7>>(sc);
        default: throw std::runtime_error("tauq runs robots of 2, 3, 4 or 7 joints; " + sc.robot + " has " +
                                          std::to_string(sc.dof));
    }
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
    info.plant_substeps = sc.plant.substeps;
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

const char* error_text(uint8_t code) {
    switch (static_cast<proto::Error>(code)) {
        case proto::Error::kBadState: return "bad state";
        case proto::Error::kBadValue: return "bad value";
        case proto::Error::kUnknownKind: return "unknown kind";
        case proto::Error::kBadPayload: return "bad payload";
        case proto::Error::kBusy: return "busy";
        case proto::Error::kStaleSample: return "stale sample";
        case proto::Error::kOverrun: return "frame overrun";
        case proto::Error::kCobsCode:
        case proto::Error::kCobsZero:
        case proto::Error::kNonCanonical: return "bad COBS";
        case proto::Error::kTruncated: return "truncated frame";
        case proto::Error::kBadCrc: return "bad CRC";
        case proto::Error::kWrongVersion: return "wrong version";
        case proto::Error::kWrongLength: return "wrong length";
        case proto::Error::kUnknownType: return "unknown type";
        default: return "protocol error";
    }
}

}  // namespace tauq::runner
