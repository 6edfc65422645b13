// CSV text built one row at a time: a header line, then fields separated by commas; numbers in
// the shortest form that reads back exactly (format_double), text quoted as RFC 4180 asks when it
// holds a comma, a quote or a newline.
#pragma once
#include <string>
#include <string_view>

namespace gt {

class Csv {
 public:
  explicit Csv(std::string_view header);
  Csv& operator<<(double v);
  Csv& operator<<(std::string_view s);
  void end_row();
  const std::string& text() const { return text_; }

 private:
  Csv& field(std::string_view s);
  std::string text_;
  bool first_ = true;
};

}  // namespace gt
