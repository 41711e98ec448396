#include "app/text_out.hpp"

#include <cstddef>

#include "tauq/hal/hal.hpp"

namespace tauq::app {

void put(const char* s) {
    std::size_t n = 0;
    while (s[n] != '\0') ++n;
    hal::link_write(reinterpret_cast<const uint8_t*>(s), n);
}

void put_int(int64_t v) {
    char buf[24];
    int i = sizeof buf;
    buf[--i] = '\0';
    // Work on the negative side so INT64_MIN needs no special case.
    const bool negative = v < 0;
    int64_t n = negative ? v : -v;
    do {
        buf[--i] = static_cast<char>('0' - n % 10);
        n /= 10;
    } while (n != 0);
    if (negative) buf[--i] = '-';
    put(buf + i);
}

}  // namespace tauq::app
