// URDF text of a chain: see urdf_writer.hpp.
#include "host/identify/urdf_writer.hpp"

#include <cmath>
#include <cstdio>

namespace tauq::identify {
namespace {

std::string num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v == 0 ? 0.0 : v);  // no "-0"
    return buf;
}

std::string vec(const double (&v)[3]) { return num(v[0]) + " " + num(v[1]) + " " + num(v[2]); }

// URDF rpy of a rotation R = Rz(yaw) Ry(pitch) Rx(roll).
std::string rpy(const double (&r)[3][3]) {
    const double pitch = std::atan2(-r[2][0], std::hypot(r[0][0], r[1][0]));
    double roll, yaw;
    if (std::hypot(r[0][0], r[1][0]) > 1e-12) {
        roll = std::atan2(r[2][1], r[2][2]);
        yaw = std::atan2(r[1][0], r[0][0]);
    } else {  // gimbal lock: put the whole turn in roll
        roll = std::atan2(-r[1][2], r[1][1]);
        yaw = 0;
    }
    return num(roll) + " " + num(pitch) + " " + num(yaw);
}

std::string xml_escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '&') out += "&amp;";
        else if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '"') out += "&quot;";
        else if (c == '-' && !out.empty() && out.back() == '-') out += " -";  // no "--" inside a comment
        else out += c;
    }
    return out;
}

}  // namespace

std::string urdf_text(const plant::Chain& chain, const std::string& robot_name, const std::string& comment) {
    std::string s = "<?xml version=\"1.0\"?>\n";
    if (!comment.empty()) s += "<!-- " + xml_escape(comment) + " -->\n";
    s += "<robot name=\"" + xml_escape(robot_name) + "\">\n";
    const std::string base = chain.base_link.empty() ? "base" : chain.base_link;
    s += "  <link name=\"" + xml_escape(base) + "\"/>\n";
    std::string parent = base;
    for (int i = 0; i < chain.dof(); ++i) {
        const model::JointParams<double>& j = chain.joints[static_cast<size_t>(i)];
        const std::string link = "link" + std::to_string(i + 1);
        const std::string& jname = chain.joint_names[static_cast<size_t>(i)];
        s += "  <link name=\"" + link + "\">\n    <inertial>\n";
        s += "      <origin xyz=\"" + vec(j.com) + "\" rpy=\"0 0 0\"/>\n";
        s += "      <mass value=\"" + num(j.mass) + "\"/>\n";
        s += "      <inertia ixx=\"" + num(j.inertia[0][0]) + "\" ixy=\"" + num(j.inertia[0][1]) + "\" ixz=\"" +
             num(j.inertia[0][2]) + "\" iyy=\"" + num(j.inertia[1][1]) + "\" iyz=\"" + num(j.inertia[1][2]) +
             "\" izz=\"" + num(j.inertia[2][2]) + "\"/>\n";
        s += "    </inertial>\n  </link>\n";
        const bool prismatic = j.type == model::JointType::kPrismatic;
        const bool continuous = !prismatic && j.q_min <= -plant::kContinuousLimit && j.q_max >= plant::kContinuousLimit;
        s += "  <joint name=\"" + xml_escape(jname) + "\" type=\"" +
             (prismatic ? "prismatic" : (continuous ? "continuous" : "revolute")) + "\">\n";
        s += "    <parent link=\"" + xml_escape(parent) + "\"/>\n    <child link=\"" + link + "\"/>\n";
        s += "    <origin xyz=\"" + vec(j.xyz) + "\" rpy=\"" + rpy(j.rot) + "\"/>\n";
        s += "    <axis xyz=\"" + vec(j.axis) + "\"/>\n";
        s += "    <limit lower=\"" + num(j.q_min) + "\" upper=\"" + num(j.q_max) + "\" effort=\"" + num(j.tau_max) +
             "\" velocity=\"" + num(j.qd_max) + "\"/>\n";
        s += "    <dynamics damping=\"" + num(j.viscous) + "\" friction=\"" + num(j.coulomb) + "\"/>\n";
        s += "  </joint>\n";
        parent = link;
    }
    s += "  <link name=\"ee\"/>\n";
    s += "  <joint name=\"ee_fixed\" type=\"fixed\">\n    <parent link=\"" + parent + "\"/>\n    <child link=\"ee\"/>\n";
    s += "    <origin xyz=\"" + vec(chain.ee_xyz) + "\" rpy=\"" + rpy(chain.ee_rot) + "\"/>\n  </joint>\n";
    s += "</robot>\n";
    return s;
}

}  // namespace tauq::identify
