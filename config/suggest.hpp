#pragma once
#include <string>
#include <string_view>
#include <vector>

namespace needlesteer::config {

/// The candidate closest to word by edit distance, or "" when none is close enough to be a
/// plausible misspelling (distance above a third of the word's length).
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace needlesteer::config
