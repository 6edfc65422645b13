#include "runtime/io/json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gt/params.hpp"
#include "runtime/core/text.hpp"

namespace gt {

namespace {

void quote(std::string& out, const std::string& v) {
  out += '"';
  for (unsigned char c : v) {
    if (c == '"') out += "\\\"";
    else if (c == '\\') out += "\\\\";
    else if (c == '\n') out += "\\n";
    else if (c == '\t') out += "\\t";
    else if (c < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      out += b;
    } else out += char(c);
  }
  out += '"';
}

}  // namespace

Json Json::boolean(bool v) {
  Json j;
  j.t_ = Type::boolean;
  j.b_ = v;
  return j;
}

Json Json::num(double v) {
  Json j;
  if (std::isfinite(v)) {
    j.t_ = Type::number;
    j.s_ = format_double(v);
  }
  return j;
}

Json Json::integer(long long v) {
  Json j;
  j.t_ = Type::number;
  j.s_ = std::to_string(v);
  return j;
}

Json Json::str(std::string v) {
  Json j;
  j.t_ = Type::string;
  j.s_ = std::move(v);
  return j;
}

Json Json::arr() {
  Json j;
  j.t_ = Type::array;
  return j;
}

Json Json::obj() {
  Json j;
  j.t_ = Type::object;
  return j;
}

Json& Json::add(std::string key, Json v) {
  o_.emplace_back(std::move(key), std::move(v));
  return *this;
}

Json& Json::insert(std::size_t pos, std::string key, Json v) {
  o_.emplace(o_.begin() + static_cast<std::ptrdiff_t>(std::min(pos, o_.size())), std::move(key), std::move(v));
  return *this;
}

Json& Json::push(Json v) {
  a_.push_back(std::move(v));
  return *this;
}

const Json* Json::find(const std::string& key) const {
  for (const auto& [k, v] : o_)
    if (k == key) return &v;
  return nullptr;
}

void Json::dump(std::string& out, int indent) const {
  const std::string pad(static_cast<size_t>(indent + 2), ' '), end_pad(static_cast<size_t>(indent), ' ');
  switch (t_) {
    case Type::null: out += "null"; break;
    case Type::boolean: out += b_ ? "true" : "false"; break;
    case Type::number: out += s_; break;
    case Type::string: quote(out, s_); break;
    case Type::array: {
      const bool flat =
          std::all_of(a_.begin(), a_.end(), [](const Json& x) { return x.t_ != Type::array && x.t_ != Type::object; });
      out += '[';
      for (size_t i = 0; i < a_.size(); ++i) {
        out += i ? (flat ? ", " : ",\n" + pad) : (flat ? "" : "\n" + pad);
        a_[i].dump(out, indent + 2);
      }
      if (!flat && !a_.empty()) out += "\n" + end_pad;
      out += ']';
      break;
    }
    case Type::object: {
      out += '{';
      for (size_t i = 0; i < o_.size(); ++i) {
        out += (i ? ",\n" : "\n") + pad;
        quote(out, o_[i].first);
        out += ": ";
        o_[i].second.dump(out, indent + 2);
      }
      if (!o_.empty()) out += "\n" + end_pad;
      out += '}';
      break;
    }
  }
}

void Json::dump_compact(std::string& out) const {
  switch (t_) {
    case Type::array:
      out += '[';
      for (size_t i = 0; i < a_.size(); ++i) {
        if (i) out += ", ";
        a_[i].dump_compact(out);
      }
      out += ']';
      break;
    case Type::object:
      out += '{';
      for (size_t i = 0; i < o_.size(); ++i) {
        if (i) out += ", ";
        quote(out, o_[i].first);
        out += ": ";
        o_[i].second.dump_compact(out);
      }
      out += '}';
      break;
    default: dump(out, 0);  // a scalar
  }
}

std::string Json::text() const {
  std::string out;
  dump(out, 0);
  return out + "\n";
}

std::string Json::compact() const {
  std::string out;
  dump_compact(out);
  return out;
}

std::string json_quote(const std::string& v) {
  std::string out;
  quote(out, v);
  return out;
}

}  // namespace gt
