// The HELLO robot_id of a built-in robot: FNV-1a (32 bit) of its name, so the
// host can tell which robot's tables an image was built from.
#pragma once

#include <cstdint>

namespace tauq::app {

constexpr uint32_t robot_id(const char* name) {
    uint32_t h = 2166136261u;
    for (; *name != '\0'; ++name) h = (h ^ static_cast<uint8_t>(*name)) * 16777619u;
    return h;
}

}  // namespace tauq::app
