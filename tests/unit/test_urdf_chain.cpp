// The URDF loader: every JointParams field of a small chain, fixed-joint
// folding and inertia merging against hand-computed numbers, rotated
// inertias, each validation error (naming the file and the link / joint),
// to_params<N>, the KDL oracle's own FK / RNE against closed forms, and the
// project's plant/robots/*.urdf. Host code: built with exceptions.
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>  // mkstemp (POSIX)
#include <initializer_list>
#include <string>

#include "plant/urdf_chain.hpp"
#include "support/cmocka.hpp"
#include "support/kdl_chain.hpp"

namespace {

namespace plant = tauq::plant;
using tauq::model::JointParams;
using tauq::model::JointType;

constexpr double kPi = 3.14159265358979323846;
constexpr double kTol = 1e-12;

#define ASSERT_NEAR(a, b, tol) assert_near_at((a), (b), (tol), #a, __FILE__, __LINE__)

void assert_near_at(double a, double b, double tol, const char* expr, const char* file, int line) {
    if (!(std::fabs(a - b) <= tol)) {
        print_error("%s = %.17g, expected %.17g (tol %g)\n", expr, a, b, tol);
        _fail(file, line);
    }
}

void assert_mat_near(const double (&m)[3][3], const double (&e)[3][3], double tol) {
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) ASSERT_NEAR(m[r][c], e[r][c], tol);
}

void assert_vec_near(const double (&v)[3], double x, double y, double z, double tol) {
    ASSERT_NEAR(v[0], x, tol);
    ASSERT_NEAR(v[1], y, tol);
    ASSERT_NEAR(v[2], z, tol);
}

// A URDF string in a mkstemp file, removed again at scope exit.
class TempUrdf {
public:
    explicit TempUrdf(const std::string& xml) {
        char name[] = "/tmp/tauq_urdf_XXXXXX";
        const int fd = mkstemp(name);
        assert_true(fd >= 0);
        path_ = name;
        FILE* f = fdopen(fd, "w");
        assert_non_null(f);
        assert_int_equal(std::fwrite(xml.data(), 1, xml.size(), f), xml.size());
        assert_int_equal(std::fclose(f), 0);
    }
    ~TempUrdf() { std::remove(path_.c_str()); }
    TempUrdf(const TempUrdf&) = delete;
    TempUrdf& operator=(const TempUrdf&) = delete;
    const std::string& path() const { return path_; }

private:
    std::string path_;
};

// --- URDF building blocks ---------------------------------------------------

std::string robot(const std::string& body) {
    return "<?xml version=\"1.0\"?>\n<robot name=\"test\">\n" + body + "</robot>\n";
}

std::string inertial(
    const std::string& mass, const std::string& xyz = "0 0 0", const std::string& rpy = "0 0 0",
    const std::string& inertia = "ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.01\"") {
    return "<inertial><origin xyz=\"" + xyz + "\" rpy=\"" + rpy + "\"/><mass value=\"" + mass + "\"/><inertia " +
           inertia + "/></inertial>";
}

std::string link(const std::string& name, const std::string& inner = inertial("1")) {
    return "<link name=\"" + name + "\">" + inner + "</link>\n";
}

const std::string kLimit = "<limit lower=\"-1\" upper=\"1\" effort=\"10\" velocity=\"2\"/>";

std::string joint(const std::string& name, const std::string& type, const std::string& parent, const std::string& child,
                  const std::string& xyz = "0 0 0", const std::string& rpy = "0 0 0",
                  const std::string& inner = "<axis xyz=\"0 0 1\"/>" + kLimit) {
    return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" +
           child + "\"/><origin xyz=\"" + xyz + "\" rpy=\"" + rpy + "\"/>" + inner + "</joint>\n";
}

// base -> j1 -> l1 -> j2 -> l2, both revolute about z, 0.5 m apart.
std::string two_revolute(const std::string& j2_inner = "<axis xyz=\"0 0 1\"/>" + kLimit,
                         const std::string& l2_inner = inertial("1")) {
    return robot(link("base", "") + link("l1") + link("l2", l2_inner) + joint("j1", "revolute", "base", "l1") +
                 joint("j2", "revolute", "l1", "l2", "0.5 0 0", "0 0 0", j2_inner));
}

plant::Chain load(const std::string& xml, const std::string& base = "", const std::string& ee = "") {
    TempUrdf f(xml);
    return plant::load_chain(f.path(), base, ee);
}

