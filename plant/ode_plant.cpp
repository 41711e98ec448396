#include "plant/ode_plant.hpp"

#include <ode/ode.h>

#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "plant/mat3.hpp"

namespace tauq::plant {
namespace {

using namespace mat3;  // NOLINT: local arithmetic helpers

Vec3 load(const double (&v)[3]) { return {v[0], v[1], v[2]}; }
Mat3 load(const double (&m)[3][3]) {
    return Mat3{{{m[0][0], m[0][1], m[0][2]}, {m[1][0], m[1][1], m[1][2]}, {m[2][0], m[2][1], m[2][2]}}};
}

// Rotation by angle about a unit axis (Rodrigues).
Mat3 axis_rotation(const Vec3& a, double angle) {
    const double c = std::cos(angle), s = std::sin(angle), v = 1 - c;
    return Mat3{{{c + a[0] * a[0] * v, a[0] * a[1] * v - a[2] * s, a[0] * a[2] * v + a[1] * s},
                 {a[1] * a[0] * v + a[2] * s, c + a[1] * a[1] * v, a[1] * a[2] * v - a[0] * s},
                 {a[2] * a[0] * v - a[1] * s, a[2] * a[1] * v + a[0] * s, c + a[2] * a[2] * v}}};
}

// ODE once per process; its data once per thread (idempotent).
struct OdeLibrary {
    OdeLibrary() { dInitODE2(0); }
    ~OdeLibrary() { dCloseODE(); }
};
void ensure_ode() {
    static OdeLibrary library;
    dAllocateODEDataForThread(dAllocateMaskAll);
}

double wrap_pi(double a) {
    while (a > M_PI) a -= 2 * M_PI;
    while (a < -M_PI) a += 2 * M_PI;
    return a;
}

}  // namespace

struct OdePlant::Impl {
    dWorldID world = nullptr;
    std::vector<dBodyID> bodies;
    std::vector<dJointID> joints;
    std::vector<bool> revolute;
    std::vector<double> q0;           // attach pose: ODE's zero
    std::vector<double> turned;       // accumulated hinge angle since attach
    std::vector<double> last_angle;   // hinge angle after the last substep
    std::vector<double> rate_before;  // joint rates before the last substep
    std::vector<Mat3> inertia;        // body frame, about the COM
    std::vector<Vec3> omega_before;   // world angular velocity one substep ago
    bool fresh = true;                // no substep since reset: stagger_start due
    Vec3 ee_in_body{};                // ee origin in the last body's (COM) frame

