// The checks of the three fuzz targets, shared by the libFuzzer entry points (fuzz/fuzz_*.cpp)
// and the regression test (tests/test_fuzz_regressions.cpp), which replays fuzz/corpus/<target>/
// and fuzz/regressions/<target>/ through the same functions without libFuzzer.
//
// Each check_* takes arbitrary bytes. It returns normally when the code under test behaved as
// documented and throws gt::fuzz::Violation (naming the property and the values) otherwise; an
// exception of another type escaping from a check is a finding as well.
//
// Input encoding (all targets read bytes in order; a missing byte reads as 0, so short inputs
// decode to defaults):
//   fuzz_scene     the bytes are the scene text.
//   fuzz_evaluate  a model input (decode_model_input): flags byte, 6 state values, 11 parameters.
//   fuzz_regions   selector byte s; s even: trig_roots on 5 coefficients (then one scaling byte);
//                  s odd: a model input, and the regions of Model::evaluate are checked.
// A value is one kind byte (low 2 bits) followed by its payload, see Reader::param/state/coef.
#pragma once
#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include "runtime/core/law_kernels.hpp"
#include "gt/model.hpp"
#include "gt/params.hpp"
#include "runtime/core/text.hpp"
#include "runtime/scene/scene.hpp"
#include "runtime/core/trig_roots.hpp"

namespace gt::fuzz {

struct Violation : std::logic_error {
  using std::logic_error::logic_error;
};

[[noreturn]] inline void violation(const std::string& what) { throw Violation(what); }

inline std::string fmt(double v) { return format_double(v); }

// ---------------------------------------------------------------- decoding
class Reader {
 public:
  Reader(const uint8_t* data, size_t size) : p_(data), n_(size) {}

  uint8_t byte() {
    if (n_ == 0) return 0;
    --n_;
    return *p_++;
  }
  uint16_t u16() { return static_cast<uint16_t>(byte() | (byte() << 8)); }
  int16_t i16() { return static_cast<int16_t>(u16()); }
  int8_t i8() { return static_cast<int8_t>(byte()); }
  double raw() {  // any bit pattern: NaN, ±inf, subnormals included
    uint64_t u = 0;
    for (int k = 0; k < 8; ++k) u |= static_cast<uint64_t>(byte()) << (8 * k);
    double v;
    std::memcpy(&v, &u, sizeof v);
    return v;
  }

  // A model parameter of default d ("base" when d = 0, e.g. chi, f_c). Kinds: 0 the default,
  // 1 d·m with m in [0, 2) (base·m in [0, 1) for d = 0), 2 ±d·2^e with e in [-128, 127]
  // (absurd but finite), 3 any double.
  double param(double d, double base = 1.0) {
    const uint8_t kind = byte();
    switch (kind & 3) {
      case 0: return d;
      case 1: return d != 0 ? d * (u16() / 32768.0) : base * (u16() / 65536.0);
      case 2: {
        const double v = std::ldexp(d != 0 ? d : base, i8());
        return (kind & 4) ? -v : v;
      }
      default: return raw();
    }
  }
  // A state component (default 0). Kinds: 0 zero, 1 t·10^-k with t in [-1, 1), k in [0, 15]
  // (typical strains and curvatures), 2 ±2^e with e in [-128, 127], 3 any double.
  double state() {
    const uint8_t kind = byte();
    switch (kind & 3) {
      case 0: return 0.0;
      case 1: {
        const double t = i16() / 32768.0;
        return t * std::pow(10.0, -static_cast<int>(byte() % 16));
      }
      case 2: {
        const double v = std::ldexp(1.0, i8());
        return (kind & 4) ? -v : v;
      }
      default: return raw();
    }
  }
  // A trig_roots coefficient. Kinds: 0 zero, 1 a small integer in [-128, 127] (exact double
  // roots and tangencies are likely), 2 t·2^e with t in [-1, 1), e in [-128, 127], 3 any double.
  double coef() {
    switch (byte() & 3) {
      case 0: return 0.0;
      case 1: return static_cast<double>(i8());
      case 2: {
        const double t = i16() / 32768.0;
        return std::ldexp(t, i8());
      }
      default: return raw();
    }
  }

