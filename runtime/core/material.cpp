// The material-point API of gt/model.hpp: status codes, evaluate_point, evaluate_batch.
#include <algorithm>
#include <cmath>
#include <functional>
#include <thread>

#include "runtime/core/batch.hpp"
#include "runtime/core/model_internals.hpp"
#include "runtime/core/thread_pool.hpp"

namespace gt {

const char* status_name(Status s) noexcept {
  switch (s) {
    case Status::ok: return "ok";
    case Status::non_finite_input: return "non_finite_input";
    case Status::void_ratio_out_of_range: return "void_ratio_out_of_range";
    case Status::response_overflow: return "response_overflow";
    case Status::iteration_limit: return "iteration_limit";
    case Status::invalid_argument: return "invalid_argument";
    case Status::region_capacity: return "region_capacity";
  }
  return "unknown_status";
}

const char* status_message(Status s) noexcept {
  switch (s) {
    case Status::ok: return "ok";
    case Status::non_finite_input: return "a component of the state q is NaN or infinite";
    case Status::void_ratio_out_of_range:
      return "the void ratio (3.25) of the state is outside the range of (3.23), where 0 <= N <= 6";
    case Status::response_overflow:
      return "the stress, couple stress, tangent or a boundary function is not finite in double";
    case Status::iteration_limit: return "a bounded iteration of the root finder reached its bound";
    case Status::invalid_argument: return "a required pointer is null, or a count or stride is invalid";
    case Status::region_capacity: return "the region buffer is too small for the regions of this state";
  }
  return "unknown status code";
}

Status Model::evaluate_point(const double* q, double* s, double* J, RegionBuffer* regions, PointInfo* info,
                             Workspace* ws, Kernels kernels) const noexcept {
  if (!q || !s) return Status::invalid_argument;
  if (regions && regions->capacity < 0) return Status::invalid_argument;
  return ModelInternals::evaluate(*this, q, s, J, nullptr, regions, info, ws, kernels == Kernels::automatic, nullptr);
}

namespace {

constexpr unsigned kMaxThreads = 256;  // a batch uses no more threads than this

// Points [lo, hi) of the batch; the status of each to b.status, the first failure to *first.
struct Chunk {
  std::size_t lo = 0, hi = 0;
  Status first = Status::ok;
  std::size_t first_i = 0;
};

void run_chunk(const Model& model, const Batch& b, Kernels kernels, Chunk& c) noexcept {
  c.first = Status::ok;
  c.first_i = b.n;
  for (std::size_t i = c.lo; i < c.hi; ++i) {
    const auto k = static_cast<std::ptrdiff_t>(i);
    const Status st = model.evaluate_point(b.q + k * b.q_stride, b.s + k * b.s_stride,
                                           b.J ? b.J + k * b.J_stride : nullptr, nullptr, nullptr,
                                           b.ws ? b.ws + i : nullptr, kernels);
    if (b.status) b.status[i] = st;
    if (b.status_code) b.status_code[i] = static_cast<int>(st);
    if (st != Status::ok && c.first_i == b.n) c.first = st, c.first_i = i;
  }
}

// One call's chunks, as the pool's tasks see them.
struct Chunks {
  const Model& model;
  const Batch& b;
  Kernels kernels;
  Chunk* chunk;
};

void run_chunk_task(void* ctx, unsigned t) noexcept {
  const Chunks& c = *static_cast<const Chunks*>(ctx);
  run_chunk(c.model, c.b, c.kernels, c.chunk[t]);
}

// The chunks 1.. on std::threads started here (chunk 0 and any whose thread could not be
// started on the calling thread): what evaluate_batch did before the pool.
void run_per_call_threads(const Model& m, const Batch& b, Kernels kernels, Chunk* chunks, unsigned threads) noexcept {
  std::thread started_threads[kMaxThreads];
  unsigned started = 1;  // chunk 0 is the caller's
  try {
    for (; started < threads; ++started)
      started_threads[started] = std::thread(run_chunk, std::cref(m), std::cref(b), kernels, std::ref(chunks[started]));
  } catch (...) {
    // std::thread failed (std::system_error, or bad_alloc): the chunks from `started` on run
    // here, after chunk 0, in the same way.
  }
  run_chunk(m, b, kernels, chunks[0]);
  for (unsigned t = started; t < threads; ++t) run_chunk(m, b, kernels, chunks[t]);
  for (unsigned t = 1; t < started; ++t) started_threads[t].join();
}

}  // namespace

Status detail::evaluate_batch(const Model& m, const Batch& b, Kernels kernels, BatchThreads how,
                              std::size_t min_points_per_thread) noexcept {
  if (b.n == 0) return Status::ok;
  if (!b.q || !b.s || b.q_stride < 6 || b.s_stride < 6 || (b.J && b.J_stride < 36) || b.threads < 0)
    return Status::invalid_argument;
  unsigned threads = b.threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : unsigned(b.threads);
  // No thread for fewer than min_points_per_thread points: waking it and handing over the
  // chunk must stay a small part of the chunk's work. Results do not depend on the thread
  // count, only the time does.
  const std::size_t per_thread = std::max<std::size_t>(1, min_points_per_thread);
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, std::max<std::size_t>(1, b.n / per_thread)));
  if (threads <= 1) {
    Chunk c{0, b.n};
    run_chunk(m, b, kernels, c);
    return c.first;
  }
  // Contiguous chunks, one per thread asked (the calling thread takes chunk 0); each point is
  // independent, so the results do not depend on the thread count nor on which thread runs a
  // chunk. A fixed array of chunks (at most kMaxThreads; more threads than that are not used)
  // keeps this allocation-free.
  threads = std::min(threads, kMaxThreads);
  Chunk chunks[kMaxThreads];
  for (unsigned t = 0; t < threads; ++t) chunks[t] = Chunk{b.n * t / threads, b.n * (t + 1) / threads};
  if (how == BatchThreads::pool) {
    Chunks c{m, b, kernels, chunks};
    run_tasks(run_chunk_task, &c, threads);
  } else {
    run_per_call_threads(m, b, kernels, chunks, threads);
  }
  for (unsigned t = 0; t < threads; ++t)
    if (chunks[t].first != Status::ok) return chunks[t].first;  // chunks in index order
  return Status::ok;
}

Status Model::evaluate_batch(const Batch& b, Kernels kernels) const noexcept {
  return detail::evaluate_batch(*this, b, kernels, detail::BatchThreads::pool, detail::kMinPointsPerThread);
}

}  // namespace gt
