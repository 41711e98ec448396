// Plain-text output over the HAL link, for self-tests and diagnostics:
// no printf (it would drag in newlib's heap-using stdio).
#pragma once

#include <cstdint>

namespace tauq::app {

void put(const char* s);
void put_int(int64_t v);

}  // namespace tauq::app
