#pragma once
// A fault's reason in a fixed-size buffer: written, formatted and copied without allocating, so a
// step that fails in the control thread reports why in real time (ARCHITECTURE.md section 5d).
// Longer reasons are cut at the buffer's end.
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <string_view>

namespace needlesteer::fem {

class FaultText {
 public:
  static constexpr std::size_t kCapacity = 255;  ///< characters, as Status::fault_reason holds

  FaultText() = default;
  explicit FaultText(const char* text) { set(text); }

  FaultText& operator=(const char* text) {
    set(text);
    return *this;
  }
  void set(std::string_view text) {
    const std::size_t n = std::min(text.size(), kCapacity);
    std::memcpy(text_.data(), text.data(), n);
    text_[n] = '\0';
  }
  /// printf-style (checked by the compiler); real-time safe for numbers and C strings.
  __attribute__((format(printf, 2, 3))) void format(const char* pattern, ...);
  void clear() { text_[0] = '\0'; }

  [[nodiscard]] const char* c_str() const { return text_.data(); }
  [[nodiscard]] bool empty() const { return text_[0] == '\0'; }

 private:
  std::array<char, kCapacity + 1> text_{};
};

}  // namespace needlesteer::fem
