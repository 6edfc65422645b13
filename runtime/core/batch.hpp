// Model::evaluate_batch with its thread rule and threads chosen (internal: bench_material
// compares the pool against the per-call threads it replaced).
#pragma once
#include <cstddef>

#include "gt/model.hpp"

namespace gt::detail {

enum class BatchThreads {
  pool,      // the process's worker pool (runtime/core/thread_pool.hpp): what evaluate_batch uses
  per_call,  // a std::thread started per chunk and call, joined before return (the earlier way)
};

// The points per thread below which evaluate_batch uses fewer threads than asked.
inline constexpr std::size_t kMinPointsPerThread = 64;

// evaluate_batch with at most one thread per `min_points_per_thread` points (>= 1), the
// threads of `how`. The same checks, partition and results as Model::evaluate_batch.
Status evaluate_batch(const Model& m, const Batch& b, Kernels kernels, BatchThreads how,
                      std::size_t min_points_per_thread) noexcept;

}  // namespace gt::detail
