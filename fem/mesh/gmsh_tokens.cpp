#include "fem/mesh/gmsh_tokens.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "fem/mesh/tet_mesh.hpp"

namespace needlesteer::fem {

namespace {

bool is_space(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }

// from_chars over the whole token; false when it is not entirely a number of type T in range.
template <class T>
bool parse_whole(std::string_view token, T& value) {
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  return error == std::errc() && end == token.data() + token.size();
}

}  // namespace

GmshTokens::GmshTokens(std::string_view text, std::string source)
    : text_(text), source_(std::move(source)) {}

std::string_view GmshTokens::next() {
  skip_space();
  const std::size_t start = pos_;
  while (pos_ < text_.size() && !is_space(text_[pos_])) {
    ++pos_;
  }
  if (start == pos_) {
    fail("unexpected end of file");
  }
  return text_.substr(start, pos_ - start);
}

long GmshTokens::integer() {
  const std::string_view token = next();
  long value = 0;
  if (!parse_whole(token, value)) {
    fail("expected an integer, found '" + std::string(token) + "'");
  }
  return value;
}

int GmshTokens::integer_in(long min, long max, const std::string& what) {
  const long value = integer();
  if (value < min || value > max) {
    fail(what + " " + std::to_string(value) + ": allowed " + std::to_string(min) + " .. " +
         std::to_string(max));
  }
  return static_cast<int>(value);
}

double GmshTokens::finite(const std::string& what) {
  const std::string_view token = next();
  double value = 0.0;
  // from_chars takes "nan" and "inf", and refuses what overflows a double: neither is a place.
  if (!parse_whole(token, value) || !std::isfinite(value)) {
    fail(what + " = '" + std::string(token) + "': allowed a finite number");
  }
  return value;
}

long GmshTokens::count(const std::string& what, long min_tokens) {
  const long value = integer();
  if (value < 0 || value > kGmshMaxCount) {
    fail(what + " " + std::to_string(value) + ": allowed 0 .. " + std::to_string(kGmshMaxCount));
  }
  const std::size_t left = text_.size() - pos_;
  const auto room = static_cast<long>(left / 2) / min_tokens;
  if (value > room) {
    fail(what + " " + std::to_string(value) + ": more than the " + std::to_string(left) +
         " bytes left in the file can hold (at most " + std::to_string(room) + ")");
  }
  return value;
}

void GmshTokens::expect(std::string_view word) {
  const std::string_view token = next();
  if (token != word) {
    fail("expected " + std::string(word) + ", found '" + std::string(token) + "'");
  }
}

bool GmshTokens::skip_to(std::string_view word) {
  while (true) {
    skip_space();
    if (pos_ >= text_.size()) {
      return false;
    }
    if (next() == word) {
      return true;
    }
  }
}

void GmshTokens::fail(const std::string& problem) const { fail_at(pos_, problem); }

void GmshTokens::fail_at(std::size_t offset, const std::string& problem) const {
  const std::size_t end = std::min(offset, text_.size());
  const auto line = 1 + std::count(text_.begin(), text_.begin() + static_cast<long>(end), '\n');
  throw MeshError(source_ + ":" + std::to_string(line) + ": " + problem);
}

void GmshTokens::skip_space() {
  while (pos_ < text_.size() && is_space(text_[pos_])) {
    ++pos_;
  }
}

}  // namespace needlesteer::fem