// load_chain must throw a ModelError whose message names the file and
// contains every needle.
void expect_error(const std::string& xml, std::initializer_list<const char*> needles, const std::string& base = "",
                  const std::string& ee = "") {
    TempUrdf f(xml);
    std::string msg;
    try {
        plant::load_chain(f.path(), base, ee);
    } catch (const plant::ModelError& e) {
        msg = e.what();
    }
    if (msg.empty()) fail_msg("no ModelError; expected one containing '%s'", *needles.begin());
    if (msg.find(f.path()) == std::string::npos)
        fail_msg("'%s' does not name the file %s", msg.c_str(), f.path().c_str());
    for (const char* n : needles) {
        if (msg.find(n) == std::string::npos) fail_msg("'%s' lacks '%s'", msg.c_str(), n);
    }
}

// Rz(y) Ry(p) Rx(r): URDF's rpy, computed independently of urdfdom's quaternion.
void rpy_matrix(double r, double p, double y, double (&m)[3][3]) {
    const double cr = std::cos(r), sr = std::sin(r), cp = std::cos(p), sp = std::sin(p), cy = std::cos(y),
                 sy = std::sin(y);
    const double out[3][3] = {{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr},
                              {sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr},
                              {-sp, cp * sr, cp * cr}};
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m[i][j] = out[i][j];
}

const double kEye[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};

// --- contents ---------------------------------------------------------------

void test_two_link_every_field(void**) {
    const std::string xml = robot(
        link("base", "") +
        link("l1", inertial("1.5", "0.2 0 0.01", "0 0 0",
                            "ixx=\"0.01\" ixy=\"0.001\" ixz=\"0.0005\" iyy=\"0.02\" iyz=\"0.0002\" izz=\"0.025\"")) +
        link("l2", inertial("0.5", "0 0 -0.1", "0 0 0",
                            "ixx=\"0.003\" ixy=\"0\" ixz=\"0\" iyy=\"0.003\" iyz=\"0\" izz=\"0.001\"")) +
        joint("shoulder", "revolute", "base", "l1", "0 0 0.1", "0 0 0",
              "<axis xyz=\"0 0 2\"/><limit lower=\"-2\" upper=\"2.5\" effort=\"10\" velocity=\"3\"/>"
              "<dynamics damping=\"0.1\" friction=\"0.2\"/>") +
        joint("slide", "prismatic", "l1", "l2", "0.5 0 0", "0 0 1.5707963267948966",
              "<axis xyz=\"1 0 0\"/><limit lower=\"-0.1\" upper=\"0.3\" effort=\"50\" velocity=\"0.5\"/>"));
    const plant::Chain c = load(xml);
    assert_int_equal(c.dof(), 2);
    assert_string_equal(c.name.c_str(), "test");
    assert_string_equal(c.base_link.c_str(), "base");
    assert_string_equal(c.ee_link.c_str(), "l2");
    assert_string_equal(c.joint_names[0].c_str(), "shoulder");
    assert_string_equal(c.joint_names[1].c_str(), "slide");
    assert_vec_near(c.gravity, 0, 0, -9.81, 0);
    assert_vec_near(c.ee_xyz, 0, 0, 0, 0);
    assert_mat_near(c.ee_rot, kEye, 0);

    const JointParams<double>& a = c.joints[0];
    assert_true(a.type == JointType::kRevolute);
    assert_vec_near(a.xyz, 0, 0, 0.1, kTol);
    assert_mat_near(a.rot, kEye, kTol);
    assert_vec_near(a.axis, 0, 0, 1, kTol);  // normalised from (0, 0, 2)
    ASSERT_NEAR(a.mass, 1.5, kTol);
    assert_vec_near(a.com, 0.2, 0, 0.01, kTol);
    const double ia[3][3] = {{0.01, 0.001, 0.0005}, {0.001, 0.02, 0.0002}, {0.0005, 0.0002, 0.025}};
    assert_mat_near(a.inertia, ia, kTol);
    ASSERT_NEAR(a.q_min, -2, 0);
    ASSERT_NEAR(a.q_max, 2.5, 0);
    ASSERT_NEAR(a.qd_max, 3, 0);
    ASSERT_NEAR(a.tau_max, 10, 0);
    ASSERT_NEAR(a.viscous, 0.1, 0);
    ASSERT_NEAR(a.coulomb, 0.2, 0);

    const JointParams<double>& b = c.joints[1];
    assert_true(b.type == JointType::kPrismatic);
    assert_vec_near(b.xyz, 0.5, 0, 0, kTol);
    const double rz90[3][3] = {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}};
    assert_mat_near(b.rot, rz90, kTol);
    assert_vec_near(b.axis, 1, 0, 0, kTol);
    ASSERT_NEAR(b.mass, 0.5, kTol);
    assert_vec_near(b.com, 0, 0, -0.1, kTol);
    const double ib[3][3] = {{0.003, 0, 0}, {0, 0.003, 0}, {0, 0, 0.001}};
    assert_mat_near(b.inertia, ib, kTol);
    ASSERT_NEAR(b.q_min, -0.1, 0);
    ASSERT_NEAR(b.q_max, 0.3, 0);
    ASSERT_NEAR(b.qd_max, 0.5, 0);
    ASSERT_NEAR(b.tau_max, 50, 0);
    ASSERT_NEAR(b.viscous, 0, 0);  // no <dynamics>
    ASSERT_NEAR(b.coulomb, 0, 0);
}

