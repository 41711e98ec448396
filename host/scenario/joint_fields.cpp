// Robot-shaped fields: see joint_fields.hpp.
#include "host/scenario/joint_fields.hpp"

#include <cstdio>

namespace tauq::scenario {
namespace {

const char* unit(const plant::Chain& chain, size_t i) {
    return chain.joints[i].type == model::JointType::kPrismatic ? "m" : "rad";
}

std::string joint_label(const plant::Chain& chain, size_t i) {
    return "joint " + std::to_string(i + 1) + " (" + chain.joint_names[i] + ")";
}

}  // namespace

std::vector<double> joint_values(const Field& f, const plant::Chain& chain, bool broadcast) {
    const size_t n = static_cast<size_t>(chain.dof());
    if (broadcast && f.is_scalar()) return std::vector<double>(n, f.number());
    if (!f.is_sequence()) {
        f.fail("expected " + std::string(broadcast ? "a number or " : "") + "a list of " + std::to_string(n) +
               " numbers (one per joint of " + chain.name + "), got " + f.describe());
    }
    if (f.node().size() != n) {
        f.fail("expected " + std::to_string(n) + " values (one per joint of " + chain.name + "), got " +
               std::to_string(f.node().size()));
    }
    return f.numbers(n);
}

std::vector<double> joint_values_at_least(const Field& f, const plant::Chain& chain, bool broadcast, double lo) {
    const std::vector<double> v = joint_values(f, chain, broadcast);
    for (size_t i = 0; i < v.size(); ++i) {
        if (v[i] >= lo) continue;
        const Field at = f.is_sequence() ? f.items()[i] : f;
        at.fail(joint_label(chain, i) + ": must be at least " + format_number(lo) + ", got " + format_number(v[i]));
    }
    return v;
}

void check_joint_limits(const Field& f, const plant::Chain& chain, const std::vector<double>& q) {
    for (size_t i = 0; i < q.size() && i < chain.joints.size(); ++i) {
        const auto& j = chain.joints[i];
        if (q[i] >= j.q_min && q[i] <= j.q_max) continue;
        const Field at = f.is_sequence() && i < f.node().size() ? f.items()[i] : f;
        at.fail(joint_label(chain, i) + " = " + format_number(q[i]) + " " + unit(chain, i) +
                " is outside its limits [" + format_number(j.q_min) + ", " + format_number(j.q_max) + "] " +
                unit(chain, i));
    }
}

std::vector<double> joint_positions(const Field& f, const plant::Chain& chain) {
    const std::vector<double> q = joint_values(f, chain, false);
    check_joint_limits(f, chain, q);
    return q;
}

Vec3 vec3(const Field& f) {
    const std::vector<double> v = f.numbers(3);
    return {v[0], v[1], v[2]};
}

Gain gain(const Field& f, size_t n, double lo, bool strict) {
    Gain g;
    if (f.is_scalar()) {
        g.values = {f.number()};
    } else if (f.is_sequence()) {
        g.values = f.numbers(n);
    } else {
        f.fail("expected a number or a list of " + std::to_string(n) + " numbers, got " + f.describe());
    }
    for (size_t i = 0; i < g.values.size(); ++i) {
        const double v = g.values[i];
        if (strict ? v > lo : v >= lo) continue;
        const Field at = f.is_sequence() ? f.items()[i] : f;
        at.fail(std::string("must be ") + (strict ? "greater than " : "at least ") + format_number(lo) + ", got " +
                format_number(v));
    }
    return g;
}

}  // namespace tauq::scenario