 private:
  const uint8_t* p_;
  size_t n_;
};

struct ModelInput {
  ModelParams p;
  State q{};
  bool with_tangent = true;
  bool allow_reduced = true;
};

// Flags byte: bit 0 no tangent, bit 1 no reduced kernels, bits 2-3 law (paper, cohesive, paper,
// "no_such_law"), bit 4 explicit f_initial. Then q[0..5], then R, k_n, k_t, k_s, k_ns, mu, g,
// nu0, chi, f_c and (bit 4) f_initial (default −g k_n R/(2π) of the decoded values).
inline ModelInput decode_model_input(Reader& r) {
  ModelInput in;
  const uint8_t flags = r.byte();
  in.with_tangent = !(flags & 1);
  in.allow_reduced = !(flags & 2);
  static const char* const kLaws[4] = {"paper", "cohesive", "paper", "no_such_law"};
  in.p.law = kLaws[(flags >> 2) & 3];
  for (double& v : in.q) v = r.state();
  const ModelParams d;
  in.p.R = r.param(d.R);
  in.p.k_n = r.param(d.k_n);
  in.p.k_t = r.param(d.k_t);
  in.p.k_s = r.param(d.k_s);
  in.p.k_ns = r.param(d.k_ns);
  in.p.mu = r.param(d.mu);
  in.p.g = r.param(d.g);
  in.p.nu0 = r.param(d.nu0);
  in.p.chi = r.param(d.chi, 1.0);
  in.p.f_c = r.param(d.f_c, 3000.0);
  if (flags & 16) in.p.f_initial = r.param(in.p.f_initial_resolved(), -1.0);
  return in;
}

inline std::string describe(const ModelInput& in) {
  std::string s = "q = (";
  for (int i = 0; i < 6; ++i) s += (i ? ", " : "") + fmt(in.q[i]);
  s += "), with_tangent = " + std::string(in.with_tangent ? "true" : "false") +
       ", allow_reduced = " + (in.allow_reduced ? "true" : "false");
  for (const auto& [k, v] : in.p.describe()) s += ", " + k + " = " + v;
  return s;
}

// A documented error: the message is not empty and names a value ("name = value").
inline void expect_message(const std::exception& e, const char* where, const std::string& context) {
  const std::string msg = e.what();
  if (msg.empty() || msg.find(" = ") == std::string::npos)
    violation(std::string(where) + " threw " + typeid(e).name() + " without a message naming the value: '" +
              msg + "' at " + context);
}

// Model construction (validation) or evaluation; nullopt when it threw a documented error.
inline std::optional<Evaluation> evaluate_documented(const ModelInput& in, bool with_tangent,
                                                     std::optional<Model>& model) {
  try {
    if (!model) model.emplace(in.p);
  } catch (const std::invalid_argument& e) {
    expect_message(e, "Model(params)", describe(in));
    return std::nullopt;
  } catch (const std::exception& e) {
    violation(std::string("Model(params) threw ") + typeid(e).name() + " ('" + e.what() +
              "'), not std::invalid_argument, at " + describe(in));
  }
  try {
    return model->evaluate(in.q, with_tangent, in.allow_reduced);
  } catch (const std::invalid_argument& e) {
    expect_message(e, "evaluate", describe(in));
  } catch (const std::domain_error& e) {
    expect_message(e, "evaluate", describe(in));
  } catch (const std::exception& e) {
    violation(std::string("evaluate threw ") + typeid(e).name() + " ('" + e.what() +
              "'), not std::invalid_argument or std::domain_error, at " + describe(in));
  }
  return std::nullopt;
}

// ---------------------------------------------------------------- fuzz_scene
// toml++ 3.3.0 (Debian 12) reaches TOML_UNREACHABLE (__builtin_unreachable: undefined behaviour)
// in is_non_ascii_horizontal_whitespace for the code points of its lookup blocks 0, 11 and 63
// (U+00A1..U+0499, U+2C5E..U+3057 but U+3000, U+FB26..U+FEFE) wherever it tests one for
// whitespace: after a value, in a key position, after a line-ending backslash in a multi-line
// string (marzer/tomlplusplus issue #190, fixed upstream by pull request #305). Before parsing,
// each such code point (well-formed UTF-8) is replaced by one of the same UTF-8 length that is
// not affected (U+0500, U+4E00), so that the fuzzer keeps exploring non-ASCII text without
// stopping at that known bug. The predicate is that function's lookup, reproduced.
inline bool tomlpp_190_affected(uint32_t cp) {
  if (cp < 0xA0 || cp > 0xFEFF || cp == 0xA0 || cp == 0x3000 || cp == 0xFEFF) return false;
  const uint64_t block = (cp - 0xA0u) / 0x3FAu;
  if ((1ull << block) & 0x7FFFFFFFFFFFF75Eull) return false;  // "not whitespace" blocks
  return block != 0x05 && block != 0x07;                       // the two blocks with a case
}
inline std::string avoid_tomlpp_190(std::string_view in) {
  std::string out(in);
  auto cont = [&](size_t i) { return i < out.size() && (static_cast<uint8_t>(out[i]) & 0xC0) == 0x80; };
  for (size_t i = 0; i < out.size(); ++i) {
    const uint8_t b = static_cast<uint8_t>(out[i]);
    if (b >= 0xC2 && b <= 0xDF && cont(i + 1)) {
      const uint32_t cp = (b & 0x1Fu) << 6 | (static_cast<uint8_t>(out[i + 1]) & 0x3Fu);
      if (tomlpp_190_affected(cp)) out[i] = '\xD4', out[i + 1] = '\x80';  // U+0500
      i += 1;
    } else if (b >= 0xE0 && b <= 0xEF && cont(i + 1) && cont(i + 2)) {
      const uint32_t cp = (b & 0x0Fu) << 12 | (static_cast<uint8_t>(out[i + 1]) & 0x3Fu) << 6 |
                          (static_cast<uint8_t>(out[i + 2]) & 0x3Fu);
      if (cp >= 0x800 && tomlpp_190_affected(cp)) out[i] = '\xE4', out[i + 1] = '\xB8', out[i + 2] = '\x80';  // U+4E00
      i += 2;
    }
  }
  return out;
}

// parse_scene either returns or throws SceneError whose message starts "<fuzz>, line N: ".
// A scene it accepts has valid cases (scene_cases does not throw) and round-trips: to_toml
// reads back (as "<to_toml>") to a scene with the same to_toml text.
inline void check_scene(const uint8_t* data, size_t size) {
  const std::string text = avoid_tomlpp_190(std::string_view(reinterpret_cast<const char*>(data), size));
  Scene sc;
  try {
    sc = parse_scene(text, "<fuzz>");
  } catch (const SceneError& e) {
    const std::string msg = e.what();
    const std::string prefix = "<fuzz>, line ";
    if (msg.rfind(prefix, 0) != 0 || msg.find(": ", prefix.size()) == std::string::npos ||
        msg.size() <= msg.find(": ", prefix.size()) + 2)
      violation("SceneError without '<fuzz>, line N: message': '" + msg + "'");
    return;
  } catch (const std::exception& e) {
    violation(std::string("parse_scene threw ") + typeid(e).name() + " ('" + e.what() + "'), not gt::SceneError");
  }
  try {
    (void)scene_cases(sc);
  } catch (const std::exception& e) {
    violation(std::string("scene_cases of an accepted scene threw ") + typeid(e).name() + ": " + e.what());
  }
  const std::string t1 = to_toml(sc);
  std::string t2;
  try {
    t2 = to_toml(parse_scene(t1, "<to_toml>"));
  } catch (const std::exception& e) {
    violation(std::string("to_toml of an accepted scene does not read back: ") + e.what() + "\n" + t1);
  }
  if (t1 != t2) violation("to_toml round trip differs:\n" + t1 + "\n---\n" + t2);
}

// ---------------------------------------------------------------- fuzz_evaluate
// Model(p) and evaluate(q) either throw std::invalid_argument / std::domain_error with a message
// naming the value, or return finite s, J, J_leibniz, ν in the range of (3.23) and non-empty
// finite regions; s and the regions do not depend on with_tangent (bit for bit), and only the
// tangent may overflow (what is refused without the tangent is refused with it). The flags
// byte's with_tangent bit is not used here: both are evaluated.
inline void check_evaluation(const ModelInput& in, const Evaluation& ev, bool with_tangent) {
  static const char* const kS[6] = {"s11", "s12", "s21", "s22", "m1", "m2"};
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(ev.s[i])) violation(std::string("evaluate returned ") + kS[i] + " = " + fmt(ev.s[i]) + " at " + describe(in));
  if (with_tangent)
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        if (!std::isfinite(ev.J[i][j]))
          violation("evaluate returned J[" + std::to_string(i) + "][" + std::to_string(j) + "] = " + fmt(ev.J[i][j]) +
                    " at " + describe(in));
        if (!std::isfinite(ev.J_leibniz[i][j]))
          violation("evaluate returned J_leibniz[" + std::to_string(i) + "][" + std::to_string(j) +
                    "] = " + fmt(ev.J_leibniz[i][j]) + " at " + describe(in));
      }
  if (!(ev.nu >= nu_min() && ev.nu <= nu_max()))
    violation("evaluate returned nu = " + fmt(ev.nu) + " outside the range of (3.23) at " + describe(in));
  if (ev.regions.empty()) violation("evaluate returned no regions at " + describe(in));
  for (const Region& g : ev.regions)
    if (!std::isfinite(g.from) || !std::isfinite(g.to))
      violation("evaluate returned a region [" + fmt(g.from) + ", " + fmt(g.to) + ") at " + describe(in));
}

