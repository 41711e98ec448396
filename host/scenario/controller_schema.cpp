// The `controller:` section: see controller_schema.hpp and
// docs/scenario-format.md (the table of kinds and gains).
#include "host/scenario/controller_schema.hpp"

#include "app/controller_kinds.hpp"
#include "host/scenario/joint_fields.hpp"

namespace tauq::scenario {
namespace {

// Gains are per joint (DOF entries) or per task axis (3, or 6 with
// orientation); one number always stands for every entry.
struct Reader {
    MapReader& r;
    Controller& c;
    size_t joints;
    size_t task;

    void read(const char* key, size_t n, double lo, bool strict, bool required) {
        const std::optional<Field> f = required ? std::optional<Field>(r.require(key)) : r.get(key);
        if (f) c.gains[key] = gain(*f, n, lo, strict);
    }
    void joint(const char* key, bool required = true) { read(key, joints, 0, false, required); }
    void axis(const char* key, bool required = true) { read(key, task, 0, false, required); }

    // Either explicit gains or a design from (wn, zeta) of size n; never both.
    void gains_or_design(size_t n, const std::vector<const char*>& needed, const std::vector<const char*>& optional) {
        const bool design = r.has("wn") || r.has("zeta");
        const bool explicit_gains = r.has(needed.front());
        if (design && explicit_gains) {
            Field at = *r.get(needed.front());
            at.fail(std::string("give either ") + needed.front() + "/" + needed.back() + " or wn/zeta, not both");
        }
        if (design) {
            read("wn", n, 0, true, true);
            read("zeta", n, 0, false, true);
            return;
        }
        if (!explicit_gains) {
            Field(r.self().node(), r.self().path() + "." + needed.front(), &r.self().file())
                .fail(std::string("missing required field (give ") + needed.front() + "/" + needed.back() +
                      ", or wn and zeta)");
        }
        for (const char* k : needed) read(k, n, 0, false, true);
        for (const char* k : optional) read(k, n, 0, false, false);
    }
};

void read_orientation(MapReader& r, Controller& c) {
    if (const auto f = r.get("orientation")) c.orientation = f->boolean();
}

// `task_axes: [x, z]`: the position axes a task-space kinematic controller
// controls (a planar arm has two), each at most once.
unsigned task_axes(const Field& f) {
    const std::vector<Field> items = f.items();
    if (items.empty() || items.size() > 3) f.fail("expected a list of 1 to 3 axes among x, y, z");
    unsigned mask = 0;
    for (const Field& item : items) {
        const std::string a = item.one_of({"x", "y", "z"});
        const unsigned bit = 1u << (a[0] - 'x');
        if (mask & bit) item.fail("axis '" + a + "' given twice");
        mask |= bit;
    }
    return mask;
}

// `friction: off | model | {viscous, coulomb, offset, band}` (the map's
// absent entries: 0, band the firmware's default 0.01 rad/s).
FrictionSpec read_friction(const Field& f, const plant::Chain& chain) {
    FrictionSpec s;
    const size_t n = static_cast<size_t>(chain.dof());
    if (f.is_scalar()) {
        s.mode = f.one_of({"off", "model"});
        return s;
    }
    MapReader m(f);
    s.mode = "values";
    s.viscous = std::vector<double>(n, 0.0);
    s.coulomb = s.viscous;
    s.offset = s.viscous;
    s.band = std::vector<double>(n, 0.01);
    if (const auto v = m.get("viscous")) s.viscous = joint_values_at_least(*v, chain, true, 0);
    if (const auto v = m.get("coulomb")) s.coulomb = joint_values_at_least(*v, chain, true, 0);
    if (const auto v = m.get("offset")) s.offset = joint_values(*v, chain, true);
    if (const auto v = m.get("band")) {
        s.band = joint_values(*v, chain, true);
        for (double b : s.band)
            if (!(b > 0)) v->fail("every band must be > 0 rad/s");
    }
    m.finish("controller.friction");
    return s;
}

}  // namespace

// The scenario names of app/controller_kinds.hpp's table.
const std::vector<std::string>& controller_kinds() {
    static const std::vector<std::string> kinds = [] {
        std::vector<std::string> v;
        for (const app::ScenarioController& c : app::kScenarioControllers) v.push_back(c.name);
        return v;
    }();
    return kinds;
}

Controller read_controller(const Field& f, const plant::Chain& chain) {
    MapReader r(f);
    Controller c;
    c.kind = r.require("kind").one_of(controller_kinds());
    const size_t n = static_cast<size_t>(chain.dof());
    if (c.kind == "os_id" || c.kind == "clik" || c.kind == "js_id_ik") read_orientation(r, c);
    // os_id is OpSpacePose (the pose) on 6 or more joints and OpSpace (the position) on 3
    // (firmware/app/controller_bank.hpp): a flag that says otherwise would be ignored.
    if (c.kind == "os_id" && c.orientation != (n >= 6)) {
        const auto at = r.get("orientation");
        const Field& where = at ? *at : r.self();
        where.fail(n >= 6 ? "os_id on a " + std::to_string(n) +
                                "-joint robot controls the end-effector pose: give orientation: true"
                          : "os_id on a " + std::to_string(n) +
                                "-joint robot controls the end-effector position only: orientation must be false");
    }
    // every kind but impedance compensates a friction model (firmware/app/controller_bank.hpp)
    if (c.kind != "impedance")
        if (const auto fr = r.get("friction")) c.friction = read_friction(*fr, chain);
    Reader g{r, c, n, c.orientation ? size_t{6} : size_t{3}};

    if (c.kind == "p") {
        g.joint("kp");
    } else if (c.kind == "pd" || c.kind == "pd_gravity") {
        g.joint("kp");
        g.joint("kd");
    } else if (c.kind == "pid") {
        g.gains_or_design(n, {"kp", "kd"}, {"ki"});
        if (const auto ff = r.get("feedforward")) c.feedforward = ff->boolean();
    } else if (c.kind == "computed_torque") {
        c.variant = "full";
        if (const auto v = r.get("variant")) c.variant = v->one_of({"full", "gravity", "decentralized"});
        g.gains_or_design(n, {"kp", "kd"}, {});
    } else if (c.kind == "clik" || c.kind == "js_id_ik") {
        c.loop = c.kind == "clik" ? "closed" : "open";
        if (const auto l = r.get("loop")) c.loop = l->one_of({"open", "closed"});
        g.gains_or_design(n, {"kp", "kd"}, {});
        // Closed-loop IK corrects the task error; open-loop IK has no task gains.
        if (c.loop == "closed") {
            g.axis("kp_task");
            g.axis("kd_task");
        }
    } else if (c.kind == "os_id") {
        g.gains_or_design(g.task, {"kp", "kd"}, {});
        g.read("kn", 1, 0, false, false);
        g.read("vmax", 1, 0, true, false);
    } else if (c.kind == "impedance") {
        g.read("md", g.task, 0, true, false);
        if (!c.has("md")) c.gains["md"] = Gain{{1.0}};
        g.gains_or_design(g.task, {"kp", "kd"}, {});
    } else {  // task_jt, task_pinv, task_dpinv, task_nullspace
        // Seed 003: q'_des from the task error, tracked by an inner joint PD (kp, kd).
        g.axis("kp_task");
        g.joint("kp", false);
        g.joint("kd", false);
        if (const auto axes = r.get("task_axes")) c.task_axes = task_axes(*axes);
        if (c.kind == "task_dpinv") g.read("lambda", 1, 0, true, true);
        if (c.kind == "task_nullspace") {
            g.read("lambda", 1, 0, false, false);
            c.rest = joint_positions(r.require("rest"), chain);
            g.joint("k_rest", false);
            if (!c.has("k_rest")) c.gains["k_rest"] = Gain{{1.0}};
        }
    }
    r.finish("controller kind '" + c.kind + "'");
    return c;
}

}  // namespace tauq::scenario
