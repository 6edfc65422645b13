// libFuzzer target: Model(params) and Model::evaluate over arbitrary states and parameters.
// The check is gt::fuzz::check_evaluate (fuzz/fuzz_checks.hpp), shared with tests/test_fuzz_regressions.cpp.
#include <cstddef>
#include <cstdint>

#include "fuzz/fuzz_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return gt::fuzz::run_or_abort(gt::fuzz::check_evaluate, data, size);
}
