// Names of the scenario enumerations: see scenario.hpp.
#include "host/scenario/scenario.hpp"

#include <algorithm>

namespace tauq::scenario {

const char* engine_name(PlantEngine e) { return e == PlantEngine::kReference ? "reference" : "ode"; }
bool parse_engine(const std::string& name, PlantEngine* out) {
    for (PlantEngine e : {PlantEngine::kOde, PlantEngine::kReference})
        if (name == engine_name(e)) {
            *out = e;
            return true;
        }
    return false;
}

int plant_substeps(const PlantOptions& p) {
    if (p.substeps > 0) return p.substeps;
    return p.engine == PlantEngine::kReference ? 1 : 4;
}

const char* scalar_name(Scalar s) {
    switch (s) {
        case Scalar::kFixed: return "fixed";
        case Scalar::kDouble: return "double";
        case Scalar::kFloat: return "float";
    }
    return "?";
}

const char* reference_name(ReferenceKind k) {
    switch (k) {
        case ReferenceKind::kStep: return "step";
        case ReferenceKind::kJointMove: return "joint_move";
        case ReferenceKind::kWaypoints: return "waypoints";
        case ReferenceKind::kSinusoid: return "sinusoid";
        case ReferenceKind::kFourier: return "fourier";
        case ReferenceKind::kLine: return "line";
        case ReferenceKind::kCircle: return "circle";
    }
    return "?";
}

const std::vector<std::string>& fault_kinds() {
    static const std::vector<std::string> kinds{
        "encoder_stuck", "encoder_jump",        "encoder_noise",  "encoder_dropout", "torque_loss",
        "torque_weak",   "actuator_saturation", "impact_force",   "payload_change",  "frame_drop",
        "frame_corrupt", "frame_delay",         "frame_duplicate"};
    return kinds;
}

bool fault_needs_joint(const std::string& kind) {
    static const std::vector<std::string> per_joint{"encoder_stuck",      "encoder_jump", "encoder_noise",
                                                    "encoder_dropout",    "torque_loss",  "torque_weak",
                                                    "actuator_saturation"};
    return std::find(per_joint.begin(), per_joint.end(), kind) != per_joint.end();
}

}  // namespace tauq::scenario
