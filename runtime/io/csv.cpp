#include "runtime/io/csv.hpp"

#include "gt/params.hpp"
#include "runtime/core/text.hpp"

namespace gt {

Csv::Csv(std::string_view header) : text_(header) { text_ += '\n'; }

Csv& Csv::operator<<(double v) { return field(format_double(v)); }

Csv& Csv::operator<<(std::string_view s) { return field(s); }

void Csv::end_row() {
  text_ += '\n';
  first_ = true;
}

Csv& Csv::field(std::string_view s) {
  if (!first_) text_ += ',';
  if (s.find_first_of(",\"\n") == std::string_view::npos) {
    text_ += s;
  } else {  // RFC 4180 quoting
    text_ += '"';
    for (char c : s) {
      if (c == '"') text_ += '"';
      text_ += c;
    }
    text_ += '"';
  }
  first_ = false;
  return *this;
}

}  // namespace gt
