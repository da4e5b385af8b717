#pragma once
// The tokenizer of the Gmsh reader (fem/mesh/gmsh_reader.hpp): whitespace-separated tokens of a
// .msh text, with the checks every value read from the file gets before it is used. Errors are
// MeshError messages "source:line: problem", the line being that of the last token read (or of
// a remembered offset).
#include <cstddef>
#include <string>
#include <string_view>

namespace needlesteer::fem {

/// Largest node or element count a .msh file may state (a section's total or one block's): 50
/// times the largest box mesh a scenario may ask for (gel.target_nodes <= 200,000). It bounds
/// what a header can make the reader allocate.
inline constexpr long kGmshMaxCount = 10'000'000;

class GmshTokens {
 public:
  GmshTokens(std::string_view text, std::string source);

  /// The next token; fails at the end of the text.
  std::string_view next();
  /// The next token as an integer.
  long integer();
  /// The next token as an int in [min, max]; what names it in the message ("entity dimension").
  int integer_in(long min, long max, const std::string& what);
  /// The next token as a finite double; what names it in the message ("node 3: x").
  double finite(const std::string& what);
  /// A count from a header, checked before anything is sized by it: in [0, kGmshMaxCount], and
  /// no more items than the rest of the text can hold when each takes at least min_tokens tokens
  /// (a token and its separator are at least 2 bytes).
  long count(const std::string& what, long min_tokens);

  void expect(std::string_view word);
  /// Skips tokens up to and including word; false at the end of the text.
  bool skip_to(std::string_view word);

  /// Just past the last token read: fail_at(offset()) names its line.
  [[nodiscard]] std::size_t offset() const { return pos_; }
  [[nodiscard]] const std::string& source() const { return source_; }

  [[noreturn]] void fail(const std::string& problem) const;
  /// Fails with the line of an earlier offset().
  [[noreturn]] void fail_at(std::size_t offset, const std::string& problem) const;

 private:
  void skip_space();
  std::string_view text_;
  std::string source_;
  std::size_t pos_ = 0;
};

}  // namespace needlesteer::fem
