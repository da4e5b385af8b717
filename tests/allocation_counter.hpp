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

/// Counts the calling thread's allocations between its construction and allocations(): other
/// threads (a worker, DDS) may allocate meanwhile.
class ThreadAllocationScope {
 public:
  ThreadAllocationScope() : start_(thread_allocation_count()) {}
  [[nodiscard]] std::size_t allocations() const { return thread_allocation_count() - start_; }

 private:
  std::size_t start_;
};

/// Counts the allocations made between its construction and a call to allocations().
class AllocationScope {
 public:
  AllocationScope() : start_(allocation_count()) {}
  [[nodiscard]] std::size_t allocations() const { return allocation_count() - start_; }

 private:
  std::size_t start_;
};

}  // namespace needlesteer::testing