void test_continuous_is_revolute_with_wide_limits(void**) {
    const plant::Chain c = load(robot(link("base", "") + link("wheel") +
                                      joint("spin", "continuous", "base", "wheel", "0 0 0", "0 0 0",
                                            "<axis xyz=\"0 1 0\"/><limit effort=\"5\" velocity=\"7\"/>")));
    assert_int_equal(c.dof(), 1);
    assert_true(c.joints[0].type == JointType::kRevolute);
    ASSERT_NEAR(c.joints[0].q_min, -plant::kContinuousLimit, 0);
    ASSERT_NEAR(c.joints[0].q_max, plant::kContinuousLimit, 0);
    ASSERT_NEAR(c.joints[0].tau_max, 5, 0);
    ASSERT_NEAR(c.joints[0].qd_max, 7, 0);
    assert_vec_near(c.joints[0].axis, 0, 1, 0, 0);
}

// world -(fixed, up 0.3, yaw 90°)-> base -(j1)-> l1 -(fixed, +0.4 x, pitch
// 90°)-> tool -(fixed, +0.05 z)-> tcp. Hand-computed:
//  tool COM in l1: (0.4,0,0) + Ry(90°)(0,0.1,0.1) = (0.5,0.1,0); its
//  inertia diag(1,2,3)e-3 becomes diag(3,2,1)e-3 in l1's axes.
//  Merged: m = 2.5, c = (2(0.2,0,0) + 0.5(0.5,0.1,0)) / 2.5 = (0.26,0.02,0);
//  d1 = (-0.06,-0.02,0), d2 = (0.24,0.08,0); m(|d|²E - d dᵀ) adds
//  xx 0.0008+0.0032, yy 0.0072+0.0288, zz 0.008+0.032, xy -0.0024-0.0096.
void test_fixed_joints_fold(void**) {
    const std::string xml =
        robot(link("world", "") + link("base", inertial("3")) +
              link("l1", inertial("2", "0.2 0 0", "0 0 0",
                                  "ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.02\"")) +
              link("tool", inertial("0.5", "0 0.1 0.1", "0 0 0",
                                    "ixx=\"0.001\" ixy=\"0\" ixz=\"0\" iyy=\"0.002\" iyz=\"0\" izz=\"0.003\"")) +
              link("tcp", "") + joint("mount", "fixed", "world", "base", "0 0 0.3", "0 0 1.5707963267948966", "") +
              joint("j1", "revolute", "base", "l1", "0.1 0 0") +
              joint("tool_joint", "fixed", "l1", "tool", "0.4 0 0", "0 1.5707963267948966 0", "") +
              joint("tcp_joint", "fixed", "tool", "tcp", "0 0 0.05", "0 0 0", ""));
    const plant::Chain c = load(xml);
    assert_int_equal(c.dof(), 1);
    assert_string_equal(c.base_link.c_str(), "world");
    assert_string_equal(c.ee_link.c_str(), "tcp");
    const JointParams<double>& j = c.joints[0];
    assert_vec_near(j.xyz, 0, 0.1, 0.3, kTol);
    const double rz90[3][3] = {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}};
    assert_mat_near(j.rot, rz90, kTol);
    ASSERT_NEAR(j.mass, 2.5, kTol);
    assert_vec_near(j.com, 0.26, 0.02, 0, kTol);
    const double inertia[3][3] = {{0.017, -0.012, 0}, {-0.012, 0.058, 0}, {0, 0, 0.061}};
    assert_mat_near(j.inertia, inertia, kTol);
    assert_vec_near(c.ee_xyz, 0.45, 0, 0, kTol);
    const double ry90[3][3] = {{0, 0, 1}, {0, 1, 0}, {-1, 0, 0}};
    assert_mat_near(c.ee_rot, ry90, kTol);

    // From "base": the mount drops out of the origin.
    const plant::Chain from_base = load(xml, "base");
    assert_vec_near(from_base.joints[0].xyz, 0.1, 0, 0, kTol);
    assert_mat_near(from_base.joints[0].rot, kEye, kTol);
    // To "tool": the massless tcp beyond it changes nothing but the ee.
    const plant::Chain to_tool = load(xml, "", "tool");
    assert_string_equal(to_tool.ee_link.c_str(), "tool");
    assert_vec_near(to_tool.ee_xyz, 0.4, 0, 0, kTol);
    ASSERT_NEAR(to_tool.joints[0].mass, 2.5, kTol);
    assert_mat_near(to_tool.joints[0].inertia, inertia, kTol);
}

