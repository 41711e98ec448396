// The controller kinds: one table of what each kind is (its number on the
// wire, its name, whether it follows an end-effector reference and whether
// it publishes an IK joint reference), and the names scenarios use for them
// (a kind and a variant). The controller bank, the application, the
// scenario schema and program and the benches read this table; adding a
// controller is a row here and its case in app/controller_bank.hpp.
#pragma once

#include <cstdint>

namespace tauq::app {

// CONFIGURE controller item (proto::config::Controller) `kind` values. Wire format: never renumber.
enum class ControllerKind : uint8_t {
    kNone = 0,              // zero torque
    kPid = 1,               // control/pid.hpp (anti-windup 0 back-calculation, 1 conditional)
    kPd = 2,                // control/pd.hpp (kd = 0: P)
    kPdGravity = 3,         // PD + g(q)
    kComputedTorque = 4,    // control/computed_torque.hpp (variant 0 full, 1 gravity only, 2 decentralized)
    kOpSpace = 5,           // operational-space inverse dynamics: position (3 joints), pose with null space (6+ joints)
    kImpedance = 6,         // control/impedance.hpp (3 joints)
    kIkComputedTorque = 7,  // second-order differential IK (variant 0 open loop, 1 CLIK) -> full computed torque
    kTaskKinematic = 8,     // seed 003 sec. 2.6: J^T / J^+ / damped J^+ / null space (variant 0..3) -> qd_cmd,
                            // integrated to q_d and tracked by an inner computed torque (kp 1/s^2, kd 1/s)
};

struct ControllerKindInfo {
    const char* name;
    ControllerKind kind;
    bool task_space;    // follows an end-effector reference (else a joint reference)
    bool ik_reference;  // publishes the joint reference its IK integrates (logged as q_des)
};

// Indexed by the kind's number.
constexpr ControllerKindInfo kControllerKinds[] = {
    {"none", ControllerKind::kNone, false, false},
    {"pid", ControllerKind::kPid, false, false},
    {"pd", ControllerKind::kPd, false, false},
    {"pd_gravity", ControllerKind::kPdGravity, false, false},
    {"computed_torque", ControllerKind::kComputedTorque, false, false},
    {"os_id", ControllerKind::kOpSpace, true, false},
    {"impedance", ControllerKind::kImpedance, true, false},
    {"ik_computed_torque", ControllerKind::kIkComputedTorque, true, true},
    {"task_kinematic", ControllerKind::kTaskKinematic, true, true},
};
constexpr unsigned kControllerKindCount = sizeof(kControllerKinds) / sizeof(kControllerKinds[0]);

constexpr bool is_controller_kind(int32_t k) { return k >= 0 && static_cast<uint32_t>(k) < kControllerKindCount; }
constexpr const ControllerKindInfo& controller_info(ControllerKind k) {
    return kControllerKinds[static_cast<uint8_t>(k) < kControllerKindCount ? static_cast<uint8_t>(k) : 0];
}
// These follow an end-effector reference (the others a joint reference).
constexpr bool is_task_space(ControllerKind k) { return controller_info(k).task_space; }
constexpr bool has_ik_reference(ControllerKind k) { return controller_info(k).ik_reference; }

namespace detail {
constexpr bool kinds_in_order(unsigned i) {
    return i == kControllerKindCount ||
           (static_cast<unsigned>(kControllerKinds[i].kind) == i && kinds_in_order(i + 1));
}
}  // namespace detail
static_assert(detail::kinds_in_order(0), "kControllerKinds: one row per kind, in kind order");

// The controller names of scenarios (controller.kind), each a kind and a variant.
struct ScenarioController {
    const char* name;
    ControllerKind kind;
    uint8_t variant;
};
constexpr ScenarioController kScenarioControllers[] = {
    {"pid", ControllerKind::kPid, 0},
    {"p", ControllerKind::kPd, 0},
    {"pd", ControllerKind::kPd, 0},
    {"pd_gravity", ControllerKind::kPdGravity, 0},
    {"computed_torque", ControllerKind::kComputedTorque, 0},  // variant from controller.variant
    {"clik", ControllerKind::kIkComputedTorque, 1},           // variant from controller.loop (default closed)
    {"js_id_ik", ControllerKind::kIkComputedTorque, 0},       // (default open)
    {"os_id", ControllerKind::kOpSpace, 0},
    {"impedance", ControllerKind::kImpedance, 0},
    {"task_jt", ControllerKind::kTaskKinematic, 0},
    {"task_pinv", ControllerKind::kTaskKinematic, 1},
    {"task_dpinv", ControllerKind::kTaskKinematic, 2},
    {"task_nullspace", ControllerKind::kTaskKinematic, 3},
};

// The row of scenario name `name`; null if there is none.
constexpr const ScenarioController* find_scenario_controller(const char* name) {
    for (const ScenarioController& c : kScenarioControllers) {
        const char *a = c.name, *b = name;
        while (*a != '\0' && *a == *b) ++a, ++b;
        if (*a == *b) return &c;
    }
    return nullptr;
}

}  // namespace tauq::app
