// libFuzzer target: the scene parser (parse_scene, scene_cases, to_toml round trip) on arbitrary bytes.
// The check is gt::fuzz::check_scene (fuzz/fuzz_checks.hpp), shared with tests/test_fuzz_regressions.cpp.
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return gt::fuzz::run_or_abort(gt::fuzz::check_scene, data, size);
}