// A fixed link between two movable joints: its transform moves into the next
// joint's origin, its mass into the link before. l1 (1 kg at 0) + mid (1 kg
// at 0.3 x): m 2, c 0.15 x, Iyy = Izz = 0.02 + 2·0.15².
void test_fixed_between_movable(void**) {
    const plant::Chain c = load(robot(
        link("base", "") + link("l1") + link("mid") + link("l2") + joint("j1", "revolute", "base", "l1") +
        joint("m", "fixed", "l1", "mid", "0.3 0 0", "0 0 0", "") + joint("j2", "revolute", "mid", "l2", "0.2 0 0")));
    assert_int_equal(c.dof(), 2);
    assert_vec_near(c.joints[1].xyz, 0.5, 0, 0, kTol);
    ASSERT_NEAR(c.joints[0].mass, 2, kTol);
    assert_vec_near(c.joints[0].com, 0.15, 0, 0, kTol);
    const double inertia[3][3] = {{0.02, 0, 0}, {0, 0.065, 0}, {0, 0, 0.065}};
    assert_mat_near(c.joints[0].inertia, inertia, kTol);
}

void test_rpy_rotated_inertia(void**) {
    // Roll 90°: x stays, y -> z, z -> -y; so ixy moves to xz.
    const std::string tensor = "ixx=\"0.01\" ixy=\"0.002\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.025\"";
    const plant::Chain roll =
        load(robot(link("base", "") + link("l1", inertial("1", "0.1 0.2 0.3", "1.5707963267948966 0 0", tensor)) +
                   joint("j1", "revolute", "base", "l1")));
    const double expected[3][3] = {{0.01, 0, 0.002}, {0, 0.025, 0}, {0.002, 0, 0.02}};
    assert_mat_near(roll.joints[0].inertia, expected, kTol);
    assert_vec_near(roll.joints[0].com, 0.1, 0.2, 0.3, kTol);

    // A general rpy against R I Rᵀ with R from the rpy formula.
    const double r = 0.3, p = -0.4, y = 1.1;
    const double in[3][3] = {{0.03, 0.001, -0.002}, {0.001, 0.04, 0.003}, {-0.002, 0.003, 0.05}};
    const plant::Chain gen = load(robot(
        link("base", "") +
        link("l1", inertial("1", "0 0 0", "0.3 -0.4 1.1",
                            "ixx=\"0.03\" ixy=\"0.001\" ixz=\"-0.002\" iyy=\"0.04\" iyz=\"0.003\" izz=\"0.05\"")) +
        joint("j1", "revolute", "base", "l1")));
    double rot[3][3], want[3][3] = {};
    rpy_matrix(r, p, y, rot);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k)
                for (int l = 0; l < 3; ++l) want[i][j] += rot[i][k] * in[k][l] * rot[j][l];
    assert_mat_near(gen.joints[0].inertia, want, kTol);
}

// --- validation errors --------------------------------------------------------

