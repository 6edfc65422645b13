// Helpers of the tests that run scenes: temporary directories, directory listings, a tiny
// scene, and a strict JSON syntax check (so that no test needs Python to validate summary.json).
#pragma once
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "runtime/scene/scene.hpp"

namespace gt::test {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name) {
    static int counter = 0;
    path = fs::temp_directory_path() /
           ("gt_test_" + name + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
};

// A tiny scene: the default with a coarse scan and a short band (runs in well under a second).
inline gt::Scene tiny_scene(const std::string& name) {
  gt::Scene s = gt::default_scene();
  s.output.name = name;
  s.output.plots = false;
  s.analysis.scan_from_deg = 50;
  s.analysis.scan_to_deg = 70;
  s.analysis.scan_step_deg = 10;
  s.analysis.path_dgamma = 2e-3;
  s.analysis.path_gamma_max = 0.5;
  s.analysis.onset_tol = 1e-6;
  s.analysis.inclination_tol_deg = 0.1;
  s.analysis.band_dgamma = 0.02;
  s.analysis.band_gamma_stop = 0.3;
  s.analysis.profile_points = 21;
  s.polar_points = 36;
  return s;
}

inline fs::path write_scene(const fs::path& dir, const gt::Scene& s) {
  const fs::path p = dir / (s.output.name + ".toml");
  std::ofstream(p) << gt::to_toml(s);
  return p;
}

inline std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> v;
  if (!fs::exists(dir)) return v;
  for (const auto& e : fs::directory_iterator(dir)) v.push_back(e.path().filename().string());
  std::sort(v.begin(), v.end());
  return v;
}

inline bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

inline bool any_tmp(const fs::path& dir) {
  for (const auto& f : listing(dir))
    if (ends_with(f, ".tmp")) return true;
  return false;
}

// Strict JSON syntax (RFC 8259: no NaN, no trailing commas), for one value and whitespace.
class JsonChecker {
 public:
  static bool valid(const std::string& text) {
    JsonChecker c(text);
    c.ws();
    if (!c.value()) return false;
    c.ws();
    return c.i_ == text.size();
  }

 private:
  explicit JsonChecker(const std::string& t) : t_(t) {}
  const std::string& t_;
  size_t i_ = 0;
  int depth_ = 0;

  bool at(char c) const { return i_ < t_.size() && t_[i_] == c; }
  void ws() {
    while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\n' || t_[i_] == '\t' || t_[i_] == '\r')) ++i_;
  }
  bool lit(const char* w) {
    const std::string s(w);
    if (t_.compare(i_, s.size(), s) != 0) return false;
    i_ += s.size();
    return true;
  }
  bool digits() {
    const size_t b = i_;
    while (i_ < t_.size() && std::isdigit(static_cast<unsigned char>(t_[i_]))) ++i_;
    return i_ > b;
  }
  bool number() {
    if (at('-')) ++i_;
    if (at('0')) ++i_;
    else if (!digits()) return false;
    if (at('.')) {
      ++i_;
      if (!digits()) return false;
    }
    if (at('e') || at('E')) {
      ++i_;
      if (at('+') || at('-')) ++i_;
      if (!digits()) return false;
    }
    return true;
  }
  bool string() {
    if (!at('"')) return false;
    ++i_;
    while (i_ < t_.size() && t_[i_] != '"') {
      const unsigned char c = static_cast<unsigned char>(t_[i_]);
      if (c < 0x20) return false;
      if (c == '\\') {
        ++i_;
        if (i_ >= t_.size()) return false;
        if (t_[i_] == 'u') {
          for (int k = 0; k < 4; ++k)
            if (++i_ >= t_.size() || !std::isxdigit(static_cast<unsigned char>(t_[i_]))) return false;
        } else if (std::string("\"\\/bfnrt").find(t_[i_]) == std::string::npos) {
          return false;
        }
      }
      ++i_;
    }
    if (!at('"')) return false;
    ++i_;
    return true;
  }
  template <class Item>
  bool sequence(char close, Item item) {
    ++i_;
    if (++depth_ > 200) return false;
    ws();
    if (at(close)) {
      ++i_;
      --depth_;
      return true;
    }
    for (;;) {
      ws();
      if (!item()) return false;
      ws();
      if (at(close)) {
        ++i_;
        --depth_;
        return true;
      }
      if (!at(',')) return false;
      ++i_;
    }
  }
  bool value() {
    if (at('{'))
      return sequence('}', [&] {
        if (!string()) return false;
        ws();
        if (!at(':')) return false;
        ++i_;
        ws();
        return value();
      });
    if (at('[')) return sequence(']', [&] { return value(); });
    if (at('"')) return string();
    if (at('t')) return lit("true");
    if (at('f')) return lit("false");
    if (at('n')) return lit("null");
    return number();
  }
};

// A CSV file is complete when it ends with a newline and every row has the header's number of
// fields (the writers quote no field of these files' numeric columns; modes_text has no commas).
inline bool csv_complete(const std::string& text) {
  if (text.empty() || text.back() != '\n') return false;
  auto fields = [](const std::string& line) {
    size_t n = 1;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) ++n;
    }
    return n;
  };
  size_t pos = 0, expect = 0;
  bool first = true;
  while (pos < text.size()) {
    const size_t e = text.find('\n', pos);
    const std::string line = text.substr(pos, e - pos);
    const size_t n = fields(line);
    if (first) expect = n, first = false;
    else if (n != expect) return false;
    pos = e + 1;
  }
  return true;
}

}  // namespace gt::test