inline void check_evaluate(const uint8_t* data, size_t size) {
  Reader r(data, size);
  const ModelInput in = decode_model_input(r);
  std::optional<Model> model;
  const auto with = evaluate_documented(in, true, model);
  const auto without = evaluate_documented(in, false, model);
  if (with) check_evaluation(in, *with, true);
  if (without) check_evaluation(in, *without, false);
  // Only the tangent may overflow: a state refused without the tangent is refused with it.
  if (with && !without) violation("evaluate succeeds with the tangent but throws without it at " + describe(in));
  if (!with || !without) return;
  for (int i = 0; i < 6; ++i)
    if (std::memcmp(&with->s[i], &without->s[i], sizeof(double)) != 0)
      violation("s[" + std::to_string(i) + "] depends on with_tangent: " + fmt(with->s[i]) + " vs " +
                fmt(without->s[i]) + " at " + describe(in));
  bool same = with->regions.size() == without->regions.size();
  for (size_t k = 0; same && k < with->regions.size(); ++k)
    same = with->regions[k].from == without->regions[k].from && with->regions[k].to == without->regions[k].to &&
           with->regions[k].mode == without->regions[k].mode;
  if (!same) violation("the regions depend on with_tangent at " + describe(in));
}

// ---------------------------------------------------------------- fuzz_regions
// Tolerances of the root checks, relative to S = Σ|c_k| (h evaluated in long double, ~1e-19 S,
// independently of runtime/core/trig_roots.cpp):
constexpr double kZeroTol = 64.0 * DBL_EPSILON;  // |h(r)| <= kZeroTol·S: r is a near-zero of h
constexpr double kSignUlps = 16.0;               // or h changes sign within ±16 ulp of r
constexpr double kMissMargin = 1e-6;             // a sign change between samples has a root within
constexpr int kSamples = 128;                    // the samples' interval widened by this [rad]

