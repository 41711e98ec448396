// `tauq traj`: see traj_command.hpp.
#include "host/cli/traj_command.hpp"

// Before any Eigen header: the firmware's Eigen configuration.
#include "fx/eigen.hpp"
#include "fx/fixed.hpp"
#include "traj/cartesian_path.hpp"
#include "traj/joint_move.hpp"
#include "traj/profile.hpp"
#include "traj/state_move.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <vector>

#include "host/cli/input_error.hpp"
#include "host/cli/number_list.hpp"

namespace tauq::cli {
namespace {

using traj::ProfileKind;
using traj::Tick;
using traj::TrajError;

// ---------------------------------------------------------------------------
// Scalars: host doubles in, host doubles out.

template <typename S>
S to_s(double v) {
    if constexpr (fx::kIsFixed<S>) {
        return S::from_double(v);
    } else {
        return static_cast<S>(v);
    }
}

template <typename S>
double to_d(S v) {
    if constexpr (fx::kIsFixed<S>) {
        return v.to_double();
    } else {
        return static_cast<double>(v);
    }
}

// Calls f.template operator()<S>() with the scalar named by `name`.
template <typename F>
void with_scalar(const std::string& name, F&& f) {
    if (name == "double") {
        f(double{});
    } else if (name == "float") {
        f(float{});
    } else if (name == "fixed") {
        f(fx::q16{});
    } else {
        throw InputError("--scalar: '" + name + "' is not one of double, float, fixed");
    }
}

void check(TrajError e, const std::string& what) {
    if (e != TrajError::kOk) throw InputError(what + ": " + traj::error_name(e));
}

// ---------------------------------------------------------------------------
// Time: dt must be 1/rate for a whole rate in Hz, durations whole ticks.

uint32_t rate_of(double dt) {
    if (!(dt > 0)) throw InputError("--dt must be positive (s)");
    const double rate = std::round(1.0 / dt);
    if (rate < 1 || rate > 1e6 || std::fabs(rate * dt - 1.0) > 1e-9)
        throw InputError("--dt: " + std::to_string(dt) + " s is not 1/N s for a whole rate N in 1..1000000 Hz");
    return static_cast<uint32_t>(rate);
}

Tick ticks_of(const std::string& option, double seconds, uint32_t rate) {
    if (!(seconds > 0)) throw InputError(option + " must be positive (s)");
    const double k = std::round(seconds * rate);
    if (k > 2147483648.0) throw InputError(option + ": more than 2^31 ticks");
    if (std::fabs(k - seconds * rate) > 1e-6 * std::max(1.0, k))
        throw InputError(option + ": " + std::to_string(seconds) + " s is not a whole number of ticks of --dt");
    return static_cast<Tick>(k);
}

ProfileKind profile_kind(const std::string& option, const std::string& name, bool allow_scurve) {
    if (name == "trapezoid") return ProfileKind::kTrapezoid;
    if (name == "cubic") return ProfileKind::kCubic;
    if (name == "quintic") return ProfileKind::kQuintic;
    if (name == "scurve" && allow_scurve) return ProfileKind::kSCurve;
    throw InputError(option + ": '" + name + "' is not one of trapezoid, cubic, quintic" +
                     (allow_scurve ? ", scurve" : ""));
}

// A profile from a duration: trapezoid by acceleration time or (path) by amax.
template <typename S>
traj::Profile<S> profile_for(ProfileKind kind, const TrajOptions& o, uint32_t rate, double distance) {
    const Tick k = ticks_of("--duration", o.duration, rate);
    traj::Profile<S> p;
    if (kind == ProfileKind::kTrapezoid) {
        if (o.accel_time > 0 && o.amax_path > 0) throw InputError("give --accel-time or --amax, not both");
        if (o.amax_path > 0) {
            check(traj::plan_trapezoid_accel(to_s<S>(distance), to_s<S>(o.amax_path), rate, k, p), "trapezoid from --amax");
        } else {
            if (!(o.accel_time > 0)) throw InputError("the trapezoid needs --accel-time (s)" +
                                                      std::string(distance > 0 ? " or --amax (m/s^2)" : ""));
            check(p.set_trapezoid(k, ticks_of("--accel-time", o.accel_time, rate)), "trapezoid");
        }
    } else {
        if (o.accel_time > 0 || o.amax_path > 0) throw InputError("--accel-time and --amax apply to the trapezoid only");
        check(kind == ProfileKind::kCubic ? p.set_cubic(k) : p.set_quintic(k), "profile");
    }
    return p;
}

// Rows are built completely before anything is printed.
struct Csv {
    std::ostringstream text;
    void header(const std::vector<std::string>& names) {
        for (size_t i = 0; i < names.size(); ++i) text << (i ? "," : "") << names[i];
        text << '\n';
    }
    void row(double t, const std::vector<double>& values) {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%.9g", t);
        text << buf;
        for (double v : values) {
            std::snprintf(buf, sizeof buf, ",%.10g", v == 0 ? 0.0 : v);
            text << buf;
        }
        text << '\n';
    }
};

// ---------------------------------------------------------------------------

void run_profile(const TrajOptions& o, Csv& csv) {
    const uint32_t rate = rate_of(o.dt);
    const ProfileKind kind = profile_kind("--kind", o.kind, false);
    with_scalar(o.scalar, [&](auto zero) {
        using S = decltype(zero);
        const traj::Profile<S> p = profile_for<S>(kind, o, rate, 0);
        csv.header({"t", "s", "sd", "sdd"});
        for (Tick k = 0; k <= p.duration(); ++k) {
            const traj::AbscissaSample<S> a = p.sample(k);
            csv.row(static_cast<double>(k) / rate,
                    {to_d(a.s), to_d(traj::rate1(a, S(1), rate)), to_d(traj::rate2(a, S(1), rate))});
        }
    });
}

// t,q1..qN,qd1..qdN,qdd1..qddN of every tick of a joint move (any generator with duration() and sample()).
template <typename S, int N, typename Move>
void joint_csv(const Move& m, uint32_t rate, Csv& csv) {
    std::vector<std::string> names{"t"};
    for (const char* prefix : {"q", "qd", "qdd"})
        for (int i = 1; i <= N; ++i) names.push_back(prefix + std::to_string(i));
    csv.header(names);
    std::vector<double> values(3 * N);
    for (Tick k = 0; k <= m.duration(); ++k) {
        const traj::JointSample<S, N> s = m.sample(k);
        for (int i = 0; i < N; ++i) {
            values[i] = to_d(s.q(i));
            values[N + i] = to_d(s.qd(i));
            values[2 * N + i] = to_d(s.qdd(i));
        }
        csv.row(static_cast<double>(k) / rate, values);
    }
}

template <typename S, int N>
void joint_rows(const TrajOptions& o, uint32_t rate, ProfileKind kind, const std::vector<double>& from,
                const std::vector<double>& to, const std::vector<double>& v, const std::vector<double>& a,
                const std::vector<double>& j, Csv& csv) {
    model::VecN<S, N> q0, q1;
    traj::JointLimits<S, N> lim;
    for (int i = 0; i < N; ++i) {
        const size_t k = static_cast<size_t>(i);
        q0(i) = to_s<S>(from[k]);
        q1(i) = to_s<S>(to[k]);
        lim.v[i] = to_s<S>(v[k]);
        lim.a[i] = to_s<S>(a[k]);
        lim.j[i] = to_s<S>(j[k]);
    }
    const Tick duration = o.duration > 0 ? ticks_of("--duration", o.duration, rate) : 0;
    traj::JointMove<S, N> m;
    check(m.configure(q0, q1, lim, kind, rate, duration), "joint move");
    joint_csv<S, N>(m, rate, csv);
}

enum class Sign { kPositive, kNegative, kAny };

// Per-joint values: one per joint, or one for all; `fallback` for each joint when not given.
std::vector<double> per_joint(const std::string& option, const std::string& text, size_t n, bool required,
                              Sign sign = Sign::kPositive, double fallback = 1.0) {
    std::vector<double> v = parse_number_list(option, text);
    if (v.empty() && !required) return std::vector<double>(n, fallback);
    if (v.empty()) throw InputError(option + " is required here (one value per joint, or one for all)");
    if (v.size() == 1) v.assign(n, v[0]);
    if (v.size() != n)
        throw InputError(option + " expects 1 or " + std::to_string(n) + " values (one per joint), got " +
                         std::to_string(v.size()));
    for (double x : v) {
        if (sign == Sign::kPositive && !(x > 0)) throw InputError(option + ": limits must be positive");
        if (sign == Sign::kNegative && !(x < 0)) throw InputError(option + ": lower limits must be negative");
    }
    return v;
}

// The boundary states and limits of a move from any state, in doubles.
struct StateInputs {
    std::vector<double> from, to, from_vel, from_acc, to_vel, to_acc, vmax, vmin, amax, amin, jmax;
};

template <typename S, int N>
void state_rows(const StateInputs& in, uint32_t rate, Csv& csv) {
    traj::KinState<S> x0[N], xf[N];
    traj::JerkLimits<S> lim[N];
    for (int i = 0; i < N; ++i) {
        const size_t k = static_cast<size_t>(i);
        x0[i] = {to_s<S>(in.from[k]), to_s<S>(in.from_vel[k]), to_s<S>(in.from_acc[k])};
        xf[i] = {to_s<S>(in.to[k]), to_s<S>(in.to_vel[k]), to_s<S>(in.to_acc[k])};
        lim[i] = {to_s<S>(in.vmax[k]), to_s<S>(in.vmin[k]), to_s<S>(in.amax[k]), to_s<S>(in.amin[k]),
                  to_s<S>(in.jmax[k])};
        if (in.to_vel[k] > in.vmax[k] || in.to_vel[k] < in.vmin[k])
            throw InputError("--to-vel: joint " + std::to_string(i + 1) + " target velocity outside [--vmin, --vmax]");
        if (in.to_acc[k] > in.amax[k] || in.to_acc[k] < in.amin[k])
            throw InputError("--to-acc: joint " + std::to_string(i + 1) +
                             " target acceleration outside [--amin, --amax]");
    }
    traj::StateMove<S, N> m;
    check(m.configure(x0, xf, lim, rate), "joint move from any state");
    joint_csv<S, N>(m, rate, csv);
}

bool any_state_option(const TrajOptions& o) {
    return !o.from_vel.empty() || !o.from_acc.empty() || !o.to_vel.empty() || !o.to_acc.empty() || !o.vmin.empty() ||
           !o.amin.empty();
}

void run_state_joint(const TrajOptions& o, uint32_t rate, size_t n, Csv& csv) {
    if (o.duration > 0) throw InputError("--duration does not apply to a move from any state (it takes minimum time)");
    StateInputs in;
    in.from = parse_number_list("--from", o.from);
    in.to = parse_number_list("--to", o.to);
    in.vmax = per_joint("--vmax", o.vmax, n, true);
    in.amax = per_joint("--amax", o.amax, n, true);
    in.jmax = per_joint("--jmax", o.jmax, n, true);
    in.vmin = per_joint("--vmin", o.vmin, n, false, Sign::kNegative, 0);
    in.amin = per_joint("--amin", o.amin, n, false, Sign::kNegative, 0);
    for (size_t i = 0; i < n; ++i) {
        if (o.vmin.empty()) in.vmin[i] = -in.vmax[i];
        if (o.amin.empty()) in.amin[i] = -in.amax[i];
    }
    in.from_vel = per_joint("--from-vel", o.from_vel, n, false, Sign::kAny, 0);
    in.from_acc = per_joint("--from-acc", o.from_acc, n, false, Sign::kAny, 0);
    in.to_vel = per_joint("--to-vel", o.to_vel, n, false, Sign::kAny, 0);
    in.to_acc = per_joint("--to-acc", o.to_acc, n, false, Sign::kAny, 0);
    with_scalar(o.scalar, [&](auto zero) {
        using S = decltype(zero);
        switch (n) {
            case 1: state_rows<S, 1>(in, rate, csv); break;
            case 2: state_rows<S, 2>(in, rate, csv); break;
            case 3: state_rows<S, 3>(in, rate, csv); break;
            case 4: state_rows<S, 4>(in, rate, csv); break;
            case 5: state_rows<S, 5>(in, rate, csv); break;
            case 6: state_rows<S, 6>(in, rate, csv); break;
            default: state_rows<S, 7>(in, rate, csv); break;
        }
    });
}

void run_joint(const TrajOptions& o, Csv& csv) {
    const uint32_t rate = rate_of(o.dt);
    const ProfileKind kind = profile_kind("--kind", o.kind, true);
    const std::vector<double> from = parse_number_list("--from", o.from), to = parse_number_list("--to", o.to);
    if (from.empty()) throw InputError("--from: joint positions are required (comma-separated, rad or m)");
    if (to.size() != from.size())
        throw InputError("--to expects " + std::to_string(from.size()) + " values like --from, got " +
                         std::to_string(to.size()));
    const size_t n = from.size();
    if (n > 7) throw InputError("--from: at most 7 joints, got " + std::to_string(n));
    if (any_state_option(o)) {
        if (kind != ProfileKind::kSCurve)
            throw InputError("--from-vel, --from-acc, --to-vel, --to-acc, --vmin and --amin apply to --kind scurve only");
        run_state_joint(o, rate, n, csv);
        return;
    }
    const std::vector<double> v = per_joint("--vmax", o.vmax, n, true), a = per_joint("--amax", o.amax, n, true);
    const std::vector<double> j = per_joint("--jmax", o.jmax, n, kind == ProfileKind::kSCurve);
    with_scalar(o.scalar, [&](auto zero) {
        using S = decltype(zero);
        switch (n) {
            case 1: joint_rows<S, 1>(o, rate, kind, from, to, v, a, j, csv); break;
            case 2: joint_rows<S, 2>(o, rate, kind, from, to, v, a, j, csv); break;
            case 3: joint_rows<S, 3>(o, rate, kind, from, to, v, a, j, csv); break;
            case 4: joint_rows<S, 4>(o, rate, kind, from, to, v, a, j, csv); break;
            case 5: joint_rows<S, 5>(o, rate, kind, from, to, v, a, j, csv); break;
            case 6: joint_rows<S, 6>(o, rate, kind, from, to, v, a, j, csv); break;
            default: joint_rows<S, 7>(o, rate, kind, from, to, v, a, j, csv); break;
        }
    });
}

std::vector<double> point(const std::string& option, const std::string& text, bool required) {
    const std::vector<double> p = parse_number_list(option, text);
    if (p.empty() && !required) return p;
    if (p.size() != 3) throw InputError(option + " expects 3 values x,y,z (m), got " + std::to_string(p.size()));
    return p;
}

void run_path(const TrajOptions& o, Csv& csv) {
    const uint32_t rate = rate_of(o.dt);
    const ProfileKind kind = profile_kind("--profile", o.profile, false);
    if (o.kind != "line" && o.kind != "circle") throw InputError("--kind: '" + o.kind + "' is not one of line, circle");
    const bool line = o.kind == "line";
    const std::vector<double> from = point("--from", o.from, true);
    const std::vector<double> to = point("--to", o.to, line);
    const std::vector<double> centre = point("--center", o.center, false), normal = point("--normal", o.normal, false);
    if (line && (!centre.empty() || !normal.empty() || o.radius != 0))
        throw InputError("--center, --normal and --radius apply to the circle only");
    if (!line && !to.empty()) throw InputError("--to applies to the line only");
    if (!line && centre.empty() && !normal.empty()) throw InputError("--normal needs --center");
    if (!line && centre.empty() && !(o.radius > 0)) throw InputError("the circle needs --radius r > 0 (m) or --center");
    with_scalar(o.scalar, [&](auto zero) {
        using S = decltype(zero);
        using V = model::Vec3<S>;
        const auto vec = [](const std::vector<double>& p) { return V(to_s<S>(p[0]), to_s<S>(p[1]), to_s<S>(p[2])); };
        traj::CartesianMove<S> m;
        m.rate_hz = rate;
        if (line) {
            check(m.path.configure_line(vec(from), vec(to)), "line");
        } else if (centre.empty()) {
            check(m.path.configure_circle(vec(from), to_s<S>(o.radius)), "circle");
        } else {
            const V n = normal.empty() ? V(S(1), S(0), S(0)) : vec(normal);
            check(m.path.configure_circle(vec(from), vec(centre), n), "circle");
            if (o.radius > 0 && std::fabs(to_d(m.path.radius()) - o.radius) > 1e-6 * std::max(1.0, o.radius))
                throw InputError("--radius " + std::to_string(o.radius) + " m disagrees with |from - center| = " +
                                 std::to_string(to_d(m.path.radius())) + " m");
        }
        m.profile = profile_for<S>(kind, o, rate, to_d(m.path.length()));
        csv.header({"t", "s", "x", "y", "z", "vx", "vy", "vz", "ax", "ay", "az"});
        for (Tick k = 0; k <= m.duration(); ++k) {
            const traj::CartesianSample<S> c = m.sample(k);
            csv.row(static_cast<double>(k) / rate,
                    {to_d(m.profile.sample(k).s), to_d(c.p(0)), to_d(c.p(1)), to_d(c.p(2)), to_d(c.v(0)), to_d(c.v(1)),
                     to_d(c.v(2)), to_d(c.a(0)), to_d(c.a(1)), to_d(c.a(2))});
        }
    });
}

}  // namespace

void run_traj(const TrajOptions& options, std::ostream& out) {
    Csv csv;
    if (options.form == "profile") {
        run_profile(options, csv);
    } else if (options.form == "joint") {
        run_joint(options, csv);
    } else if (options.form == "path") {
        run_path(options, csv);
    } else {
        throw InputError("unknown form '" + options.form + "' (profile, joint, path)");
    }
    out << csv.text.str();
}

void add_traj_command(CLI::App& app) {
    CLI::App* traj = app.add_subcommand(
        "traj", "Sample the firmware's trajectory generators; CSV on stdout (SI units, rad, one row per tick)");
    traj->require_subcommand(1);
    auto opts = std::make_shared<TrajOptions>();
    const auto common = [opts](CLI::App* sub) {
        sub->add_option("--dt", opts->dt, "sample period = control period, s (1/N for a whole rate N Hz)")
            ->capture_default_str();
        sub->add_option("--scalar", opts->scalar, "double, float or fixed (Q16.16: what the firmware computes)")
            ->capture_default_str();
    };

    CLI::App* profile = traj->add_subcommand("profile", "s(t) in [0, 1] and its derivatives: columns t,s,sd,sdd");
    profile->add_option("--kind", opts->kind, "trapezoid, cubic or quintic")->required();
    profile->add_option("--duration", opts->duration, "duration tf, s")->required();
    profile->add_option("--accel-time", opts->accel_time, "trapezoid: acceleration time tc in (0, tf/2], s");
    common(profile);

    CLI::App* joint = traj->add_subcommand(
        "joint", "synchronized joint move, minimum time under the limits or stretched to --duration: "
                 "columns t,q1..qN,qd1..qdN,qdd1..qddN");
    joint->add_option("--from", opts->from, "start positions q1,...,qN (rad or m)")->required();
    joint->add_option("--to", opts->to, "target positions, as many as --from")->required();
    joint->add_option("--kind", opts->kind, "trapezoid, cubic, quintic or scurve")->required();
    joint->add_option("--vmax", opts->vmax, "velocity limits (one per joint, or one for all), rad/s")->required();
    joint->add_option("--amax", opts->amax, "acceleration limits, rad/s^2")->required();
    joint->add_option("--jmax", opts->jmax, "jerk limits (scurve), rad/s^3");
    joint->add_option("--duration", opts->duration, "duration, s (default: minimum time)");
    joint->add_option("--from-vel", opts->from_vel, "scurve from any state: start velocities, rad/s (default 0)");
    joint->add_option("--from-acc", opts->from_acc, "scurve from any state: start accelerations, rad/s^2 (default 0)");
    joint->add_option("--to-vel", opts->to_vel, "scurve from any state: target velocities, rad/s (default 0)");
    joint->add_option("--to-acc", opts->to_acc, "scurve from any state: target accelerations, rad/s^2 (default 0)");
    joint->add_option("--vmin", opts->vmin, "scurve from any state: lower velocity limits (< 0), rad/s (default -vmax)");
    joint->add_option("--amin", opts->amin,
                      "scurve from any state: lower acceleration limits (< 0), rad/s^2 (default -amax)");
    common(joint);

    CLI::App* path = traj->add_subcommand(
        "path", "end-effector line or circle driven by s(t): columns t,s,x,y,z,vx,vy,vz,ax,ay,az");
    path->add_option("--kind", opts->kind, "line or circle")->required();
    path->add_option("--from", opts->from, "start point x,y,z, m")->required();
    path->add_option("--to", opts->to, "line: end point x,y,z, m");
    path->add_option("--radius", opts->radius, "circle radius, m (default centre: from + r y, in the y-z plane)");
    path->add_option("--center", opts->center, "circle centre x,y,z, m");
    path->add_option("--normal", opts->normal, "circle axis x,y,z (right-handed; default x)");
    path->add_option("--profile", opts->profile, "trapezoid, cubic or quintic")->capture_default_str();
    path->add_option("--duration", opts->duration, "duration, s")->required();
    path->add_option("--accel-time", opts->accel_time, "trapezoid: acceleration time, s");
    path->add_option("--amax", opts->amax_path, "trapezoid: peak acceleration along the path, m/s^2");
    common(path);

    for (CLI::App* sub : {profile, joint, path}) {
        sub->callback([opts, sub] {
            opts->form = sub->get_name();
            run_traj(*opts, std::cout);
        });
    }
}

}  // namespace tauq::cli
