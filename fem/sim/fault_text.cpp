#include "fem/sim/fault_text.hpp"

#include <cstdarg>

namespace needlesteer::fem {

void FaultText::format(const char* pattern, ...) {
  va_list arguments;
  va_start(arguments, pattern);
  std::vsnprintf(text_.data(), text_.size(), pattern, arguments);
  va_end(arguments);
}

}  // namespace needlesteer::fem
