#pragma once
// The newest value from one producer for one consumer, without locks (a triple buffer): a DDS
// reader thread publishes the newest setpoint or trajectory, the control thread reads it at the
// start of a cycle. Both sides are wait-free and never allocate; the consumer always gets a whole
// value (never a half-written one) and the newest published, and can tell whether it is new.
#include <array>
#include <atomic>
#include <cstdint>

namespace needlesteer::ipc {

template <class T>
class LatestValue {
 public:
  /// Producer only. Real-time safe.
  void publish(const T& value) {
    slots_[write_] = value;
    // Hand the written slot over as the middle one, marked fresh; take the old middle to write.
    const std::uint8_t old =
        middle_.exchange(static_cast<std::uint8_t>(write_ | kFresh), std::memory_order_acq_rel);
    write_ = old & kIndex;
  }

  /// Consumer only. Real-time safe. True when a value newer than the last one read was published
  /// (then `value` gets it); false leaves `value` alone.
  bool read_new(T& value) {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) {
      return false;
    }
    const std::uint8_t old = middle_.exchange(read_, std::memory_order_acq_rel);
    read_ = old & kIndex;
    value = slots_[read_];
    return true;
  }

 private:
  static constexpr std::uint8_t kIndex = 0x3;
  static constexpr std::uint8_t kFresh = 0x4;
  std::array<T, 3> slots_{};
  std::uint8_t write_ = 0;               ///< the producer's slot
  std::atomic<std::uint8_t> middle_{1};  ///< the slot in between, and whether it is fresh
  std::uint8_t read_ = 2;                ///< the consumer's slot
};

}  // namespace needlesteer::ipc