inline long double h_ld(const TrigPoly2& c, double theta) {
  const long double t = theta;
  return c[0] + c[1] * std::cos(t) + c[2] * std::sin(t) + c[3] * std::cos(2 * t) + c[4] * std::sin(2 * t);
}

inline std::string describe(const TrigPoly2& c) {
  std::string s = "c = {";
  for (int k = 0; k < 5; ++k) s += (k ? ", " : "") + fmt(c[k]);
  return s + "}";
}

// The roots of trig_roots (or of the subdivision fallback): sorted, in [0, 2π), each a sign
// change or a near-zero of h, and no sign change of h between kSamples points left without a
// root; empty for non-finite coefficients.
inline void check_roots(const TrigPoly2& c, const std::vector<double>& roots, const char* which) {
  const std::string where = std::string(which) + " " + describe(c);
  bool finite = true;
  long double S = 0;
  for (double v : c) {
    finite = finite && std::isfinite(v);
    S += std::abs(static_cast<long double>(v));
  }
  if (!finite) {
    if (!roots.empty()) violation(where + ": roots for non-finite coefficients");
    return;
  }
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  const long double tol = kZeroTol * S;
  for (size_t k = 0; k < roots.size(); ++k) {
    const double x = roots[k];
    if (!(x >= 0.0 && x < kTwoPi)) violation(where + ": root " + fmt(x) + " outside [0, 2 pi)");
    if (k > 0 && !(roots[k - 1] <= x)) violation(where + ": roots not sorted (" + fmt(roots[k - 1]) + ", " + fmt(x) + ")");
    const long double v = h_ld(c, x);
    if (std::abs(v) <= tol) continue;
    const double d = kSignUlps * DBL_EPSILON * std::max(1.0, x);
    const long double a = h_ld(c, x - d), b = h_ld(c, x + d);
    if (a * b <= 0) continue;
    violation(where + ": root " + fmt(x) + " is neither a near-zero (|h| = " + fmt(static_cast<double>(std::abs(v))) +
              " > " + fmt(static_cast<double>(tol)) + ") nor a sign change within +-" + fmt(d));
  }
  if (S == 0) return;
  long double prev = h_ld(c, 0.0);
  for (int k = 1; k <= kSamples; ++k) {
    const double lo = kTwoPi * (k - 1) / kSamples, hi = kTwoPi * k / kSamples;
    const long double cur = k == kSamples ? h_ld(c, 0.0) : h_ld(c, hi);
    if (prev * cur < 0 && std::abs(prev) > tol && std::abs(cur) > tol) {
      bool found = false;
      for (double x : roots)
        found = found || (x >= lo - kMissMargin && x <= hi + kMissMargin) ||
                (k == kSamples && x <= kMissMargin) || (k == 1 && x >= kTwoPi - kMissMargin);
      if (!found)
        violation(where + ": h changes sign on [" + fmt(lo) + ", " + fmt(hi) + "] (h = " +
                  fmt(static_cast<double>(prev)) + ", " + fmt(static_cast<double>(cur)) + ") but no root is there");
    }
    prev = cur;
  }
}

