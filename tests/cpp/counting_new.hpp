#pragma once
// A counting global operator new for "allocates nothing" tests: while g_counting is true, every
// allocation increments g_allocations. It replaces the global operator new of the whole executable,
// so include it from exactly ONE translation unit of each test executable.
#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

void* counted_alloc(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (size == 0) size = 1;
  return std::malloc(size);
}
}  // namespace

// Not inlined: GCC 12 would otherwise see malloc() or free() of the other operator's pointer at a
// call site (-Wmismatched-new-delete), although new = malloc, delete = free by construction.
#define AFNAV_COUNTING_NOINLINE __attribute__((noinline))

AFNAV_COUNTING_NOINLINE void* operator new(std::size_t size) {
  if (void* p = counted_alloc(size)) return p;
  throw std::bad_alloc();
}
AFNAV_COUNTING_NOINLINE void* operator new[](std::size_t size) {
  if (void* p = counted_alloc(size)) return p;
  throw std::bad_alloc();
}
AFNAV_COUNTING_NOINLINE void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return counted_alloc(size); }
AFNAV_COUNTING_NOINLINE void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return counted_alloc(size); }
AFNAV_COUNTING_NOINLINE void operator delete(void* p) noexcept { std::free(p); }
AFNAV_COUNTING_NOINLINE void operator delete[](void* p) noexcept { std::free(p); }
AFNAV_COUNTING_NOINLINE void operator delete(void* p, std::size_t) noexcept { std::free(p); }
AFNAV_COUNTING_NOINLINE void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
AFNAV_COUNTING_NOINLINE void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
AFNAV_COUNTING_NOINLINE void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