void test_error_file(void**) {
    std::string msg;
    try {
        plant::load_chain("/nonexistent/robots/x.urdf");
    } catch (const plant::ModelError& e) {
        msg = e.what();
    }
    assert_string_equal(msg.c_str(), "/nonexistent/robots/x.urdf: no such file");
    try {
        plant::load_chain("/tmp");
    } catch (const plant::ModelError& e) {
        msg = e.what();
    }
    assert_string_equal(msg.c_str(), "/tmp: not a regular file");
    expect_error("<robot name=\"broken\"><link name=\"a\">", {"not a valid URDF"});
    expect_error("<robot name=\"x\"><link name=\"a\"/><link name=\"b\"/></robot>", {"not a valid URDF"});  // 2 roots
}

// Only UTF-8 text reaches urdfdom (its tinyxml reads past a truncated
// character at the end of its buffer): the first bad byte, by line and column.
void test_error_not_utf8(void**) {
    const std::string ok = two_revolute();
    const std::string last_line = ":" + std::to_string(std::count(ok.begin(), ok.end(), '\n') + 2) + ": column 6: ";
    expect_error(ok + "\n<!-- \xF0", {(last_line + "byte 0xF0 is not UTF-8 text").c_str()});  // cut off at the end
    expect_error("<robot name=\"a\xC3\">", {":1: column 15: byte 0xC3 is not UTF-8 text"});  // lead byte, no continuation
    expect_error("<robot name=\"\x80\"/>", {":1: column 14: byte 0x80"});                    // stray continuation
    expect_error("<robot name=\"\xC0\xAF\"/>", {":1: column 14: byte 0xC0"});               // overlong '/'
    expect_error("<robot name=\"\xED\xA0\x80\"/>", {":1: column 14: byte 0xED"});          // a surrogate
    expect_error("<robot name=\"\xF4\x90\x80\x80\"/>", {":1: column 14: byte 0xF4"});     // above U+10FFFF
    expect_error(std::string("<robot name=\"a\"/>\n\n\0", 21), {":3: column 1: byte 0x00 (NUL)"});
    // Well-formed multi-byte text (2, 3 and 4 bytes) is accepted.
    const plant::Chain c = load(ok + "<!-- \xC3\xA9 \xE2\x80\x94 \xF0\x9F\xA4\x96 -->\n");
    assert_int_equal(c.dof(), 2);
}

void test_error_structure(void**) {
    const std::string fork =
        robot(link("base", "") + link("l1") + link("a") + link("b") + joint("j1", "revolute", "base", "l1") +
              joint("ja", "revolute", "l1", "a") + joint("jb", "revolute", "l1", "b"));
    expect_error(fork, {"link 'l1'", "branches", "'a'", "'b'"});
    expect_error(fork, {"link 'l1'", "movable joint 'jb'", "not a serial chain"}, "", "a");
    // A fixed side branch is rigid payload: fine, and merged.
    const plant::Chain side = load(
        robot(link("base", "") + link("l1") + link("cam") + link("l2") + joint("j1", "revolute", "base", "l1") +
              joint("cam_mount", "fixed", "l1", "cam", "0 0.1 0", "0 0 0", "") + joint("j2", "revolute", "l1", "l2")),
        "", "l2");
    ASSERT_NEAR(side.joints[0].mass, 2, kTol);
    // A movable joint beyond the chosen ee.
    expect_error(two_revolute(), {"link 'l1'", "movable joint 'j2'"}, "", "l1");
    expect_error(two_revolute(), {"no link named 'nowhere'", "base"}, "nowhere");
    expect_error(two_revolute(), {"no link named 'nowhere'", "ee"}, "", "nowhere");
    expect_error(two_revolute(), {"link 'l1'", "not below the base link 'l2'"}, "l2", "l1");
    expect_error(robot(link("base", "") + link("tip") + joint("weld", "fixed", "base", "tip", "0 0 0", "0 0 0", "")),
                 {"no movable joint", "'base'", "'tip'"});
    std::string body = link("l0", "");
    for (int i = 1; i <= 8; ++i) {
        body += link("l" + std::to_string(i)) +
                joint("j" + std::to_string(i), "revolute", "l" + std::to_string(i - 1), "l" + std::to_string(i));
    }
    expect_error(robot(body), {"joint 'j8'", "more than 7 movable joints"});
}

