#include "host/runner/link_faults.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "host/runner/fault_injector.hpp"

namespace tauq::runner {
namespace {

// A whole number >= 1 from params (the fallback when absent).
int64_t count_param(const scenario::Fault& f, const char* name, int64_t fallback) {
    const auto it = f.params.find(name);
    if (it == f.params.end()) return fallback;
    const double v = it->second;
    if (!(v >= 1) || v != std::floor(v) || v > 1e9)
        throw std::runtime_error("fault " + f.kind + ": params." + name + " must be a whole number >= 1, got " +
                                 std::to_string(v));
    return static_cast<int64_t>(v);
}

}  // namespace

LinkFaults::LinkFaults(const scenario::Scenario& sc) {
    for (const scenario::Fault& f : sc.faults) {
        if (!link_fault(f.kind)) continue;
        const int64_t k0 = std::llround(f.t_s * sc.rate_hz);
        if (f.kind == "frame_drop") {
            windows_.push_back({LinkAction::kDrop, k0, k0 + count_param(f, "frames", 1)});
        } else if (f.kind == "frame_corrupt") {
            windows_.push_back({LinkAction::kCorrupt, k0, k0 + count_param(f, "frames", 1)});
        } else if (f.kind == "frame_delay") {
            windows_.push_back({LinkAction::kHold, k0, k0 + count_param(f, "ticks", 2)});
        } else if (f.kind == "frame_duplicate") {
            windows_.push_back({LinkAction::kDuplicate, k0, k0 + count_param(f, "frames", 1)});
        } else {
            throw std::runtime_error("fault '" + f.kind + "' is not a link fault this version of tauq injects");
        }
    }
    for (size_t i = 0; i < windows_.size(); ++i)
        for (size_t j = 0; j < i; ++j)
            if (windows_[i].first < windows_[j].end && windows_[j].first < windows_[i].end)
                throw std::runtime_error("link faults overlap (ticks " + std::to_string(windows_[j].first) + ".." +
                                         std::to_string(windows_[j].end - 1) + " and " +
                                         std::to_string(windows_[i].first) + ".." + std::to_string(windows_[i].end - 1) +
                                         "): give each its own time");
}

LinkAction LinkFaults::action(int64_t k) const {
    for (const Window& w : windows_)
        if (k >= w.first && k < w.end)
            // frame_delay: the first frame is held back; the link carries none of the frames behind it.
            return w.action == LinkAction::kHold && k > w.first ? LinkAction::kDrop : w.action;
    return LinkAction::kSend;
}

bool LinkFaults::releases(int64_t k) const {
    for (const Window& w : windows_)
        if (w.action == LinkAction::kHold && k == w.end) return true;
    return false;
}

void corrupt_frame(uint8_t* frame, std::size_t len) {
    if (len < 2) return;
    uint8_t& b = frame[(len - 1) / 2];  // never the delimiter at len - 1
    b = (b ^ 0x55u) != 0 ? static_cast<uint8_t>(b ^ 0x55u) : static_cast<uint8_t>(b ^ 0xAAu);
}

}  // namespace tauq::runner