inline bool normal_or_zero(double v) { return v == 0.0 || std::isnormal(v); }

inline void check_trig_roots(Reader& r) {
  TrigPoly2 c;
  for (double& v : c) v = r.coef();
  const std::vector<double> roots = trig_roots(c);
  check_roots(c, roots, "trig_roots");
  check_roots(c, detail::trig_roots_subdivision(c), "trig_roots_subdivision");
  // Invariant under scaling by powers of two, bit for bit (where the scaling is exact).
  const int e = r.i8() % 64;
  TrigPoly2 s;
  bool exact = true;
  for (int k = 0; k < 5; ++k) {
    s[k] = std::ldexp(c[k], e);
    exact = exact && normal_or_zero(c[k]) && normal_or_zero(s[k]) && std::ldexp(s[k], -e) == c[k];
  }
  if (!exact) return;
  const std::vector<double> scaled = trig_roots(s);
  bool same = scaled.size() == roots.size();
  for (size_t k = 0; same && k < roots.size(); ++k) same = std::memcmp(&scaled[k], &roots[k], sizeof(double)) == 0;
  if (!same)
    violation("trig_roots " + describe(c) + " is not invariant under scaling by 2^" + std::to_string(e) + ": " +
              std::to_string(roots.size()) + " vs " + std::to_string(scaled.size()) + " roots");
}

