#include "host/runner/link_budget.hpp"

#include <algorithm>
#include <cmath>

#include "proto/frame.hpp"
#include "proto/messages.hpp"

namespace tauq::runner {
namespace {

// Payload bytes of a message as the codec lays it out.
std::size_t payload_bytes(const proto::Message& m) {
    uint8_t buf[proto::kMaxPayload];
    std::size_t len = 0;
    return proto::serialize_payload(m, buf, sizeof buf, &len) ? len : 0;
}

}  // namespace

std::size_t wire_frame_bytes(std::size_t payload) {
    return proto::cobs_max_encoded(proto::kHeaderSize + payload + proto::kCrcSize) + 1;
}

LinkBudget link_budget(int dof, uint32_t rate_hz, uint32_t baud, bool rates) {
    LinkBudget b;
    b.dof = dof;
    b.rate_hz = rate_hz;
    b.baud = baud;
    const auto n = static_cast<uint8_t>(dof);
    proto::Message m{};
    m.type = proto::MsgType::kSensor;
    m.sensor.n = n;
    m.sensor.status = rates ? proto::kSensorHasRates : 0;
    b.sensor_bytes = wire_frame_bytes(payload_bytes(m));
    m = {};
    m.type = proto::MsgType::kActuator;
    m.actuator.n = n;
    b.actuator_bytes = wire_frame_bytes(payload_bytes(m));
    m = {};
    m.type = proto::MsgType::kTelemetry;
    m.telemetry.n = n;
    b.telemetry_bytes = wire_frame_bytes(payload_bytes(m));
    b.to_firmware = b.sensor_bytes;
    b.to_host = b.actuator_bytes + b.telemetry_bytes;
    b.capacity = rate_hz > 0 ? static_cast<double>(baud) / 10.0 / rate_hz : 0;
    return b;
}

uint64_t LinkBudget::baud_needed() const {
    return static_cast<uint64_t>(std::max(to_firmware, to_host)) * 10u * rate_hz;
}

uint32_t LinkBudget::max_rate_hz() const {
    const std::size_t worst = std::max(to_firmware, to_host);
    return worst == 0 ? 0 : static_cast<uint32_t>(baud / 10u / worst);
}

std::string LinkBudget::advice() const {
    return std::to_string(dof) + " joints at " + std::to_string(rate_hz) + " Hz send " + std::to_string(to_firmware) +
           " B per period to the firmware (SENSOR) and " + std::to_string(to_host) +
           " B back (ACTUATOR + TELEMETRY); " + std::to_string(baud) + " baud carries " +
           std::to_string(static_cast<int>(std::floor(capacity))) + " B per period. It fits at " +
           std::to_string(max_rate_hz()) + " Hz and below at this baud, or at " + std::to_string(rate_hz) +
           " Hz from " + std::to_string(baud_needed()) + " baud (e.g. --baud 2000000, 3000000)";
}

}  // namespace tauq::runner
