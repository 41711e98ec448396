// CMocka doubles of the HAL for unit tests: encoder values and link input come
// from will_return(), torque commands are checked with expect_*(), and link
// output is captured so a test can read what the firmware printed.
#pragma once

#include <cstddef>
#include <cstdint>

namespace tauq::hal::mock {

// Joint count the mocked board reports (default 0).
void set_joint_count(unsigned n);
// Everything written to the link since the last reset, NUL-terminated.
const char* link_output();
std::size_t link_output_size();
void reset();

}  // namespace tauq::hal::mock
