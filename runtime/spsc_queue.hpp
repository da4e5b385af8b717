#pragma once
// A bounded single-producer single-consumer queue without locks: the control thread pushes its
// outputs, the publisher thread pops and writes them to DDS (ARCHITECTURE.md section 3). Push and
// pop never block and never allocate (the ring is a fixed array); a full queue refuses the push,
// so the producer learns that the consumer fell behind and counts it, instead of waiting.
#include <array>
#include <atomic>
#include <cstddef>
#include <new>

namespace needlesteer::runtime {

template <class T, std::size_t Capacity>
class SpscQueue {
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0, "a power of two");

 public:
  /// Producer only. Real-time safe. False when full.
  bool push(const T& value) {
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    if (tail - head_cache_ == Capacity) {
      head_cache_ = head_.load(std::memory_order_acquire);
      if (tail - head_cache_ == Capacity) {
        return false;
      }
    }
    ring_[tail & (Capacity - 1)] = value;
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  /// Consumer only. Real-time safe. False when empty.
  bool pop(T& value) {
    const std::size_t head = head_.load(std::memory_order_relaxed);
    if (head == tail_cache_) {
      tail_cache_ = tail_.load(std::memory_order_acquire);
      if (head == tail_cache_) {
        return false;
      }
    }
    value = ring_[head & (Capacity - 1)];
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  /// Either side; a snapshot.
  [[nodiscard]] std::size_t size() const {
    return tail_.load(std::memory_order_acquire) - head_.load(std::memory_order_acquire);
  }

 private:
  // The producer's and the consumer's indices on their own cache lines (no false sharing), each
  // with the cached copy of the other's that spares most cross-core loads.
  static constexpr std::size_t kLine = 64;
  alignas(kLine) std::atomic<std::size_t> tail_{0};
  std::size_t head_cache_ = 0;
  alignas(kLine) std::atomic<std::size_t> head_{0};
  std::size_t tail_cache_ = 0;
  alignas(kLine) std::array<T, Capacity> ring_{};
};

}  // namespace needlesteer::runtime