// Whether a boundary function h_c, h_+, h_- is zero at theta to within kZeroTol (a tangency
// inside a region, e.g. h_c = t(sin 2θ − 1), where the mode rule gives another mode at one point).
inline bool near_boundary_zero(const ModelInput& in, double theta) {
  double h[15], dh_dq[90];
  find_law(in.p.law).boundary(in.p.contact(), in.q.data(), h, dh_dq);
  for (int f = 0; f < 3; ++f) {
    const TrigPoly2 c = {h[5 * f], h[5 * f + 1], h[5 * f + 2], h[5 * f + 3], h[5 * f + 4]};
    long double S = 0;
    for (double v : c) S += std::abs(static_cast<long double>(v));
    if (std::abs(h_ld(c, theta)) <= kZeroTol * S) return true;
  }
  return false;
}

// The regions of evaluate: sorted by `from`, from in [0, 2π), from < to <= from + 2π, one region
// is exactly [0, 2π); otherwise neighbours (circularly) differ in mode and meet (to 1e-15·2π),
// the widths sum to 2π (to 1e-14), and at 1/4, 1/2 and 3/4 of a region wider than 1e-6 rad
// Model::contact reports the region's mode, unless a boundary function is zero there to within
// kZeroTol (a tangency: the mode rule gives another mode at that one point).
inline void check_evaluate_regions(Reader& r) {
  const ModelInput in = decode_model_input(r);
  std::optional<Model> model;
  const auto ev = evaluate_documented(in, in.with_tangent, model);
  if (!ev) return;
  check_evaluation(in, *ev, in.with_tangent);
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  const std::vector<Region>& R = ev->regions;
  auto text = [&] {
    std::string s;
    for (const Region& g : R) s += " [" + fmt(g.from) + ", " + fmt(g.to) + ") " + mode_name(g.mode);
    return s + " at " + describe(in);
  };
  if (R.size() == 1) {
    if (!(R[0].from == 0.0 && R[0].to == kTwoPi)) violation("a single region is not [0, 2 pi):" + text());
    return;
  }
  double width = 0;
  for (size_t i = 0; i < R.size(); ++i) {
    const Region& g = R[i];
    const Region& next = R[(i + 1) % R.size()];
    if (!(g.from >= 0.0 && g.from < kTwoPi && g.to > g.from && g.to <= g.from + kTwoPi))
      violation("region " + std::to_string(i) + " out of range:" + text());
    if (i + 1 < R.size() && !(next.from > g.from)) violation("regions not sorted:" + text());
    if (next.mode == g.mode) violation("neighbours of the same mode:" + text());
    if (!(std::abs(std::fmod(g.to, kTwoPi) - next.from) <= 1e-15 * kTwoPi))
      violation("regions " + std::to_string(i) + " and the next do not meet:" + text());
    width += g.to - g.from;
    if (g.to - g.from > 1e-6) {
      for (double f : {0.25, 0.5, 0.75}) {
        const double at = std::fmod(g.from + f * (g.to - g.from), kTwoPi);
        const Mode m = model->contact(in.q, at).mode;
        if (m != g.mode && !near_boundary_zero(in, at))
          violation("contact(" + fmt(at) + ") is " + mode_name(m) + " inside a region of mode " + mode_name(g.mode) +
                    ":" + text());
      }
    }
  }
  if (!(std::abs(width - kTwoPi) <= 1e-14)) violation("the region widths sum to " + fmt(width) + ":" + text());
}

inline void check_regions(const uint8_t* data, size_t size) {
  Reader r(data, size);
  if (r.byte() % 2 == 0) check_trig_roots(r);
  else check_evaluate_regions(r);
}

// ---------------------------------------------------------------- libFuzzer glue
// A Violation is printed and aborts (libFuzzer saves the input as a crash); any other exception
// escapes and terminates, which libFuzzer reports the same way.
template <class Check>
int run_or_abort(Check check, const uint8_t* data, size_t size) {
  try {
    check(data, size);
  } catch (const Violation& v) {
    std::fputs("fuzz check violated: ", stderr);
    std::fputs(v.what(), stderr);
    std::fputc('\n', stderr);
    std::abort();
  }
  return 0;
}

}  // namespace gt::fuzz
