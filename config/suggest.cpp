#include "config/suggest.hpp"

#include <algorithm>
#include <numeric>

namespace needlesteer::config {

namespace {

// Levenshtein distance, case-insensitive, one row of the dynamic-programming table at a time.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      const bool same = std::tolower(a[i - 1]) == std::tolower(b[j - 1]);
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = word.size() / 3 + 1;
  for (const auto& candidate : candidates) {
    const std::size_t distance = edit_distance(word, candidate);
    // A candidate that starts with the word (a missing unit suffix) is always a good suggestion.
    const bool prefix = candidate.rfind(word, 0) == 0;
    if (prefix || distance < best_distance) {
      best = candidate;
      best_distance = prefix ? 0 : distance;
    }
  }
  return best;
}

}  // namespace needlesteer::config
