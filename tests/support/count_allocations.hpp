// Counting operator new/delete and (outside ASan, which owns malloc)
// malloc/calloc/realloc, for tests asserting that firmware code does not
// allocate. Include in exactly one translation unit of a test program.
#pragma once

#include <cstdlib>
#include <new>

namespace tauq::test {
inline unsigned long g_allocations = 0;
}  // namespace tauq::test

void* operator new(std::size_t n) {
    ++tauq::test::g_allocations;
    void* p = std::malloc(n ? n : 1);
    if (!p) std::abort();
    return p;
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

#if !defined(__SANITIZE_ADDRESS__)
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void __libc_free(void*);
void* malloc(std::size_t n) {
    ++tauq::test::g_allocations;
    return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t m) {
    ++tauq::test::g_allocations;
    return __libc_calloc(n, m);
}
void* realloc(void* p, std::size_t n) {
    ++tauq::test::g_allocations;
    return __libc_realloc(p, n);
}
void free(void* p) { __libc_free(p); }
}
#endif
