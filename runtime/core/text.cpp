// Text helpers of the runtime's messages and readers (not installed): the shortest round-trip
// double, a checked double reader, and the "did you mean" suggestion.
#include "runtime/core/text.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace gt {

std::string format_double(double v) {
  char b[40];
  const auto r = std::to_chars(b, b + sizeof b, v);
  return std::string(b, r.ptr);
}

namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Optimal string alignment distance (Levenshtein plus adjacent transpositions).
size_t edit_distance(const std::string& a, const std::string& b) {
  const size_t n = a.size(), m = b.size();
  std::vector<std::vector<size_t>> d(n + 1, std::vector<size_t>(m + 1, 0));
  for (size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (size_t i = 1; i <= n; ++i)
    for (size_t j = 1; j <= m; ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}
}  // namespace

std::string closest_name(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string w = lower(word);
  const size_t limit = w.size() <= 4 ? 1 : w.size() <= 8 ? 2 : 3;
  auto common_prefix = [&](const std::string& c) {
    size_t i = 0;
    while (i < w.size() && i < c.size() && w[i] == c[i]) ++i;
    return i;
  };
  auto subsequence = [&](const std::string& c) {  // every character of w, in order, in c
    size_t i = 0;
    for (char ch : c)
      if (i < w.size() && ch == w[i]) ++i;
    return i == w.size();
  };
  std::string best;
  size_t best_d = limit + 1, best_p = 0;
  bool best_s = false;
  for (const auto& c : candidates) {
    const std::string lc = lower(c);
    const size_t d = edit_distance(w, lc), p = common_prefix(lc);
    const bool sub = subsequence(lc);
    if (!(d == 0 || d < w.size())) continue;
    if (d < best_d || (d == best_d && (sub > best_s || (sub == best_s && p > best_p)))) {
      best = c;
      best_d = d;
      best_p = p;
      best_s = sub;
    }
  }
  return best;
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates, char quote) {
  const std::string c = closest_name(word, candidates);
  return c.empty() ? "" : "; did you mean " + std::string(1, quote) + c + std::string(1, quote) + "?";
}

ParseStatus parse_double(const std::string& text, double& v) {
  const char* b = text.data();
  const char* e = b + text.size();
  if (e - b > 1 && *b == '+' && b[1] != '-' && b[1] != '+') ++b;  // "+1e-3" (from_chars takes no '+')
  const auto [ptr, ec] = std::from_chars(b, e, v);
  if (ec == std::errc::result_out_of_range && ptr == e) return ParseStatus::out_of_range;
  return ec == std::errc() && ptr == e && b != e ? ParseStatus::ok : ParseStatus::not_a_number;
}

std::string double_range_rule(const std::string& text) {
  const bool overflow = std::abs(std::strtod(text.c_str(), nullptr)) > 1.0;  // else underflow to 0
  return "a double must be " +
         (overflow ? "at most " + format_double(std::numeric_limits<double>::max())
                   : "0 or at least " + format_double(std::numeric_limits<double>::denorm_min())) +
         " in magnitude";
}

}  // namespace gt
