// CMocka for C++ test files: its headers must come in this order. Include it
// after the standard library: cmocka's macros (fail, ...) clash with <ios>.
#pragma once
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

extern "C" {  // cmocka 1.1 headers declare no C linkage
#include <cmocka.h>
}
