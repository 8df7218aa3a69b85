#pragma once
// Counts heap allocations (malloc, calloc, realloc, operator new) made by this thread while a
// NoAllocScope is alive. Linked only into the test_no_alloc binary, which replaces malloc and new.
#include <cstddef>

namespace mot::testing {

/// Number of allocations seen since the counter was last reset, in this thread.
std::size_t allocationCount();

class AllocationCounter {
 public:
  AllocationCounter();   ///< starts counting
  ~AllocationCounter();  ///< stops counting
  std::size_t count() const;

 private:
  std::size_t start_;
};

}  // namespace mot::testing
