// The few C/C++ runtime hooks the compiler or library headers may reference,
// bound to the board's failure path. The library versions would drag in
// exception handling, signals or malloc, none of which the board has.
#include "fault.hpp"

// A call through a pure virtual slot (during construction or destruction).
extern "C" [[noreturn]] void __cxa_pure_virtual() {
    tauq::hal::cortex_m::fail("pure virtual call");
}

// libstdc++ headers call abort() where they would throw under -fno-exceptions
// (e.g. std::optional::value()); newlib's abort() needs raise()/_kill/_sbrk.
extern "C" [[noreturn]] void abort() {
    tauq::hal::cortex_m::fail("abort");
}
