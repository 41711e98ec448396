// plant.robot and plant.perturb: see plant_mismatch.hpp.
#include "host/scenario/plant_mismatch.hpp"

#include <cmath>
#include <stdexcept>

#include "host/scenario/joint_fields.hpp"

namespace tauq::scenario {
namespace {

const char* joint_type_name(model::JointType t) { return t == model::JointType::kPrismatic ? "prismatic" : "revolute"; }

// The plant's robot must move like the firmware's: same joints, same kinds.
void check_same_joints(const Field& f, const plant::Chain& model, const plant::Chain& body) {
    if (body.dof() != model.dof()) {
        f.fail("robot '" + body.name + "' has " + std::to_string(body.dof()) + " movable joints, the scenario's robot '" +
               model.name + "' " + std::to_string(model.dof()) + "; the plant must have the firmware's joints");
    }
    for (size_t i = 0; i < model.joints.size(); ++i) {
        if (body.joints[i].type == model.joints[i].type) continue;
        f.fail("joint " + std::to_string(i + 1) + " is " + joint_type_name(body.joints[i].type) + " in '" + body.name +
               "' but " + joint_type_name(model.joints[i].type) + " in the scenario's robot '" + model.name + "'");
    }
}

// One value > 0 for every link, or one per link.
std::vector<double> link_scales(const Field& f, const plant::Chain& chain) {
    const size_t n = static_cast<size_t>(chain.dof());
    if (f.is_sequence() && f.node().size() != n)
        f.fail("expected " + std::to_string(n) + " values (one per link of " + chain.name + "), got " +
               std::to_string(f.node().size()));
    const Gain g = gain(f, n, 0, true);
    std::vector<double> out(n);
    for (size_t i = 0; i < n; ++i) out[i] = g.at(i);
    return out;
}

// One [x, y, z] per link (m, in the link's frame).
std::vector<std::array<double, 3>> link_offsets(const Field& f, const plant::Chain& chain) {
    const size_t n = static_cast<size_t>(chain.dof());
    if (!f.is_sequence() || f.node().size() != n)
        f.fail("expected a list of " + std::to_string(n) + " [x, y, z] offsets (m, one per link of " + chain.name +
               "), got " + (f.is_sequence() ? std::to_string(f.node().size()) + " entries" : f.describe()));
    std::vector<std::array<double, 3>> out;
    for (const Field& item : f.items()) {
        const Vec3 v = vec3(item);
        out.push_back({v[0], v[1], v[2]});
    }
    return out;
}

// Friction added to plant.friction: any sign, but the sum stays >= 0.
void add_friction(const Field& f, const plant::Chain& chain, const char* what, std::vector<double>& total) {
    const std::vector<double> extra = joint_values(f, chain, true);
    for (size_t i = 0; i < extra.size(); ++i) {
        total[i] += extra[i];
        if (total[i] >= 0) continue;
        const Field at = f.is_sequence() ? f.items()[i] : f;
        at.fail("joint " + std::to_string(i + 1) + ": plant.friction." + what + " + this is " +
                format_number(total[i]) + ", friction must stay >= 0");
    }
}

}  // namespace

void read_plant_mismatch(MapReader& plant, const plant::Chain& chain, const std::string& display_name,
                         const LoadOptions& options, PlantOptions& p) {
    if (const auto r = plant.get("robot")) {
        p.robot = r->string();
        p.body = load_robot(*r, p.robot, display_name, options, p.urdf_path);
        check_same_joints(*r, chain, *p.body);
    }
    const plant::Chain& body = p.body ? *p.body : chain;
    const auto f = plant.get("perturb");
    if (!f) return;
    MapReader m(*f);
    if (const auto v = m.get("mass_scale")) p.perturb.mass_scale = link_scales(*v, body);
    if (const auto v = m.get("inertia_scale")) p.perturb.inertia_scale = link_scales(*v, body);
    if (const auto v = m.get("com_offset")) p.perturb.com_offset = link_offsets(*v, body);
    if (const auto v = m.get("viscous")) add_friction(*v, body, "viscous", p.viscous);
    if (const auto v = m.get("coulomb")) add_friction(*v, body, "coulomb", p.coulomb);
    m.finish("plant.perturb");
}

}  // namespace tauq::scenario
