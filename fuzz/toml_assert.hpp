// Forced include (-include) of the fuzz build's runtime sources, before toml++ (compiled there
// header-only): toml++'s debug assertions stay on and abort, so that the fuzzer reports them,
// except the preconditions on the current character (*cp) at the entry of toml++ 3.3.0's parse
// functions, which its parser violates on malformed input: "[," and "[[[1]]]" reach parse_key
// with a character that starts no key (fixed upstream, marzer/tomlplusplus pull request #301),
// "x = [{ a = 0 }, }]" reaches parse_value at a value terminator. Each of those functions checks
// the character again and reports a parse_error, which is what the library this project links
// (Debian's, assertions off, built by GCC, where TOML_ASSERT_ASSUME is a no-op) does. Such
// inputs are kept in fuzz/regressions/fuzz_scene/. (Built by clang without assertions, toml++
// would turn these preconditions into __builtin_assume: undefined behaviour.)
#pragma once
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace gt::fuzz {
inline void toml_assert_failed(const char* expr, const char* file, int line) {
  if (std::strstr(file, "toml++/impl/parser.inl") && std::strstr(expr, "*cp")) return;  // see above
  std::fprintf(stderr, "%s:%d: toml++ assertion failed: %s\n", file, line, expr);
  std::abort();
}
}  // namespace gt::fuzz

#define TOML_ASSERT(expr) ((expr) ? static_cast<void>(0) : ::gt::fuzz::toml_assert_failed(#expr, __FILE__, __LINE__))
