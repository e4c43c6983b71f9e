#pragma once
// Counts the allocations of a test binary by replacing the global operator
// new (the test files that include it are binaries of their own, so the
// other tests keep the allocator AddressSanitizer checks). Include it from
// exactly one file of the binary. Box2D's pool (b2Alloc, malloc) is not
// counted: what the tests hold to "no allocation" is traction's own.
#include <atomic>
#include <cstdlib>
#include <new>

namespace traction::test {
inline std::atomic<long> g_allocations{0};
/// Allocations so far.
inline long allocations() { return g_allocations.load(); }
}  // namespace traction::test

void* operator new(std::size_t size) {
    ++traction::test::g_allocations;
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
