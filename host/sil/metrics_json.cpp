// metrics.json: writing, reading back, and the form `expect:` bounds take
// (see metrics.hpp). The key order follows issue 6 item 7.
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "host/sil/json.hpp"
#include "host/sil/metrics.hpp"

namespace tauq::sil {
namespace {

std::string strings(const std::vector<std::string>& v) {
    std::string out = "[";
    for (size_t i = 0; i < v.size(); ++i) out += (i == 0 ? "" : ", ") + json_quote(v[i]);
    return out + "]";
}

// Reads the members of one metrics.json object, naming the file in errors.
class Reader {
public:
    Reader(const JsonValue& root, const std::string& path) : root_(root), path_(path) {}

    const JsonValue& get(const char* key, JsonValue::Kind kind, bool nullable) const {
        const JsonValue* v = root_.find(key);
        if (v == nullptr) throw std::runtime_error(path_ + ": key '" + key + "' missing");
        if (v->kind != kind && !(nullable && v->kind == JsonValue::Kind::kNull)) {
            throw std::runtime_error(path_ + ": key '" + key + "' has the wrong type");
        }
        return *v;
    }
    std::string text(const char* key) const { return get(key, JsonValue::Kind::kString, false).string; }
    double number(const char* key) const {
        const JsonValue& v = get(key, JsonValue::Kind::kNumber, true);
        return v.kind == JsonValue::Kind::kNull ? std::numeric_limits<double>::quiet_NaN() : v.number;
    }
    uint64_t count(const char* key) const { return static_cast<uint64_t>(get(key, JsonValue::Kind::kNumber, false).number); }
    std::vector<double> numbers(const char* key) const {
        std::vector<double> out;
        for (const JsonValue& item : get(key, JsonValue::Kind::kArray, true).items) {
            out.push_back(item.kind == JsonValue::Kind::kNumber ? item.number : std::numeric_limits<double>::quiet_NaN());
        }
        return out;
    }
    std::vector<std::string> texts(const char* key) const {
        std::vector<std::string> out;
        for (const JsonValue& item : get(key, JsonValue::Kind::kArray, false).items) out.push_back(item.string);
        return out;
    }

private:
    const JsonValue& root_;
    const std::string& path_;
};

}  // namespace

std::string metrics_json(const RunMetrics& m) {
    std::ostringstream o;
    o << "{\n"
      << "  \"scenario\": " << json_quote(m.scenario) << ",\n"
      << "  \"robot\": " << json_quote(m.robot) << ",\n"
      << "  \"controller\": " << json_quote(m.controller) << ",\n"
      << "  \"scalar\": " << json_quote(m.scalar) << ",\n"
      << "  \"duration_s\": " << json_number(m.duration_s) << ",\n"
      << "  \"ticks\": " << m.ticks << ",\n"
      << "  \"plant_substeps\": " << m.plant_substeps << ",\n"
      << "  \"rms_joint_error_rad\": " << json_numbers(m.rms_joint_error_rad) << ",\n"
      << "  \"max_joint_error_rad\": " << json_numbers(m.max_joint_error_rad) << ",\n"
      << "  \"overshoot_pct\": " << json_numbers(m.overshoot_pct) << ",\n"
      << "  \"settling_time_s\": " << json_number(m.settling_time_s) << ",\n"
      << "  \"rms_ee_error_m\": " << json_number(m.rms_ee_error_m) << ",\n"
      << "  \"max_ee_error_m\": " << json_number(m.max_ee_error_m) << ",\n"
      << "  \"final_ee_error_m\": " << json_number(m.final_ee_error_m) << ",\n"
      << "  \"peak_ee_speed_mps\": " << json_number(m.peak_ee_speed_mps) << ",\n"
      << "  \"time_to_within_1mm_s\": " << json_number(m.time_to_within_1mm_s) << ",\n"
      << "  \"time_to_within_3mm_s\": " << json_number(m.time_to_within_3mm_s) << ",\n"
      << "  \"peak_torque_nm\": " << json_numbers(m.peak_torque_nm) << ",\n"
      << "  \"peak_ref_jerk\": " << json_numbers(m.peak_ref_jerk) << ",\n"
      << "  \"torque_saturation_ticks\": " << m.torque_saturation_ticks << ",\n"
      << "  \"final_state\": " << json_quote(m.final_state) << ",\n"
      << "  \"faults\": " << strings(m.faults) << ",\n"
      << "  \"fault_detection_ticks\": " << json_number(m.fault_detection_ticks) << ",\n"
      << "  \"stopping_distance\": " << json_numbers(m.stopping_distance) << ",\n"
      << "  \"wall_time_s\": " << json_number(m.wall_time_s) << ",\n"
      << "  \"real_time_factor\": " << json_number(m.real_time_factor) << "\n"
      << "}\n";
    return o.str();
}

void RunMetrics::write_metrics_json(const std::string& path) const { write_file_atomic(path, metrics_json(*this)); }

RunMetrics read_metrics_json(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::ostringstream text;
    text << in.rdbuf();
    const JsonValue root = parse_json(text.str(), path);
    if (root.kind != JsonValue::Kind::kObject) throw std::runtime_error(path + ": expected a JSON object");
    const Reader r(root, path);
    RunMetrics m;
    m.scenario = r.text("scenario");
    m.robot = r.text("robot");
    m.controller = r.text("controller");
    m.scalar = r.text("scalar");
    m.duration_s = r.number("duration_s");
    m.ticks = r.count("ticks");
    if (root.find("plant_substeps") != nullptr) m.plant_substeps = static_cast<int>(r.count("plant_substeps"));
    m.rms_joint_error_rad = r.numbers("rms_joint_error_rad");
    m.max_joint_error_rad = r.numbers("max_joint_error_rad");
    m.overshoot_pct = r.numbers("overshoot_pct");
    m.settling_time_s = r.number("settling_time_s");
    m.rms_ee_error_m = r.number("rms_ee_error_m");
    m.max_ee_error_m = r.number("max_ee_error_m");
    m.final_ee_error_m = r.number("final_ee_error_m");
    m.peak_ee_speed_mps = r.number("peak_ee_speed_mps");
    m.time_to_within_1mm_s = r.number("time_to_within_1mm_s");
    m.time_to_within_3mm_s = r.number("time_to_within_3mm_s");
    m.peak_torque_nm = r.numbers("peak_torque_nm");
    if (root.find("peak_ref_jerk") != nullptr) m.peak_ref_jerk = r.numbers("peak_ref_jerk");
    m.torque_saturation_ticks = r.count("torque_saturation_ticks");
    m.fault_detection_ticks = r.number("fault_detection_ticks");
    m.stopping_distance = r.numbers("stopping_distance");
    m.final_state = r.text("final_state");
    m.faults = r.texts("faults");
    m.wall_time_s = r.number("wall_time_s");
    m.real_time_factor = r.number("real_time_factor");
    return m;
}

scenario::Metrics to_expectation_metrics(const RunMetrics& m) {
    scenario::Metrics out;
    const auto per_joint = [&](const char* name, const std::vector<double>& v) {
        if (!v.empty()) out.values[name] = v;
    };
    const auto one = [&](const char* name, double v) {
        if (!std::isnan(v)) out.values[name] = {v};
    };
    per_joint("rms_joint_error_rad", m.rms_joint_error_rad);
    per_joint("max_joint_error_rad", m.max_joint_error_rad);
    per_joint("overshoot_pct", m.overshoot_pct);
    per_joint("peak_torque_nm", m.peak_torque_nm);
    per_joint("peak_ref_jerk", m.peak_ref_jerk);
    per_joint("stopping_distance", m.stopping_distance);
    one("settling_time_s", m.settling_time_s);
    one("rms_ee_error_m", m.rms_ee_error_m);
    one("max_ee_error_m", m.max_ee_error_m);
    one("final_ee_error_m", m.final_ee_error_m);
    one("peak_ee_speed_mps", m.peak_ee_speed_mps);
    one("time_to_within_1mm_s", m.time_to_within_1mm_s);
    one("time_to_within_3mm_s", m.time_to_within_3mm_s);
    one("torque_saturation_ticks", static_cast<double>(m.torque_saturation_ticks));
    one("fault_detection_ticks", m.fault_detection_ticks);
    one("wall_time_s", m.wall_time_s);
    one("real_time_factor", m.real_time_factor);
    out.final_state = m.final_state;
    out.faults = m.faults;
    return out;
}

}  // namespace tauq::sil
