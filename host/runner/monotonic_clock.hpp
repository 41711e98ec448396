// The host's real-time clock for HIL: CLOCK_MONOTONIC in ns and absolute
// sleeps on it (no drift from summing relative sleeps).
#pragma once

#include <cerrno>
#include <cstdint>
#include <ctime>

namespace tauq::runner {

inline int64_t monotonic_ns() {
    timespec t{};
    clock_gettime(CLOCK_MONOTONIC, &t);
    return static_cast<int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

inline timespec to_timespec(int64_t ns) {
    return {static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
}

// Sleeps until CLOCK_MONOTONIC reaches t_ns (EINTR resumed).
inline void sleep_until_ns(int64_t t_ns) {
    const timespec t = to_timespec(t_ns);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, nullptr) == EINTR) {
    }
}

}  // namespace tauq::runner
