#include "host/runner/hil_timing.hpp"

#include <algorithm>
#include <cstdio>

#include "app/fault_codes.hpp"

namespace tauq::runner {
namespace {

// p50, p99 and max of ns values, in µs, as a JSON object.
std::string percentiles_us(std::vector<int64_t> v) {
    if (v.empty()) return "{\"n\": 0}";
    std::sort(v.begin(), v.end());
    const auto at = [&v](double p) {
        const auto i = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
        return static_cast<double>(v[i]) / 1e3;
    };
    char s[160];
    std::snprintf(s, sizeof s, "{\"n\": %zu, \"p50_us\": %.1f, \"p99_us\": %.1f, \"max_us\": %.1f}", v.size(), at(0.5),
                  at(0.99), static_cast<double>(v.back()) / 1e3);
    return s;
}

// Text for a JSON string: quotes, backslashes and control characters dropped.
std::string json_safe(const std::string& s) {
    std::string o;
    for (char c : s)
        if (c != '"' && c != '\\' && static_cast<unsigned char>(c) >= 0x20) o += c;
    return o.size() > 300 ? o.substr(0, 300) : o;
}

std::string fault_list(uint16_t bits) {
    std::string s = "[";
    for (int b = 0; b < app::kFaultBits; ++b)
        if ((bits & (1u << b)) != 0)
            s += std::string(s.size() > 1 ? ", " : "") + "\"" + app::fault_name(static_cast<uint16_t>(1u << b)) + "\"";
    return s + "]";
}

}  // namespace

std::string timing_json(const HilTiming& t, const proto::StatusReport& f) {
    const LinkBudget& b = t.budget;
    const HilTiming::ToFirmware& tx = t.to_firmware;
    const HilTiming::ToHost& rx = t.to_host;
    std::string states = "[";
    for (const std::string& s : t.states_seen) states += std::string(states.size() > 1 ? ", " : "") + "\"" + s + "\"";
    states += "]";
    char head[1024];
    std::snprintf(head, sizeof head,
                  "{\n  \"period_s\": %.9g,\n  \"sched_fifo\": %s,\n  \"host_period_error\": %s,\n"
                  "  \"host_send_lateness\": %s,\n  \"round_trip\": %s,\n",
                  static_cast<double>(t.period_ns) / 1e9, t.sched_fifo ? "true" : "false",
                  percentiles_us(t.period_error_ns).c_str(), percentiles_us(t.lateness_ns).c_str(),
                  percentiles_us(t.round_trip_ns).c_str());
    char link[1024];
    std::snprintf(link, sizeof link,
                  "  \"to_firmware\": {\"sent\": %llu, \"cut\": %llu, \"refused\": %llu, \"late\": %llu, "
                  "\"unanswered\": %llu},\n"
                  "  \"to_host\": {\"actuator\": %llu, \"telemetry\": %llu, \"stale\": %llu, \"late\": %llu, "
                  "\"lost\": %llu, \"rejected\": %llu, \"nack\": %llu, \"other\": %llu},\n",
                  static_cast<unsigned long long>(tx.sent), static_cast<unsigned long long>(tx.cut),
                  static_cast<unsigned long long>(tx.refused), static_cast<unsigned long long>(tx.late),
                  static_cast<unsigned long long>(tx.unanswered), static_cast<unsigned long long>(rx.actuator),
                  static_cast<unsigned long long>(rx.telemetry), static_cast<unsigned long long>(rx.stale),
                  static_cast<unsigned long long>(rx.late), static_cast<unsigned long long>(rx.lost),
                  static_cast<unsigned long long>(rx.rejected), static_cast<unsigned long long>(rx.nack),
                  static_cast<unsigned long long>(rx.other));
    char fw[1024];
    std::snprintf(fw, sizeof fw,
                  "  \"firmware\": {\"periods\": %u, \"periods_missed\": %u, \"ticks_late\": %u, \"samples\": %u, "
                  "\"samples_missing\": %u, \"samples_superseded\": %u, \"samples_lost\": %u, \"seq_lost\": %u, "
                  "\"rx_rejected\": %u},\n"
                  "  \"faults_seen\": %s,\n  \"first_fault_s\": %.6g,\n  \"states_seen\": %s,\n",
                  f.periods, f.periods_missed, f.ticks_late, f.samples, f.samples_missing, f.samples_superseded,
                  f.samples_lost, f.seq_lost, f.rx_rejected, fault_list(t.faults_seen).c_str(), t.first_fault_s,
                  states.c_str());
    char tail[1536];
    std::snprintf(tail, sizeof tail,
                  "  \"cut_link\": {\"at_s\": %.6g, \"duration_s\": %.6g, \"how\": \"%s\"},\n"
                  "  \"gave_up\": %s,\n  \"gave_up_at_s\": %.6g,\n  \"give_up_s\": %.6g,\n  \"ended\": \"%s\",\n"
                  "  \"link_budget\": {\"dof\": %d, \"rate_hz\": %u, \"baud\": %u, \"sensor_bytes\": %zu, "
                  "\"actuator_bytes\": %zu, \"telemetry_bytes\": %zu, \"to_firmware_bytes_per_tick\": %zu, "
                  "\"to_host_bytes_per_tick\": %zu, \"capacity_bytes_per_tick\": %.2f, \"to_firmware_use\": %.3f, "
                  "\"to_host_use\": %.3f, \"baud_needed\": %llu, \"max_rate_hz\": %u}\n}\n",
                  t.cut_at_s, t.cut_s, t.cut_how.c_str(), t.gave_up ? "true" : "false", t.gave_up_at_s, t.give_up_s,
                  json_safe(t.ended).c_str(),
                  b.dof, b.rate_hz, b.baud, b.sensor_bytes, b.actuator_bytes, b.telemetry_bytes, b.to_firmware,
                  b.to_host, b.capacity, b.capacity > 0 ? static_cast<double>(b.to_firmware) / b.capacity : 0.0,
                  b.capacity > 0 ? static_cast<double>(b.to_host) / b.capacity : 0.0,
                  static_cast<unsigned long long>(b.baud_needed()), b.max_rate_hz());
    return std::string(head) + link + fw + tail;
}

}  // namespace tauq::runner
