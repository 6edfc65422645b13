// libFuzzer target: trig_roots (and its subdivision fallback) on arbitrary coefficients, and the regions of Model::evaluate.
// The check is gt::fuzz::check_regions (fuzz/fuzz_checks.hpp), shared with tests/test_fuzz_regressions.cpp.
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return gt::fuzz::run_or_abort(gt::fuzz::check_regions, data, size);
}
