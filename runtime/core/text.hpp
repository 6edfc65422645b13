// Text helpers of the runtime's messages and readers (runtime/core/text.cpp); internal, not
// installed: what the scene, CLI, bindings and messages share.
#pragma once
#include <string>
#include <vector>

namespace gt {

// Shortest text that reads back as the same double (std::to_chars); used in every message.
std::string format_double(double v);

// Reads all of `text` as a double (std::from_chars). out_of_range: a number beyond double's
// range; double_range_rule(text) then says which bound ("a double must be at most ... in
// magnitude" or "... 0 or at least ... in magnitude"), for the caller's message.
enum class ParseStatus { ok, not_a_number, out_of_range };
ParseStatus parse_double(const std::string& text, double& v);
std::string double_range_rule(const std::string& text);

// The candidate that `word` most likely misspells, for "did you mean 'x'?" in messages: the
// closest by edit distance (optimal string alignment: insertions, deletions, substitutions and
// transpositions of adjacent characters, case-insensitive), if it is at most 1 for words of up
// to 4 characters, 2 up to 8 characters and 3 beyond, and below the length of `word`; "" when
// none is that close. Ties: a candidate that contains every character of `word` in order (a
// missing "_" rather than a wrong letter), then the longest common prefix, then the first.
std::string closest_name(const std::string& word, const std::vector<std::string>& candidates);
// "; did you mean 'x'?" with x = closest_name(word, candidates) in `quote`s, or "" when none.
std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates,
                         char quote = '\'');

}  // namespace gt
