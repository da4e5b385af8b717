#pragma once
// The newest value from one producer for one consumer, without locks (a triple buffer): a DDS
// reader thread publishes the newest setpoint or trajectory, the control thread reads it at the
// start of a cycle. Both sides are wait-free and never allocate; the consumer always gets a whole
// value (never a half-written one) and the newest published, and can tell whether it is new.
#include <array>
#include <atomic>
#include <cstdint>

namespace needlesteer::runtime {

template <class T>
class LatestValue {
 public:
  LatestValue() = default;
  /// Every slot made by make() (not copied, so reserved capacity is kept): sized values (matrices,
  /// reserved vectors) are then assigned into without allocating.
  template <class Make>
  explicit LatestValue(const Make& make) : slots_{make(), make(), make()} {}

  /// Producer only. Real-time safe.
  void publish(const T& value) {
    write_slot() = value;
    publish_written();
  }
  /// Producer only: the slot to fill in place, then hand over with publish_written (no copy).
  T& write_slot() { return slots_[write_]; }
  void publish_written() {
    // Hand the written slot over as the middle one, marked fresh; take the old middle to write.
    const std::uint8_t old =
        middle_.exchange(static_cast<std::uint8_t>(write_ | kFresh), std::memory_order_acq_rel);
    write_ = old & kIndex;
  }

  /// Consumer only. Real-time safe. True when a value newer than the last one read was published
  /// (then `value` gets it); false leaves `value` alone.
  bool read_new(T& value) {
    if (!take_new()) {
      return false;
    }
    value = current();
    return true;
  }
  /// Consumer only: moves to the newest published value if there is a newer one (true), without
  /// copying it; current() is then that value until the next take_new.
  bool take_new() {
    if ((middle_.load(std::memory_order_relaxed) & kFresh) == 0) {
      return false;
    }
    const std::uint8_t old = middle_.exchange(read_, std::memory_order_acq_rel);
    read_ = old & kIndex;
    return true;
  }
  [[nodiscard]] const T& current() const { return slots_[read_]; }

 private:
  static constexpr std::uint8_t kIndex = 0x3;
  static constexpr std::uint8_t kFresh = 0x4;
  std::array<T, 3> slots_{};
  std::uint8_t write_ = 0;               ///< the producer's slot
  std::atomic<std::uint8_t> middle_{1};  ///< the slot in between, and whether it is fresh
  std::uint8_t read_ = 2;                ///< the consumer's slot
};

}  // namespace needlesteer::runtime
