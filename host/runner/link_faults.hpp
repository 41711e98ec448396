// Link faults of a PIL run (scenario `faults:` kinds frame_*, docs/safety.md):
// what happens on the serial link to the SENSOR frame of each control tick.
//
//   frame_drop       params.frames (default 1) SENSOR frames from t_s on are lost
//   frame_corrupt    params.frames (default 1) SENSOR frames from t_s on arrive with
//                    one byte flipped (the image must refuse them with a NACK)
//   frame_delay      the SENSOR frame of t_s arrives params.ticks (default 2) ticks
//                    late, just before the frame of the tick it arrives in; the
//                    frames in between are lost behind it (a stalled link)
//   frame_duplicate  params.frames (default 1) SENSOR frames from t_s on arrive
//                    twice (the image must drop the repeat)
//
// Every frame is numbered as it is sent, so a lost frame also leaves a gap in
// the sequence numbers. While a frame is lost or late the plant runs on under
// the torques last applied, as a drive holds its last command.
#pragma once

#include <cstdint>
#include <vector>

#include "host/scenario/scenario.hpp"

namespace tauq::runner {

enum class LinkAction : uint8_t { kSend, kDrop, kCorrupt, kHold, kDuplicate };

class LinkFaults {
public:
    // Throws std::runtime_error for a bad frames/ticks parameter.
    explicit LinkFaults(const scenario::Scenario& sc);

    // What happens to the SENSOR frame of control tick k (0 = the first tick after START's staging).
    LinkAction action(int64_t k) const;
    // The frame held back by frame_delay goes out just before tick k's own.
    bool releases(int64_t k) const;
    bool empty() const { return windows_.empty(); }

private:
    struct Window {
        LinkAction action;
        int64_t first, end;  // ticks [first, end)
    };
    std::vector<Window> windows_;
};

// Flips one byte of a wire frame (COBS-encoded, 0x00-terminated) in the
// middle of its encoded bytes, never into a 0x00, so the receiver sees exactly
// one damaged frame.
void corrupt_frame(uint8_t* frame, std::size_t len);

}  // namespace tauq::runner