    ~Impl() { destroy(); }
    void destroy() {
        if (world != nullptr) dWorldDestroy(world);  // also its bodies and joints
        world = nullptr;
        bodies.clear();
        joints.clear();
        inertia.clear();
        omega_before.clear();
    }
    double rate(size_t i) const {
        if (revolute[i]) return dJointGetHingeAngleRate(joints[i]);
        // dJointGetSliderPositionRate omits the parent's rotation (ω₂ × (c₁ − c₂)),
        // wrong behind a turning link: compute the true rate of change.
        dVector3 ax;
        dJointGetSliderAxis(joints[i], ax);
        const dReal* v1 = dBodyGetLinearVel(bodies[i]);
        Vec3 dv{v1[0], v1[1], v1[2]};
        if (i > 0) {
            const dReal* v2 = dBodyGetLinearVel(bodies[i - 1]);
            const dReal* w2 = dBodyGetAngularVel(bodies[i - 1]);
            const dReal* c1 = dBodyGetPosition(bodies[i]);
            const dReal* c2 = dBodyGetPosition(bodies[i - 1]);
            const Vec3 spin = cross({w2[0], w2[1], w2[2]}, {c1[0] - c2[0], c1[1] - c2[1], c1[2] - c2[2]});
            dv = sub(dv, add({v2[0], v2[1], v2[2]}, spin));
        }
        return ax[0] * dv[0] + ax[1] * dv[1] + ax[2] * dv[2];
    }
    void add_force(size_t i, double f) const {
        if (revolute[i]) {
            dJointAddHingeTorque(joints[i], f);
        } else {
            dJointAddSliderForce(joints[i], f);
        }
    }
    void set_param(size_t i, int param, double value) const {
        if (revolute[i]) {
            dJointSetHingeParam(joints[i], param, value);
        } else {
            dJointSetSliderParam(joints[i], param, value);
        }
    }
};

OdePlant::OdePlant(const Chain& chain, const PlantOptions& opts) : Plant(chain, opts), impl_(new Impl) {
    ensure_ode();
    for (const auto& j : chain_.joints) impl_->revolute.push_back(j.type == model::JointType::kRevolute);
    const std::vector<double> zero(static_cast<size_t>(dof()), 0.0);
    reset(zero.data(), nullptr);
}

OdePlant::~OdePlant() = default;

void OdePlant::reset(const double* q0, const double* qd0) {
    ensure_ode();
    begin_reset(q0, qd0);
    Impl& s = *impl_;
    s.destroy();
    dRandSetSeed(static_cast<unsigned long>(opts_.seed));  // ODE's own randomness (unused by dWorldStep)
    s.world = dWorldCreate();
    dWorldSetGravity(s.world, chain_.gravity[0], chain_.gravity[1], chain_.gravity[2]);
    dWorldSetERP(s.world, opts_.erp);
    dWorldSetCFM(s.world, opts_.cfm);
    // No auto-disable: a still arm must keep responding to torques.
    dWorldSetAutoDisableFlag(s.world, 0);

    const size_t n = q_.size();
    s.q0 = q_;
    s.turned.assign(n, 0.0);
    s.last_angle.assign(n, 0.0);
    s.rate_before.assign(n, 0.0);
    Mat3 rot = kIdentity;
    Vec3 pos{}, w{}, v{};  // link frame pose and its origin's velocity, world
    Vec3 prev_pos{};
    dBodyID parent = nullptr;
    for (size_t i = 0; i < n; ++i) {
        const auto& jp = chain_.joints[i];
        const Vec3 axis = load(jp.axis);
        pos = add(pos, mul(rot, load(jp.xyz)));
        rot = mul(rot, load(jp.rot));
        const Vec3 axis_w = mul(rot, axis);  // the joint axis does not move with the joint
        if (!s.revolute[i]) pos = add(pos, scale(q_[i], axis_w));
        v = add(v, cross(w, sub(pos, prev_pos)));  // link i's origin carried by link i-1
        if (s.revolute[i]) {
            rot = mul(rot, axis_rotation(axis, q_[i]));
            w = add(w, scale(qd_[i], axis_w));
        } else {
            v = add(v, scale(qd_[i], axis_w));
        }
        prev_pos = pos;

        dBodyID body = dBodyCreate(s.world);
        dMass m;
        dMassSetParameters(&m, jp.mass, 0, 0, 0, jp.inertia[0][0], jp.inertia[1][1], jp.inertia[2][2],
                           jp.inertia[0][1], jp.inertia[0][2], jp.inertia[1][2]);
        dBodySetMass(body, &m);
        const Vec3 com_w = add(pos, mul(rot, load(jp.com)));
        dBodySetPosition(body, com_w[0], com_w[1], com_w[2]);
        dMatrix3 r;
        for (int a = 0; a < 3; ++a) {
            for (int b = 0; b < 3; ++b) r[4 * a + b] = rot[a][b];
            r[4 * a + 3] = 0;
        }
        dBodySetRotation(body, r);
        const Vec3 vc = add(v, cross(w, sub(com_w, pos)));
        dBodySetLinearVel(body, vc[0], vc[1], vc[2]);
        dBodySetAngularVel(body, w[0], w[1], w[2]);
        dBodySetGyroscopicMode(body, 0);  // explicit, second order: add_gyroscopic_torques

        dJointID joint = s.revolute[i] ? dJointCreateHinge(s.world, nullptr) : dJointCreateSlider(s.world, nullptr);
        dJointAttach(joint, body, parent);  // (child, parent): signs as in the model
        if (s.revolute[i]) {
            dJointSetHingeAnchor(joint, pos[0], pos[1], pos[2]);
            dJointSetHingeAxis(joint, axis_w[0], axis_w[1], axis_w[2]);
        } else {
            dJointSetSliderAxis(joint, axis_w[0], axis_w[1], axis_w[2]);
        }
        s.bodies.push_back(body);
        s.inertia.push_back(load(jp.inertia));
        s.omega_before.push_back(w);  // no history yet: no extrapolation
        s.joints.push_back(joint);
        parent = body;
    }
    s.fresh = true;
    s.ee_in_body = sub(load(chain_.ee_xyz), load(chain_.joints.back().com));
    apply_motors();
}

void OdePlant::apply_motors() {
    const Impl& s = *impl_;
    for (size_t i = 0; i < s.joints.size(); ++i) {
        const double hold = opts_.brake_torque > 0 ? opts_.brake_torque : 100 * chain_.joints[i].tau_max;
        s.set_param(i, dParamVel, 0.0);
        s.set_param(i, dParamFMax, brake_ ? hold : coulomb(static_cast<int>(i)));
    }
}

void OdePlant::attach_payload(double mass) {
    if (!(mass > 0) || !std::isfinite(mass)) throw std::invalid_argument("payload mass must be a number > 0 kg");
    Impl& s = *impl_;
    dBodyID last = s.bodies.back();
    dVector3 p, v;
    dBodyGetRelPointPos(last, s.ee_in_body[0], s.ee_in_body[1], s.ee_in_body[2], p);
    dBodyGetRelPointVel(last, s.ee_in_body[0], s.ee_in_body[1], s.ee_in_body[2], v);
    dBodyID body = dBodyCreate(s.world);
    dMass m;
    dMassSetSphereTotal(&m, mass, 0.02);  // small: a point mass to the arm
    dBodySetMass(body, &m);
    dBodySetPosition(body, p[0], p[1], p[2]);
    dBodySetRotation(body, dBodyGetRotation(last));
    dBodySetLinearVel(body, v[0], v[1], v[2]);
    const dReal* w = dBodyGetAngularVel(last);
    dBodySetAngularVel(body, w[0], w[1], w[2]);
    dJointID fixed = dJointCreateFixed(s.world, nullptr);
    dJointAttach(fixed, body, last);
    dJointSetFixed(fixed);
}

void OdePlant::set_brake(bool engaged) {
    brake_ = engaged;
    apply_motors();
}

// The gyroscopic torque −ω × (I ω) of every body, explicit, at the angular
// velocity of the instant the positions are at, ω + ½(ω − ω_before) (ODE's
// velocities are half a substep behind, see stagger_start). Why not ODE's
// own term: its implicit form dissipates (iiwa14 passive swing lost 2.2e-3
// of Σ m·g·l in 2 s at 4 substeps) and the plain explicit form at ω gains
// about as much; this one is second order.
void OdePlant::add_gyroscopic_torques() {
    Impl& s = *impl_;
    for (size_t b = 0; b < s.bodies.size(); ++b) {
        const dReal* wp = dBodyGetAngularVel(s.bodies[b]);
        const Vec3 now{wp[0], wp[1], wp[2]};
        const Vec3 w = add(now, scale(0.5, sub(now, s.omega_before[b])));
        s.omega_before[b] = now;
        const dReal* r = dBodyGetRotation(s.bodies[b]);  // 3×4 row-major, world <- body
        const Mat3 rot{{{r[0], r[1], r[2]}, {r[4], r[5], r[6]}, {r[8], r[9], r[10]}}};
        const Mat3 rot_t{{{r[0], r[4], r[8]}, {r[1], r[5], r[9]}, {r[2], r[6], r[10]}}};
        const Vec3 l = mul(rot, mul(s.inertia[b], mul(rot_t, w)));  // angular momentum, world
        const Vec3 t = cross(w, l);
        dBodyAddTorque(s.bodies[b], -t[0], -t[1], -t[2]);
    }
}

// Joint torques, viscous friction and the ee wrench for the substep starting at t.
void OdePlant::add_forces(double t) {
    const Impl& s = *impl_;
    for (size_t i = 0; i < s.joints.size(); ++i) {
        const double b = viscous(static_cast<int>(i));
        s.add_force(i, b > 0 ? applied_[i] - b * s.rate(i) : applied_[i]);  // no rate query without friction
    }
    if (wrench_active(t)) {
        const EeWrench& e = opts_.wrench;
        dBodyID last = s.bodies.back();
        dVector3 ee;
        dBodyGetRelPointPos(last, s.ee_in_body[0], s.ee_in_body[1], s.ee_in_body[2], ee);
        dBodyAddForceAtPos(last, e.force[0], e.force[1], e.force[2], ee[0], ee[1], ee[2]);
        dBodyAddTorque(last, e.moment[0], e.moment[1], e.moment[2]);
    }
}

// ODE's semi-implicit Euler is a leapfrog in disguise: it moves positions by
// h·v_new, so body velocities live half a substep behind the positions.
// Starting it from v(0) instead of v(−h/2) would leave a constant O(h)
// offset of (h/2)·a(0) in every rate (2e-3 rad/s on a fast iiwa14 start,
// 0.7 mrad of drift in 0.3 s). So before the first substep after a reset:
// a trial half step under the first tick's forces gives (h/2)·a(0) per body,
// the pose is put back and the velocities set to v(0) − (h/2)·a(0).
void OdePlant::stagger_start() {
    Impl& s = *impl_;
    const size_t n = s.bodies.size();
    std::vector<Vec3> pos(n), v0(n), w0(n);
    std::vector<std::array<dReal, 4>> quat(n);
    for (size_t b = 0; b < n; ++b) {
        const dReal* p = dBodyGetPosition(s.bodies[b]);
        const dReal* qt = dBodyGetQuaternion(s.bodies[b]);
        const dReal* v = dBodyGetLinearVel(s.bodies[b]);
        const dReal* w = dBodyGetAngularVel(s.bodies[b]);
        pos[b] = {p[0], p[1], p[2]};
        quat[b] = {qt[0], qt[1], qt[2], qt[3]};
        v0[b] = {v[0], v[1], v[2]};
        w0[b] = {w[0], w[1], w[2]};
    }
    add_forces(time());
    add_gyroscopic_torques();
    dWorldStep(s.world, 0.5 * substep());
    for (size_t b = 0; b < n; ++b) {
        const dReal* v = dBodyGetLinearVel(s.bodies[b]);
        const dReal* w = dBodyGetAngularVel(s.bodies[b]);
        const Vec3 dv = sub({v[0], v[1], v[2]}, v0[b]), dw = sub({w[0], w[1], w[2]}, w0[b]);
        dBodySetPosition(s.bodies[b], pos[b][0], pos[b][1], pos[b][2]);
        dBodySetQuaternion(s.bodies[b], quat[b].data());
        const Vec3 v_half = sub(v0[b], dv), w_half = sub(w0[b], dw);
        dBodySetLinearVel(s.bodies[b], v_half[0], v_half[1], v_half[2]);
        dBodySetAngularVel(s.bodies[b], w_half[0], w_half[1], w_half[2]);
        // History for the gyroscopic extrapolation: it must give ω(0) at the first substep.
        s.omega_before[b] = sub(w0[b], scale(3.0, dw));
    }
    for (size_t i = 0; i < s.joints.size(); ++i) {
        if (s.revolute[i]) s.last_angle[i] = dJointGetHingeAngle(s.joints[i]);  // ~0, put back
    }
    s.fresh = false;
}

void OdePlant::step(const double* tau, int n) {
    clamp_torques(tau, n);
    Impl& s = *impl_;
    if (s.fresh) stagger_start();
    const double h = substep();
    const double t0 = time();
    for (int k = 0; k < opts_.substeps; ++k) {
        add_forces(t0 + k * h);
        add_gyroscopic_torques();
        if (k == opts_.substeps - 1) {
            for (size_t i = 0; i < s.joints.size(); ++i) s.rate_before[i] = s.rate(i);
        }
        dWorldStep(s.world, h);
    }
    // Hinge angles once per tick: unwrapping needs |turn per tick| < π, i.e.
    // |q̇| < π / control_period (3142 rad/s at 1 kHz), far above any joint's limit.
    for (size_t i = 0; i < s.joints.size(); ++i) {
        if (s.revolute[i]) {
            const double a = dJointGetHingeAngle(s.joints[i]);
            s.turned[i] += wrap_pi(a - s.last_angle[i]);
            s.last_angle[i] = a;
        }
    }
    for (size_t i = 0; i < s.joints.size(); ++i) {
        const double moved = s.revolute[i] ? s.turned[i] : dJointGetSliderPosition(s.joints[i]);
        q_[i] = s.q0[i] + moved;
        // The rates ODE holds are half a substep old (see stagger_start): half
        // a substep of their change more gives the rate at the tick instant,
        // to O(h²) (raw, the energy of (q, v) wanders by O(h)).
        const double v = s.rate(i);
        qd_[i] = v + 0.5 * (v - s.rate_before[i]);
    }
    end_tick();
}

}  // namespace tauq::plant
