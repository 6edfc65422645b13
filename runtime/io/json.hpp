// A JSON value for what the program writes: summary.json and timing.json of `shearband run`,
// and the output of `shearband eval`. Built member by member; object members keep their order.
// Numbers are written in the shortest form that reads back exactly (format_double); JSON has no
// NaN or infinity, so a non-finite number is null.
#pragma once
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace gt {

class Json {
 public:
  enum class Type { null, boolean, number, string, array, object };
  using Member = std::pair<std::string, Json>;

  Json() = default;  // null
  static Json null() { return {}; }
  static Json boolean(bool v);
  static Json num(double v);          // non-finite: null
  static Json integer(long long v);   // decimal digits (a count, a line number)
  static Json str(std::string v);
  static Json arr();
  static Json obj();

  Json& add(std::string key, Json v);                  // object: appends a member
  Json& insert(std::size_t pos, std::string key, Json v);  // object: a member at position pos
  Json& push(Json v);                                  // array: appends an element

  Type type() const { return t_; }
  const Json* find(const std::string& key) const;  // object member, or nullptr
  const std::vector<Json>& elements() const { return a_; }
  const std::vector<Member>& members() const { return o_; }

  // Indented by two per level, newline-terminated (the layout of summary.json): arrays of
  // scalars on one line, objects and arrays of containers one item a line.
  std::string text() const;
  // On one line: ", " between items, ": " after keys.
  std::string compact() const;

 private:
  void dump(std::string& out, int indent) const;
  void dump_compact(std::string& out) const;

  Type t_ = Type::null;
  bool b_ = false;
  std::string s_;  // a string, or the text of a number
  std::vector<Json> a_;
  std::vector<Member> o_;
};

// `v` as a JSON string literal, with quotes, backslashes and control characters escaped.
std::string json_quote(const std::string& v);

}  // namespace gt
