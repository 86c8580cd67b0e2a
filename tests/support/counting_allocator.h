// Counts heap allocations, for the tests that prove a warm step allocates nothing.
//
// It replaces the global operator new and delete, so include it in exactly one source file of a
// test binary (and give that test a binary of its own: every allocation of the process passes
// through it). Use:
//
//   rlbridge::testing::CountAllocations counting;   // starts counting at zero
//   ... warm steps ...
//   EXPECT_EQ(counting.Count(), 0);
#pragma once

#include <cstdlib>
#include <new>

namespace rlbridge::testing {

inline bool counting_allocations = false;
inline long allocation_count = 0;

// Counting is on for the object's lifetime; scopes do not nest.
class CountAllocations {
 public:
  CountAllocations() {
    allocation_count = 0;
    counting_allocations = true;
  }
  ~CountAllocations() { counting_allocations = false; }
  CountAllocations(const CountAllocations&) = delete;
  CountAllocations& operator=(const CountAllocations&) = delete;
  long Count() const { return allocation_count; }
};

}  // namespace rlbridge::testing

// These replace the global operators, so free() does match the malloc() in operator new; GCC's
// -Wmismatched-new-delete cannot see that once std::allocator's calls are inlined.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
[[gnu::noinline]] void* operator new(std::size_t size) {
  if (rlbridge::testing::counting_allocations) ++rlbridge::testing::allocation_count;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop
