// The `reference:` section: see reference_schema.hpp and docs/scenario-format.md.
#include "host/scenario/reference_schema.hpp"

#include <cmath>
#include <cstdio>

#include "host/scenario/joint_fields.hpp"

namespace tauq::scenario {
namespace {

const std::vector<std::string> kJointProfiles{"trapezoid", "cubic", "quintic", "scurve"};
const std::vector<std::string> kPathProfiles{"trapezoid", "cubic", "quintic"};

// vmax / amax / jmax of joint moves; without a duration the time law needs
// vmax and amax (and jmax for the S-curve) to find the minimum time.
void read_limits(MapReader& r, const plant::Chain& chain, Reference& ref, bool every_move_timed) {
    const size_t n = static_cast<size_t>(chain.dof());
    if (const auto f = r.get("vmax")) ref.limits.vmax = gain(*f, n, 0, true);
    if (const auto f = r.get("amax")) ref.limits.amax = gain(*f, n, 0, true);
    if (ref.profile == "scurve") {
        if (const auto f = r.get("jmax")) ref.limits.jmax = gain(*f, n, 0, true);
    }
    if (every_move_timed) return;
    const auto need = [&](const char* key, bool present) {
        if (!present) {
            Field(r.self().node(), r.self().path() + "." + key, &r.self().file())
                .fail("missing required field (a " + ref.profile + " move without duration_s needs vmax, amax" +
                      (ref.profile == "scurve" ? ", jmax)" : ")"));
        }
    };
    need("vmax", ref.limits.vmax.has_value());
    need("amax", ref.limits.amax.has_value());
    if (ref.profile == "scurve") need("jmax", ref.limits.jmax.has_value());
}

// Cartesian time law: duration, and for the trapezoid a blend time or a peak acceleration.
void read_path_timing(MapReader& r, Reference& ref) {
    if (const auto p = r.get("profile")) ref.profile = p->one_of(kPathProfiles);
    const Field d = r.require("duration_s");
    ref.duration_s = d.positive();
    if (ref.profile != "trapezoid") return;
    const std::optional<Field> blend = r.get("accel_time_s");
    const std::optional<Field> amax = r.get("amax");
    if (blend && amax) amax->fail("give either accel_time_s or amax, not both");
    if (blend) {
        ref.accel_time_s = blend->positive();
        if (*ref.accel_time_s > *ref.duration_s / 2) {
            blend->fail("must be at most half of duration_s (" + format_number(*ref.duration_s / 2) + " s), got " +
                        format_number(*ref.accel_time_s) + " s");
        }
    }
    if (amax) ref.amax = amax->positive();
}

void read_waypoints(MapReader& r, const plant::Chain& chain, Reference& ref) {
    if (const auto h = r.get("initial_hold_s")) ref.initial_hold_s = h->number_at_least(0);
    const Field list = r.require("points");
    const std::vector<Field> items = list.items();
    if (items.empty()) list.fail("expected at least one point, got an empty list");
    bool all_timed = true;
    for (const Field& item : items) {
        MapReader p(item);
        WaypointSpec w;
        w.q = joint_positions(p.require("q"), chain);
        if (const auto h = p.get("hold_s")) w.hold_s = h->number_at_least(0);
        if (const auto d = p.get("duration_s")) w.duration_s = d->positive();
        all_timed = all_timed && w.duration_s.has_value();
        p.finish("a waypoint");
        ref.points.push_back(w);
    }
    read_limits(r, chain, ref, all_timed);
}

void read_sinusoid(MapReader& r, const plant::Chain& chain, const std::vector<double>& initial_q, Reference& ref) {
    const size_t n = static_cast<size_t>(chain.dof());
    const Field amp = r.require("amplitude");
    ref.amplitude = joint_values(amp, chain, true);
    ref.freq_hz = joint_values_at_least(r.require("freq_hz"), chain, true, 0);
    ref.phase = std::vector<double>(n, 0.0);
    if (const auto p = r.get("phase")) ref.phase = joint_values(*p, chain, true);
    std::optional<Field> off = r.get("offset");
    if (off) ref.offset = joint_values(*off, chain, true);
    // Both extremes of every joint must lie inside its limits.
    const std::vector<double>& centre = off ? ref.offset : initial_q;
    if (centre.empty()) return;  // offset from an IK-solved start: checked by the runner
    for (const double sign : {1.0, -1.0}) {
        std::vector<double> q(n);
        for (size_t i = 0; i < n; ++i) q[i] = centre[i] + sign * std::fabs(ref.amplitude[i]);
        check_joint_limits(amp, chain, q);
    }
}

// fourier: period_s, a and b (a list per joint, one value per harmonic, the
// same count 1..6 for all), offset (default: the one that starts the series
// at the initial q). Every joint must stay inside its limits over a period
// (sampled at 4096 points, each with a margin of the largest speed times
// half their spacing; the firmware checks the same at 512 points).
void read_fourier(MapReader& r, const plant::Chain& chain, const std::vector<double>& initial_q, Reference& ref) {
    const size_t n = static_cast<size_t>(chain.dof());
    ref.period_s = r.require("period_s").positive();
    const double w = 2 * M_PI / ref.period_s;
    size_t harmonics = 0;
    const auto coefficients = [&](const char* key, std::vector<std::vector<double>>& out) {
        const Field f = r.require(key);
        const std::vector<Field> rows = f.items();
        if (rows.size() != n) f.fail("expected one list per joint (" + std::to_string(n) + "), got " + std::to_string(rows.size()));
        for (const Field& row : rows) {
            const std::vector<double> v = row.numbers(0);
            if (harmonics == 0) harmonics = v.size();
            if (v.size() != harmonics || v.size() > 6)
                row.fail("expected " + std::string(harmonics > 6 ? "1 to 6" : std::to_string(harmonics)) +
                         " coefficients (one per harmonic, the same count for every joint), got " + std::to_string(v.size()));
            out.push_back(v);
        }
    };
    coefficients("a", ref.fourier_a);
    coefficients("b", ref.fourier_b);
    std::optional<Field> off = r.get("offset");
    if (off) {
        ref.offset = joint_values(*off, chain, true);
    } else if (!initial_q.empty()) {
        ref.offset = initial_q;
        for (size_t i = 0; i < n; ++i)
            for (size_t l = 0; l < harmonics; ++l) ref.offset[i] += ref.fourier_b[i][l] / (w * static_cast<double>(l + 1));
    } else {
        return;  // from an IK-solved start: the runner checks
    }
    constexpr int kChecks = 4096;
    for (size_t i = 0; i < n; ++i) {
        double vmax = 0;
        for (size_t l = 0; l < harmonics; ++l) vmax += std::fabs(ref.fourier_a[i][l]) + std::fabs(ref.fourier_b[i][l]);
        const double margin = vmax * ref.period_s / (2 * kChecks);
        std::vector<double> q = ref.offset;
        for (int c = 0; c < kChecks; ++c) {
            const double t = ref.period_s * c / kChecks;
            double x = ref.offset[i];
            for (size_t l = 0; l < harmonics; ++l) {
                const double wl = w * static_cast<double>(l + 1);
                x += ref.fourier_a[i][l] / wl * std::sin(wl * t) - ref.fourier_b[i][l] / wl * std::cos(wl * t);
            }
            for (const double sign : {1.0, -1.0}) {
                q[i] = x + sign * margin;
                check_joint_limits(off ? *off : r.self(), chain, q);
            }
        }
    }
}

}  // namespace

Reference read_reference(const Field& f, const plant::Chain& chain, const std::vector<double>& initial_q,
                         double duration_s) {
    MapReader r(f);
    Reference ref;
    const std::string kind =
        r.require("kind").one_of({"step", "joint_move", "waypoints", "sinusoid", "fourier", "line", "circle"});
    if (const auto s = r.get("start_s")) {
        ref.start_s = s->number_at_least(0);
        if (ref.start_s >= duration_s) {
            s->fail("must be before the end of the run (duration_s " + format_number(duration_s) + " s), got " +
                    format_number(ref.start_s) + " s");
        }
    }
    if (kind == "step") {
        ref.kind = ReferenceKind::kStep;
        const std::optional<Field> q = r.get("q");
        const std::optional<Field> ee = r.get("ee");
        if (q && ee) ee->fail("give either q or ee, not both");
        if (!q && !ee) Field(f.node(), f.path() + ".q", &f.file()).fail("missing required field (give q or ee)");
        if (q) ref.q = joint_positions(*q, chain);
        if (ee) ref.ee = vec3(*ee);
    } else if (kind == "joint_move") {
        ref.kind = ReferenceKind::kJointMove;
        ref.q = joint_positions(r.require("to"), chain);
        if (const auto p = r.get("profile")) ref.profile = p->one_of(kJointProfiles);
        if (const auto d = r.get("duration_s")) ref.duration_s = d->positive();
        read_limits(r, chain, ref, ref.duration_s.has_value());
    } else if (kind == "waypoints") {
        ref.kind = ReferenceKind::kWaypoints;
        if (const auto p = r.get("profile")) ref.profile = p->one_of(kJointProfiles);
        read_waypoints(r, chain, ref);
    } else if (kind == "sinusoid") {
        ref.kind = ReferenceKind::kSinusoid;
        read_sinusoid(r, chain, initial_q, ref);
    } else if (kind == "fourier") {
        ref.kind = ReferenceKind::kFourier;
        read_fourier(r, chain, initial_q, ref);
    } else if (kind == "line") {
        ref.kind = ReferenceKind::kLine;
        if (const auto p = r.get("from")) ref.from = vec3(*p);
        ref.to = vec3(r.require("to"));
        read_path_timing(r, ref);
    } else {
        ref.kind = ReferenceKind::kCircle;
        if (const auto p = r.get("from")) ref.from = vec3(*p);
        const std::optional<Field> radius = r.get("radius");
        const std::optional<Field> centre = r.get("centre");
        if (radius && centre) centre->fail("give either radius (seed circle) or centre, not both");
        if (!radius && !centre) {
            Field(f.node(), f.path() + ".radius", &f.file()).fail("missing required field (give radius or centre)");
        }
        if (radius) ref.radius = radius->positive();
        if (centre) {
            ref.centre = vec3(*centre);
            if (const auto n = r.get("normal")) {
                ref.normal = vec3(*n);
                const Vec3& v = *ref.normal;
                if (std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) < 1e-9) n->fail("must not be the zero vector");
            }
        }
        read_path_timing(r, ref);
    }
    r.finish("reference kind '" + kind + "'");
    return ref;
}

}  // namespace tauq::scenario
