// Receive-side sequence tracking: every sender numbers its frames +1 per
// frame (u16, wrapping). The receiver classifies each arriving number and
// counts gaps (and the frames they lost) and duplicates, so nothing is lost
// silently. A serial link does not reorder: a number "behind" the last one
// (by less than half the range) is a stale repeat, not a late frame.
#pragma once

#include <cstdint>

namespace tauq::proto {

enum class SeqEvent : uint8_t {
    kFirst,      // first frame since restart(): taken as the baseline
    kInOrder,    // last + 1
    kGap,        // last + 2 .. last + 32768: frames were lost
    kDuplicate,  // == last
    kStale,      // behind last: an old frame again
};

class SeqTracker {
public:
    SeqEvent observe(uint16_t seq) {
        if (!started_) {
            started_ = true;
            last_ = seq;
            return SeqEvent::kFirst;
        }
        const uint16_t delta = static_cast<uint16_t>(seq - last_);
        if (delta == 0) {
            ++duplicates_;
            return SeqEvent::kDuplicate;
        }
        if (delta > 0x8000u) {
            ++stale_;
            return SeqEvent::kStale;
        }
        last_ = seq;
        if (delta == 1) return SeqEvent::kInOrder;
        ++gaps_;
        lost_ += static_cast<uint32_t>(delta - 1);
        return SeqEvent::kGap;
    }
    // The next frame becomes the baseline (after a HELLO, a reconnect).
    void restart() { started_ = false; }

    uint16_t last() const { return last_; }
    uint32_t gaps() const { return gaps_; }
    uint32_t lost() const { return lost_; }
    uint32_t duplicates() const { return duplicates_; }
    uint32_t stale() const { return stale_; }

private:
    bool started_ = false;
    uint16_t last_ = 0;
    uint32_t gaps_ = 0;
    uint32_t lost_ = 0;
    uint32_t duplicates_ = 0;
    uint32_t stale_ = 0;
};

}  // namespace tauq::proto