void test_error_joint(void**) {
    expect_error(robot(link("base", "") + link("l1") + joint("free", "floating", "base", "l1", "0 0 0", "0 0 0", "")),
                 {"joint 'free'", "unsupported joint type 'floating'"});
    expect_error(robot(link("base", "") + link("l1") +
                       joint("flat", "planar", "base", "l1", "0 0 0", "0 0 0", "<axis xyz=\"0 0 1\"/>")),
                 {"joint 'flat'", "unsupported joint type 'planar'"});
    expect_error(two_revolute("<axis xyz=\"0 0 0\"/>" + kLimit), {"joint 'j2'", "axis must be a non-zero vector"});
    expect_error(two_revolute("<axis xyz=\"0 0 1\"/><limit lower=\"1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>"),
                 {"joint 'j2'", "lower < upper (got lower 1, upper 1)"});
    expect_error(two_revolute("<axis xyz=\"0 0 1\"/><limit effort=\"1\" velocity=\"1\"/>"),  // urdfdom: 0, 0
                 {"joint 'j2'", "lower < upper"});
    expect_error(two_revolute("<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"0\" velocity=\"1\"/>"),
                 {"joint 'j2': effort limit must be > 0 (got 0)"});
    expect_error(two_revolute("<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"0\"/>"),
                 {"joint 'j2': velocity limit must be > 0 (got 0)"});
    expect_error(two_revolute("<axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" effort=\"-3\" velocity=\"1\"/>"),
                 {"joint 'j2': effort limit must be > 0 (got -3)"});
    expect_error(two_revolute("<axis xyz=\"0 0 1\"/>" + kLimit + "<dynamics damping=\"-0.1\"/>"),
                 {"joint 'j2': damping must be >= 0"});
    expect_error(robot(link("base", "") + link("l1") + joint("spin", "continuous", "base", "l1", "0 0 0", "0 0 0", "")),
                 {"joint 'spin'", "<limit"});
    // urdfdom itself refuses a revolute joint without <limit>.
    expect_error(two_revolute("<axis xyz=\"0 0 1\"/>"), {"not a valid URDF"});
}

