#pragma once
// Counts heap allocations (every call of the malloc family, which operator new, std::string and
// Eigen's dynamic matrices all use), to prove that real-time code allocates nothing (the
// LimitMalloc idea of ARCHITECTURE.md section 7). Linking allocation_counter.cpp into a test
// replaces malloc and its siblings (under AddressSanitizer: hooks into its allocator).
#include <cstddef>

namespace needlesteer::testing {

/// Number of allocations so far in this process (all threads).
std::size_t allocation_count();

/// Number of allocations so far by the calling thread.
std::size_t thread_allocation_count();

/// Counts what `count` counts between its construction and allocations().
template <std::size_t (*count)()>
class CountingScope {
 public:
  CountingScope() : start_(count()) {}
  [[nodiscard]] std::size_t allocations() const { return count() - start_; }

 private:
  std::size_t start_;
};

/// The allocations made meanwhile, by every thread.
using AllocationScope = CountingScope<allocation_count>;
/// The calling thread's allocations meanwhile: other threads (a worker, DDS) may allocate.
using ThreadAllocationScope = CountingScope<thread_allocation_count>;

}  // namespace needlesteer::testing
