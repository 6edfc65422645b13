// The error of a result file that cannot be written (the run stops): thrown by the atomic
// writers (atomic_file.hpp) and by the interrupt cleanup's bookkeeping (interrupts.hpp).
#pragma once
#include <stdexcept>

namespace gt {

struct OutputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace gt