void test_error_inertia(void**) {
    expect_error(two_revolute(kLimit, ""), {"link 'l2'", "needs an <inertial>"});
    expect_error(two_revolute(kLimit, inertial("0")), {"link 'l2'", "mass > 0 (got 0)"});
    expect_error(two_revolute(kLimit, inertial("-1")), {"link 'l2'", "mass must be >= 0 (got -1)"});
    // A thin rod: triangle holds with equality, but not positive definite.
    expect_error(two_revolute(kLimit, inertial("1", "0 0 0", "0 0 0",
                                               "ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"")),
                 {"link 'l2'", "not positive definite"});
    expect_error(two_revolute(kLimit, inertial("1", "0 0 0", "0 0 0",
                                               "ixx=\"0.01\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" izz=\"0.03\"")),
                 {"link 'l2'", "triangle inequality"});
    // Off-diagonal terms can break definiteness with a valid-looking diagonal.
    expect_error(
        two_revolute(kLimit, inertial("1", "0 0 0", "0 0 0",
                                      "ixx=\"0.02\" ixy=\"0.03\" ixz=\"0\" iyy=\"0.02\" iyz=\"0\" izz=\"0.03\"")),
        {"link 'l2'", "not positive semidefinite"});
    // A bad rigidly attached part is named itself.
    expect_error(
        robot(link("base", "") + link("l1") +
              link("lump",
                   inertial("1", "0 0 0", "0 0 0", "ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"3\"")) +
              joint("j1", "revolute", "base", "l1") + joint("weld", "fixed", "l1", "lump", "0 0 0", "0 0 0", "")),
        {"link 'lump'", "triangle inequality"});
    // A massless moving link is fine once a rigid part gives it mass, and
    // named with its parts when the merge is still massless.
    expect_error(
        robot(link("base", "") + link("l1", "") + link("frame", inertial("0")) + joint("j1", "revolute", "base", "l1") +
              joint("weld", "fixed", "l1", "frame", "0 0 0", "0 0 0", "")),
        {"link 'l1' (with rigidly attached 'frame')", "mass > 0 (got 0)"});
    // A thin rod rotated off the axes: still caught (and still a rod).
    expect_error(two_revolute(kLimit, inertial("1", "0 0 0", "0.3 0.5 0.7",
                                               "ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0.1\" iyz=\"0\" izz=\"0.1\"")),
                 {"link 'l2'", "not positive definite"});
}

void test_to_params(void**) {
    const plant::Chain c = load(two_revolute());
    const auto p = plant::to_params<2>(c);
    ASSERT_NEAR(p.joints[1].xyz[0], 0.5, 0);
    ASSERT_NEAR(p.joints[1].mass, 1, 0);
    ASSERT_NEAR(p.gravity[2], -9.81, 0);
    ASSERT_NEAR(p.ee_rot[1][1], 1, 0);
    std::string msg;
    try {
        plant::to_params<3>(c);
    } catch (const plant::ModelError& e) {
        msg = e.what();
    }
    assert_true(msg.find("has 2 movable joints, expected 3") != std::string::npos);
}

// --- the KDL oracle --------------------------------------------------------------

KDL::Frame kdl_fk(const KDL::Chain& chain, std::initializer_list<double> q) {
    KDL::JntArray jq(chain.getNrOfJoints());
    unsigned i = 0;
    for (double v : q) jq(i++) = v;
    KDL::ChainFkSolverPos_recursive fk(chain);
    KDL::Frame f;
    assert_int_equal(fk.JntToCart(jq, f), 0);
    return f;
}

// Planar 2R, L1 = 0.5, L2 = 0.4 (tip by a fixed joint): x = L1 c1 + L2 c12.
void test_kdl_planar_fk(void**) {
    const plant::Chain c =
        load(robot(link("base", "") + link("l1") + link("l2") + link("tip", "") +
                   joint("j1", "revolute", "base", "l1") + joint("j2", "revolute", "l1", "l2", "0.5 0 0") +
                   joint("tip_joint", "fixed", "l2", "tip", "0.4 0 0", "0 0 0", "")));
    const KDL::Chain k = tauq::test::to_kdl(c);
    assert_int_equal(k.getNrOfJoints(), 2);
    assert_int_equal(k.getNrOfSegments(), 3);
    const double qs[][2] = {{0, 0}, {0.3, -0.7}, {kPi / 2, kPi / 2}, {-2.0, 1.0}};
    for (const auto& q : qs) {
        const KDL::Frame f = kdl_fk(k, {q[0], q[1]});
        ASSERT_NEAR(f.p.x(), 0.5 * std::cos(q[0]) + 0.4 * std::cos(q[0] + q[1]), kTol);
        ASSERT_NEAR(f.p.y(), 0.5 * std::sin(q[0]) + 0.4 * std::sin(q[0] + q[1]), kTol);
        ASSERT_NEAR(f.p.z(), 0, kTol);
        double roll, pitch, yaw;
        f.M.GetRPY(roll, pitch, yaw);
        ASSERT_NEAR(std::cos(yaw), std::cos(q[0] + q[1]), kTol);
        ASSERT_NEAR(std::sin(yaw), std::sin(q[0] + q[1]), kTol);
    }
}

// Rotated origins, an axis off the child's axes and a prismatic joint:
// KDL against the convention written out here (origin, then move).
void test_kdl_matches_convention(void**) {
    const plant::Chain c = load(robot(
        link("base", "") + link("l1") + link("l2") + link("tip", "") +
        joint("j1", "revolute", "base", "l1", "0.1 0 0.2", "1.5707963267948966 0 0.3",
              "<axis xyz=\"0 1 1\"/>" + kLimit) +
        joint("j2", "prismatic", "l1", "l2", "0.3 0 0", "0 0.4 1.5707963267948966", "<axis xyz=\"1 0 0\"/>" + kLimit) +
        joint("tip_joint", "fixed", "l2", "tip", "0 0 0.1", "0.2 0 0", "")));
    const KDL::Chain k = tauq::test::to_kdl(c);
    const double q1 = 0.7, q2 = 0.25;
    KDL::Frame t = KDL::Frame::Identity();
    for (int i = 0; i < 2; ++i) {
        const JointParams<double>& j = c.joints[static_cast<size_t>(i)];
        const KDL::Frame origin(KDL::Rotation(j.rot[0][0], j.rot[0][1], j.rot[0][2], j.rot[1][0], j.rot[1][1],
                                              j.rot[1][2], j.rot[2][0], j.rot[2][1], j.rot[2][2]),
                                KDL::Vector(j.xyz[0], j.xyz[1], j.xyz[2]));
        const KDL::Vector axis(j.axis[0], j.axis[1], j.axis[2]);
        const KDL::Frame motion = i == 0 ? KDL::Frame(KDL::Rotation::Rot(axis, q1)) : KDL::Frame(axis * q2);
        t = t * origin * motion;
    }
    t = t * KDL::Frame(KDL::Rotation(c.ee_rot[0][0], c.ee_rot[0][1], c.ee_rot[0][2], c.ee_rot[1][0], c.ee_rot[1][1],
                                     c.ee_rot[1][2], c.ee_rot[2][0], c.ee_rot[2][1], c.ee_rot[2][2]),
                       KDL::Vector(c.ee_xyz[0], c.ee_xyz[1], c.ee_xyz[2]));
    const KDL::Frame f = kdl_fk(k, {q1, q2});
    for (int r = 0; r < 3; ++r) {
        ASSERT_NEAR(f.p(r), t.p(r), kTol);
        for (int col = 0; col < 3; ++col) ASSERT_NEAR(f.M(r, col), t.M(r, col), kTol);
    }
}

// One link about z, COM 0.3 m out on x, gravity along -y:
// τ = (Izz + m lc²) q̈ + m g lc cos q, whatever q̇ (centripetal force has no
// moment about the axis).
void test_kdl_pendulum_rne(void**) {
    const plant::Chain c = load(robot(link("base", "") +
                                      link("arm", inertial("2", "0.3 0 0", "0 0 0",
                                                           "ixx=\"0.002\" ixy=\"0\" ixz=\"0\" iyy=\"0.01\" iyz=\"0\" "
                                                           "izz=\"0.01\"")) +
                                      joint("j", "revolute", "base", "arm")));
    const KDL::Chain k = tauq::test::to_kdl(c);
    const double m = 2, lc = 0.3, izz = 0.01, g = 9.81;
    KDL::ChainIdSolver_RNE rne(k, KDL::Vector(0, -g, 0));
    KDL::JntArray q(1), qd(1), qdd(1), tau(1);
    KDL::Wrenches f_ext(k.getNrOfSegments(), KDL::Wrench::Zero());
    q(0) = 0.4;
    qd(0) = 2;
    qdd(0) = 1.5;
    assert_int_equal(rne.CartToJnt(q, qd, qdd, f_ext, tau), 0);
    ASSERT_NEAR(tau(0), (izz + m * lc * lc) * 1.5 + m * g * lc * std::cos(0.4), 1e-12);
}

// --- the project's robots -------------------------------------------------------

// The repository root: $TAUQ_ROOT, else derived from this file's path (the
// Makefile compiles from the root, so a relative __FILE__ means "run from
// the root" too).
std::string repo_root() {
    if (const char* env = std::getenv("TAUQ_ROOT")) return std::string(env) + "/";
    const std::string file = __FILE__, tail = "tests/unit/test_urdf_chain.cpp";
    return file.size() >= tail.size() ? file.substr(0, file.size() - tail.size()) : std::string();
}

template <int N>
void check_robot(const char* name) {
    const std::string path = repo_root() + "plant/robots/" + name + ".urdf";
    try {
        const plant::Chain c = plant::load_chain(path);
        if (c.dof() != N) fail_msg("%s: %d movable joints, expected %d", path.c_str(), c.dof(), N);
        const auto p = plant::to_params<N>(c);
        for (int i = 0; i < N; ++i)
            assert_true(p.joints[i].mass > 0 && p.joints[i].qd_max > 0 && p.joints[i].tau_max > 0);
    } catch (const plant::ModelError& e) {
        fail_msg("%s", e.what());
    }
}

void test_project_robots_load(void**) {
    check_robot<3>("rrr3");
    check_robot<2>("planar2");
    check_robot<4>("rprp4");
    check_robot<3>("omni3");
    check_robot<7>("iiwa14");
}

}  // namespace

int main() {
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_two_link_every_field), cmocka_unit_test(test_continuous_is_revolute_with_wide_limits),
        cmocka_unit_test(test_fixed_joints_fold),    cmocka_unit_test(test_fixed_between_movable),
        cmocka_unit_test(test_rpy_rotated_inertia),  cmocka_unit_test(test_error_file),
        cmocka_unit_test(test_error_not_utf8),
        cmocka_unit_test(test_error_structure),      cmocka_unit_test(test_error_joint),
        cmocka_unit_test(test_error_inertia),        cmocka_unit_test(test_to_params),
        cmocka_unit_test(test_kdl_planar_fk),        cmocka_unit_test(test_kdl_matches_convention),
        cmocka_unit_test(test_kdl_pendulum_rne),     cmocka_unit_test(test_project_robots_load),
    };
    return cmocka_run_group_tests_name("URDF chain loader", tests, nullptr, nullptr);
}
