// Command messages for tests that talk to the firmware application directly:
// a CONFIGURE / TRAJECTORY parameter block, a bare command, raw Q16.16.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "proto/messages.hpp"

namespace tauq::test {

inline proto::Message command(proto::MsgType type, uint16_t seq = 1) {
    proto::Message m{};
    m.type = type;
    m.seq = seq;
    return m;
}

inline proto::Message block(proto::MsgType type, uint8_t kind, const std::vector<int32_t>& values, uint16_t seq = 1) {
    proto::Message m = command(type, seq);
    proto::ParamBlock& b = type == proto::MsgType::kConfigure ? m.configure.params : m.trajectory.params;
    b.kind = kind;
    b.count = static_cast<uint8_t>(values.size());
    for (size_t i = 0; i < values.size(); ++i) b.values[i] = values[i];
    return m;
}

inline int32_t raw(double v) { return static_cast<int32_t>(std::lround(v * 65536)); }

inline std::vector<int32_t> raws(const std::vector<double>& v) {
    std::vector<int32_t> r;
    for (double x : v) r.push_back(raw(x));
    return r;
}

}  // namespace tauq::test
