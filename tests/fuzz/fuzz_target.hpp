#pragma once
// The entry point every fuzz target of tests/fuzz defines (libFuzzer's), and what they share.
// The same source builds two ways (tests/fuzz/CMakeLists.txt): with clang's libFuzzer in the
// address sanitizer tree (NEEDLESTEER_FUZZ), and with replay_main.cpp in the normal build, which
// runs it on the files of its seed corpus as a test.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

// libFuzzer calls it once per input: 0 to go on. An input that crashes it, or makes it throw
// anything but the error type its reader documents, is a finding.
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace needlesteer::fuzz {

/// The input as text (the readers take a string_view, as they would a file's content).
inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// A property a successful parse must have; abort() makes libFuzzer keep the input as a crash.
inline void require(bool holds) {
  if (!holds) {
    std::abort();
  }
}

}  // namespace needlesteer::fuzz
