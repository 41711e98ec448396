// The dynamic-parameter regressor of a serial chain, in double on the host:
//   tau = Y(q, qd, qdd) theta
// theta: per link k (base to tip) the ten inertial parameters about the
// link's own frame origin, in its axes,
//   [m, m cx, m cy, m cz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz]      (I about the origin)
// then per joint j the friction of firmware/control/friction.hpp,
//   [viscous, coulomb, offset]   (columns qd, sgn_band(qd), 1).
// Columns: 10 N inertial, then 3 N friction: P = 13 N in all.
//
// Built from the firmware's model code (local_poses and the RNEA's outward
// pass give each link's w, w', a in its frame, gravity included as a base
// acceleration); each link's wrench about its origin is linear in its ten
// parameters,
//   f = m a + (w'x + wx wx) (m c),      n = I w' + w x (I w) - a x (m c),
// and is carried inward as in the RNEA's inward pass. Checked against
// model::rnea to 1e-9 (tests/unit/test_identify.cpp).
#pragma once

#include <string>
#include <vector>

#include "plant/urdf_chain.hpp"

namespace tauq::identify {

constexpr int kInertialPerLink = 10;
constexpr int kFrictionPerJoint = 3;

inline int parameter_count(int dof) { return (kInertialPerLink + kFrictionPerJoint) * dof; }

// "m_2", "mcx_2", "Ixx_2", ..., "fv_2", "fc_2", "fo_2" (1-based joints / links).
std::vector<std::string> parameter_names(int dof);

// theta of a chain: its inertial data (COM inertia moved to the link
// origin) and friction viscous, coulomb from the URDF, offset 0.
std::vector<double> parameters_of(const plant::Chain& chain);

// The chain with theta's inertial data (mass, COM = m c / m, inertia back
// to the COM) and friction (viscous, coulomb; the offset has no URDF field).
// A link whose mass is not positive keeps m and I as given and COM 0.
plant::Chain chain_with(const plant::Chain& chain, const std::vector<double>& theta);

// Evaluates Y at samples of one chain. Thread-compatible, not thread-safe.
class Regressor {
public:
    // band: the Coulomb term's linear band, rad/s (> 0).
    Regressor(const plant::Chain& chain, double band);
    ~Regressor();
    Regressor(const Regressor&) = delete;
    Regressor& operator=(const Regressor&) = delete;

    int dof() const;
    int columns() const;  // parameter_count(dof)
    double band() const;

    // Y at (q, qd, qdd) into out: dof rows of columns() values, row-major
    // (out[i * columns() + c]). q, qd, qdd: dof values each.
    void evaluate(const double* q, const double* qd, const double* qdd, double* out) const;

    // A joint's Coulomb column alone at speed qd: sgn_band(qd) (cheaper than evaluate).
    double coulomb_column(double qd) const;

    // The firmware RNEA's tau (no friction) at the chain's own parameters, for checks.
    void rnea(const double* q, const double* qd, const double* qdd, double* tau) const;

private:
    struct Impl;
    Impl* impl_;
};

}  // namespace tauq::identify
