// URDF -> Chain: parse with urdfdom, walk base -> ee, fold fixed joints,
// merge rigidly attached links, validate. Plain 3×3 arithmetic (no Eigen):
// the loader must not depend on the firmware's Eigen configuration.
#include "plant/urdf_chain.hpp"

#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <sstream>
#include <system_error>
#include <utility>

#include "plant/mat3.hpp"

namespace tauq::plant {
namespace {

using namespace mat3;  // NOLINT: local arithmetic helpers

// R I Rᵀ, made exactly symmetric (rounding would leave it a few ulp off).
Mat3 rotate_tensor(const Mat3& r, const Mat3& tensor) {
    Mat3 out = mul(r, mul(tensor, transpose(r)));
    for (int i = 0; i < 3; ++i)
        for (int j = i + 1; j < 3; ++j) out[i][j] = out[j][i] = 0.5 * (out[i][j] + out[j][i]);
    return out;
}

// A child frame in its parent frame.
struct Pose {
    Mat3 rot = kIdentity;
    Vec3 xyz{};
};

Pose compose(const Pose& a, const Pose& b) { return {mul(a.rot, b.rot), add(a.xyz, mul(a.rot, b.xyz))}; }

// urdfdom keeps rpy as a quaternion (x, y, z, w).
Pose to_pose(const urdf::Pose& p) {
    double x = p.rotation.x, y = p.rotation.y, z = p.rotation.z, w = p.rotation.w;
    const double n = std::sqrt(x * x + y * y + z * z + w * w);
    Pose out;
    out.xyz = {p.position.x, p.position.y, p.position.z};
    if (!(n > 0)) return out;  // urdfdom never builds a zero quaternion; keep identity
    x /= n, y /= n, z /= n, w /= n;
    out.rot = Mat3{{{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                    {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                    {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}}};
    return out;
}

// Eigenvalues of a symmetric 3×3, ascending, by cyclic Jacobi rotations:
// accurate to a few ulp of the largest one even for repeated eigenvalues
// (the closed form via acos loses half the digits there, and the triangle
// inequality of a thin rod sits exactly on that edge).
Vec3 eigenvalues_symmetric(Mat3 a) {
    constexpr int kPairs[3][2] = {{0, 1}, {0, 2}, {1, 2}};
    for (int sweep = 0; sweep < 32; ++sweep) {
        const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
        const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
        if (off <= 1e-36 * diag || off == 0) break;
        for (const auto& pq : kPairs) {
            const int p = pq[0], q = pq[1];
            if (a[p][q] == 0) continue;
            const double theta = (a[q][q] - a[p][p]) / (2 * a[p][q]);
            // The smaller root of t² + 2θt − 1 = 0; for huge θ, t ≈ 1/(2θ).
            const double t = std::fabs(theta) > 1e150
                                 ? 0.5 / theta
                                 : (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1));
            const double c = 1 / std::sqrt(t * t + 1), s = t * c;
            Mat3 j = kIdentity;
            j[p][p] = c, j[q][q] = c, j[p][q] = s, j[q][p] = -s;
            a = mul(transpose(j), mul(a, j));
        }
    }
    Vec3 d{a[0][0], a[1][1], a[2][2]};
    std::sort(d.begin(), d.end());
    return d;
}

bool finite(const Vec3& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }
bool finite(const Mat3& m) { return finite(m[0]) && finite(m[1]) && finite(m[2]); }

std::string num(double x) {
    std::ostringstream s;
    s << std::setprecision(12) << x;
    return s.str();
}

std::string vec(const Vec3& v) { return num(v[0]) + " " + num(v[1]) + " " + num(v[2]); }

// Empty if the tensor is a physical one. `strict`: positive definite (a
// moving link as a whole); else semidefinite (a point mass is a valid part).
std::string inertia_problem(const Mat3& inertia, bool strict) {
    if (!finite(inertia)) return "inertia is not finite";
    const Vec3 l = eigenvalues_symmetric(inertia);
    const double tol = 1e-12 * std::max({std::fabs(l[0]), std::fabs(l[1]), std::fabs(l[2])});
    const std::string moments = "principal moments " + num(l[0]) + ", " + num(l[1]) + ", " + num(l[2]) + " kg·m²";
    if (strict ? !(l[0] > tol) : l[0] < -tol) {
        return std::string("inertia is not positive ") + (strict ? "definite" : "semidefinite") + " (" + moments + ")";
    }
    // Sorted ascending, only the smallest pair can fail: l0 + l1 >= l2.
    if (l[0] + l[1] < l[2] - tol) return moments + " violate the triangle inequality";
    return {};
}

// One rigid part of a moving link, in that link's frame.
struct Body {
    std::string link;
    double mass;
    Vec3 com;
    Mat3 inertia;  // about com
};

class Loader {
public:
    Loader(std::string path, std::string text, const urdf::ModelInterface& model)
        : path_(std::move(path)), model_(model), text_(std::move(text)) {}

    Chain run(const std::string& base_name, const std::string& ee_name) {
        check_connected();
        const urdf::LinkConstSharedPtr base = base_name.empty() ? model_.getRoot() : find_link(base_name, "base");
        const urdf::LinkConstSharedPtr ee = ee_name.empty() ? single_leaf(base) : find_link(ee_name, "ee");
        base_ = base->name;
        ee_ = ee->name;

        Chain chain;
        chain.name = model_.getName();
        chain.base_link = base_;
        chain.ee_link = ee_;

        const std::vector<urdf::JointConstSharedPtr> path = path_to(ee);
        Pose acc;  // current link in the last moving link's frame (or the base's)
        bool moving = false;
        std::string moving_link;
        std::vector<Body> bodies;  // parts of the current moving link
        for (size_t i = 0; i < path.size(); ++i) {
            const urdf::Joint& joint = *path[i];
            const urdf::Link& child = *model_.getLink(joint.child_link_name);
            const urdf::Joint* next = i + 1 < path.size() ? path[i + 1].get() : nullptr;
            if (joint.type == urdf::Joint::FIXED) {
                acc = compose(acc, to_pose(joint.parent_to_joint_origin_transform));
                if (moving) absorb(child, acc, next, bodies);
                continue;
            }
            if (moving) finish_link(moving_link, bodies, chain.joints.back());
            if (chain.dof() == kMaxJoints) {
                fail_joint(joint.name, "more than " + std::to_string(kMaxJoints) + " movable joints between '" + base_ +
                                           "' and '" + ee_ + "'");
            }
            chain.joints.push_back(movable_joint(joint, compose(acc, to_pose(joint.parent_to_joint_origin_transform))));
            chain.joint_names.push_back(joint.name);
            acc = Pose{};
            moving = true;
            moving_link = child.name;
            bodies.clear();
            absorb(child, acc, next, bodies);
        }
        if (!moving) fail("no movable joint between base link '" + base_ + "' and ee link '" + ee_ + "'");
        finish_link(moving_link, bodies, chain.joints.back());

        for (int r = 0; r < 3; ++r) {
            chain.ee_xyz[r] = acc.xyz[static_cast<size_t>(r)];
            for (int c = 0; c < 3; ++c) chain.ee_rot[r][c] = acc.rot[static_cast<size_t>(r)][static_cast<size_t>(c)];
        }
        return chain;
    }

private:
    // Every link must hang off the root. urdfdom does not detect kinematic
    // loops (ros/urdfdom#154): joints closing a loop apart from the root chain
    // would otherwise be ignored without a word.
    void check_connected() const {
        std::vector<urdf::LinkSharedPtr> links;
        model_.getLinks(links);
        const urdf::LinkConstSharedPtr root = model_.getRoot();
        for (const urdf::LinkSharedPtr& link : links) {
            urdf::LinkConstSharedPtr at = link;
            for (size_t steps = 0; at && at != root && steps <= links.size(); ++steps) at = at->getParent();
            if (at != root) fail_link(link->name, "not connected to the root link '" + root->name + "' (a kinematic loop?)");
        }
    }
    [[noreturn]] void fail(const std::string& what) const { throw ModelError(path_ + ": " + what); }
    [[noreturn]] void fail_link(const std::string& link, const std::string& what) const {
        fail_at(line_of("link", link), "link '" + link + "': " + what);
    }
    [[noreturn]] void fail_joint(const std::string& joint, const std::string& what) const {
        fail_at(line_of("joint", joint), "joint '" + joint + "': " + what);
    }
    [[noreturn]] void fail_at(size_t line, const std::string& what) const {
        if (line == 0) fail(what);
        throw ModelError(path_ + ":" + std::to_string(line) + ": " + what);
    }
    // urdfdom keeps no positions: the line of the element's opening tag
    // <tag ... name="NAME" ...> in the file's text (0: not found).
    size_t line_of(const char* tag, const std::string& name) const {
        const std::string open = std::string("<") + tag;
        for (size_t at = text_.find(open); at != std::string::npos; at = text_.find(open, at + 1)) {
            const size_t end = text_.find('>', at);
            if (end == std::string::npos) break;
            const char after = text_[at + open.size()];
            if (after != ' ' && after != '\t' && after != '\n' && after != '\r') continue;  // e.g. <linkage
            const std::string element = text_.substr(at, end - at);
            if (element.find("name=\"" + name + "\"") == std::string::npos &&
                element.find("name='" + name + "'") == std::string::npos)
                continue;
            return static_cast<size_t>(std::count(text_.begin(), text_.begin() + static_cast<std::ptrdiff_t>(at), '\n')) + 1;
        }
        return 0;
    }

    urdf::LinkConstSharedPtr find_link(const std::string& name, const char* role) const {
        urdf::LinkConstSharedPtr link = model_.getLink(name);
        if (!link) fail(std::string("no link named '") + name + "' (requested as the " + role + " link)");
        return link;
    }

    // Default ee: follow the only child down to the leaf.
    urdf::LinkConstSharedPtr single_leaf(urdf::LinkConstSharedPtr link) const {
        while (!link->child_links.empty()) {
            if (link->child_links.size() > 1) {
                std::string children;
                for (const auto& c : link->child_links) children += (children.empty() ? "'" : ", '") + c->name + "'";
                fail_link(link->name,
                          "the tree branches here (children " + children + "): not a single chain; name the ee link");
            }
            link = link->child_links.front();
        }
        return link;
    }

    // The joints from base_ down to ee, in that order.
    std::vector<urdf::JointConstSharedPtr> path_to(urdf::LinkConstSharedPtr link) const {
        std::vector<urdf::JointConstSharedPtr> path;
        while (link->name != base_) {
            if (!link->parent_joint) fail_link(ee_, "is not below the base link '" + base_ + "'");
            path.push_back(link->parent_joint);
            link = link->getParent();
        }
        std::reverse(path.begin(), path.end());
        return path;
    }

    // Adds `link` (at `pose` in the moving link's frame) and everything
    // rigidly attached to it, except the chain's own next joint `skip`.
    void absorb(const urdf::Link& link, const Pose& pose, const urdf::Joint* skip, std::vector<Body>& bodies) const {
        if (link.inertial) bodies.push_back(body_of(link, pose));
        for (const auto& joint : link.child_joints) {
            if (joint.get() == skip) continue;
            if (joint->type != urdf::Joint::FIXED) {
                fail_link(link.name, "movable joint '" + joint->name + "' branches off the chain '" + base_ + "' -> '" +
                                         ee_ + "' here: not a serial chain (its moving mass would be lost)");
            }
            absorb(*model_.getLink(joint->child_link_name),
                   compose(pose, to_pose(joint->parent_to_joint_origin_transform)), nullptr, bodies);
        }
    }

    Body body_of(const urdf::Link& link, const Pose& pose) const {
        const urdf::Inertial& in = *link.inertial;
        if (!std::isfinite(in.mass) || in.mass < 0)
            fail_link(link.name, "mass must be >= 0 (got " + num(in.mass) + ")");
        const Mat3 tensor{{{in.ixx, in.ixy, in.ixz}, {in.ixy, in.iyy, in.iyz}, {in.ixz, in.iyz, in.izz}}};
        const std::string problem = inertia_problem(tensor, false);
        if (!problem.empty()) fail_link(link.name, problem);
        const Pose origin = to_pose(in.origin);
        const Vec3 com = add(pose.xyz, mul(pose.rot, origin.xyz));
        if (!finite(com)) fail_link(link.name, "inertial origin is not finite");
        return {link.name, in.mass, com, rotate_tensor(mul(pose.rot, origin.rot), tensor)};
    }

    // Merges the parts of a moving link (COM-weighted, parallel-axis theorem)
    // into its joint's inertial fields.
    void finish_link(const std::string& link, const std::vector<Body>& bodies,
                     tauq::model::JointParams<double>& joint) const {
        std::string parts;
        for (const Body& b : bodies) {
            if (b.link != link) parts += " '" + b.link + "'";
        }
        const std::string label =
            "link '" + link + "'" + (parts.empty() ? "" : " (with rigidly attached" + parts + ")");
        const size_t line = line_of("link", link);
        if (bodies.empty()) fail_at(line, label + ": a moving link needs an <inertial> with mass > 0 (none given)");
        double mass = 0;
        Vec3 moment{};
        for (const Body& b : bodies) {
            mass += b.mass;
            moment = add(moment, scale(b.mass, b.com));
        }
        if (!(mass > 0)) fail_at(line, label + ": a moving link needs mass > 0 (got " + num(mass) + ")");
        const Vec3 com = scale(1 / mass, moment);
        Mat3 inertia{};
        for (const Body& b : bodies) {
            const Vec3 d = sub(b.com, com);
            const double d2 = dot(d, d);
            for (size_t i = 0; i < 3; ++i)
                for (size_t j = 0; j < 3; ++j)
                    inertia[i][j] += b.inertia[i][j] + b.mass * ((i == j ? d2 : 0.0) - d[i] * d[j]);
        }
        const std::string problem = inertia_problem(inertia, true);
        if (!problem.empty()) fail_at(line, label + ": " + problem);
        joint.mass = mass;
        for (size_t i = 0; i < 3; ++i) {
            joint.com[i] = com[i];
            for (size_t j = 0; j < 3; ++j) joint.inertia[i][j] = inertia[i][j];
        }
    }

    // Type, origin, axis, limits and friction of a movable joint; the
    // inertial fields are filled by finish_link.
    tauq::model::JointParams<double> movable_joint(const urdf::Joint& j, const Pose& origin) const {
        tauq::model::JointParams<double> p{};
        switch (j.type) {
            case urdf::Joint::REVOLUTE:
            case urdf::Joint::CONTINUOUS: p.type = tauq::model::JointType::kRevolute; break;
            case urdf::Joint::PRISMATIC: p.type = tauq::model::JointType::kPrismatic; break;
            case urdf::Joint::FLOATING: fail_joint(j.name, "unsupported joint type 'floating'");
            case urdf::Joint::PLANAR: fail_joint(j.name, "unsupported joint type 'planar'");
            default: fail_joint(j.name, "unsupported joint type");
        }
        if (j.mimic) fail_joint(j.name, "mimic joints are not supported");
        if (!finite(origin.xyz) || !finite(origin.rot)) fail_joint(j.name, "origin is not finite");

        const Vec3 axis{j.axis.x, j.axis.y, j.axis.z};
        const double norm = std::sqrt(dot(axis, axis));
        if (!std::isfinite(norm) || !(norm > 1e-12))
            fail_joint(j.name, "axis must be a non-zero vector (got " + vec(axis) + ")");

        // urdfdom already refuses revolute / prismatic joints without <limit>.
        if (!j.limits) fail_joint(j.name, "needs <limit effort=\"..\" velocity=\"..\"/> (continuous joints too)");
        const urdf::JointLimits& lim = *j.limits;
        if (j.type == urdf::Joint::CONTINUOUS) {
            p.q_min = -kContinuousLimit;
            p.q_max = kContinuousLimit;
        } else {
            if (!(lim.lower < lim.upper) || !std::isfinite(lim.lower) || !std::isfinite(lim.upper)) {
                fail_joint(j.name, "position limits must be finite with lower < upper (got lower " + num(lim.lower) +
                                       ", upper " + num(lim.upper) + ")");
            }
            p.q_min = lim.lower;
            p.q_max = lim.upper;
        }
        if (!(lim.effort > 0) || !std::isfinite(lim.effort)) {
            fail_joint(j.name, "effort limit must be > 0 (got " + num(lim.effort) + ")");
        }
        if (!(lim.velocity > 0) || !std::isfinite(lim.velocity)) {
            fail_joint(j.name, "velocity limit must be > 0 (got " + num(lim.velocity) + ")");
        }
        p.tau_max = lim.effort;
        p.qd_max = lim.velocity;

        if (j.dynamics) {
            if (!(j.dynamics->damping >= 0) || !std::isfinite(j.dynamics->damping)) {
                fail_joint(j.name, "damping must be >= 0 (got " + num(j.dynamics->damping) + ")");
            }
            if (!(j.dynamics->friction >= 0) || !std::isfinite(j.dynamics->friction)) {
                fail_joint(j.name, "friction must be >= 0 (got " + num(j.dynamics->friction) + ")");
            }
            p.viscous = j.dynamics->damping;
            p.coulomb = j.dynamics->friction;
        }

        for (size_t r = 0; r < 3; ++r) {
            p.xyz[r] = origin.xyz[r];
            p.axis[r] = axis[r] / norm;
            for (size_t c = 0; c < 3; ++c) p.rot[r][c] = origin.rot[r][c];
        }
        return p;
    }

    std::string path_;
    const urdf::ModelInterface& model_;
    std::string base_, ee_;
    std::string text_;  // the file, for line numbers
};

// Offset of the first byte that is not well-formed UTF-8 text (RFC 3629; a NUL
// counts as not text), or npos. urdfdom's tinyxml 2.6.2 steps over a character
// by its lead byte's length without looking for the end: a truncated character
// at the end of the file makes it read past its buffer (found by fuzz_urdf).
size_t first_non_utf8(const std::string& s) {
    for (size_t i = 0; i < s.size();) {
        const unsigned char c = static_cast<unsigned char>(s[i]);
        if (c == 0) return i;
        if (c < 0x80) {
            ++i;
            continue;
        }
        // Continuation bytes after the lead byte, and the first one's range
        // (which excludes overlong forms, surrogates and code points > U+10FFFF).
        size_t more = 0;
        unsigned lo = 0x80, hi = 0xBF;
        if (c >= 0xC2 && c <= 0xDF) {
            more = 1;
        } else if (c >= 0xE0 && c <= 0xEF) {
            more = 2;
            if (c == 0xE0) lo = 0xA0;
            if (c == 0xED) hi = 0x9F;
        } else if (c >= 0xF0 && c <= 0xF4) {
            more = 3;
            if (c == 0xF0) lo = 0x90;
            if (c == 0xF4) hi = 0x8F;
        } else {
            return i;
        }
        if (i + more >= s.size()) return i;
        for (size_t k = 1; k <= more; ++k) {
            const unsigned b = static_cast<unsigned char>(s[i + k]);
            if (b < lo || b > hi) return i;
            lo = 0x80, hi = 0xBF;
        }
        i += more + 1;
    }
    return std::string::npos;
}

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ModelError(path + ": cannot open the file");
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const size_t bad = first_non_utf8(text);
    if (bad != std::string::npos) {
        const size_t newline = bad == 0 ? std::string::npos : text.rfind('\n', bad - 1);
        const size_t column = bad - (newline == std::string::npos ? 0 : newline + 1) + 1;
        const size_t line = static_cast<size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(bad), '\n')) + 1;
        std::ostringstream byte;
        byte << "0x" << std::hex << std::uppercase << std::setw(2) << std::setfill('0')
             << static_cast<unsigned>(static_cast<unsigned char>(text[bad]));
        throw ModelError(path + ":" + std::to_string(line) + ": column " + std::to_string(column) + ": byte " +
                         byte.str() + (text[bad] == 0 ? " (NUL)" : "") + " is not UTF-8 text (a URDF is UTF-8 XML)");
    }
    return text;
}

}  // namespace

Chain load_chain(const std::string& urdf_path, const std::string& base_link, const std::string& ee_link) {
    std::error_code ec;
    if (!std::filesystem::exists(urdf_path, ec)) throw ModelError(urdf_path + ": no such file");
    if (!std::filesystem::is_regular_file(urdf_path, ec)) throw ModelError(urdf_path + ": not a regular file");
    std::string text = read_text(urdf_path);
    urdf::ModelInterfaceSharedPtr model;
    try {
        model = urdf::parseURDF(text);
    } catch (const std::exception& e) {
        throw ModelError(urdf_path + ": not a valid URDF (" + e.what() + ")");
    }
    // urdfdom has already said why on stderr (console_bridge).
    if (!model) throw ModelError(urdf_path + ": not a valid URDF (see urdfdom's message above)");
    return Loader(urdf_path, std::move(text), *model).run(base_link, ee_link);
}

}  // namespace tauq::plant
