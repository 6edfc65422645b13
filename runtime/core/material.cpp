// The material-point API of gt/model.hpp: status codes, evaluate_point, evaluate_batch.
#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <thread>
#include <vector>

#include "gt/model.hpp"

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

// First implementation over evaluate(): correct, but it allocates (the region vector) and
// catches. To be replaced by the allocation-free path.
Status Model::evaluate_point(const double* q, double* s, double* J, RegionBuffer* regions, PointInfo* info,
                             Workspace* ws, Kernels kernels) const noexcept {
  if (!q || !s) return Status::invalid_argument;
  State x;
  for (int i = 0; i < 6; ++i) {
    x[i] = q[i];
    if (!std::isfinite(x[i])) return Status::non_finite_input;
  }
  try {
    const Evaluation ev = evaluate(x, J != nullptr, kernels == Kernels::automatic);
    for (int i = 0; i < 6; ++i) s[i] = ev.s[i];
    if (J)
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j) J[6 * i + j] = ev.J[i][j];
    if (info) *info = PointInfo{ev.nu, ev.reduced_kernel, false};
    if (ws) ws->valid = false;
    if (regions) {
      regions->count = static_cast<int>(ev.regions.size());
      if (regions->count > regions->capacity || (!regions->data && regions->count > 0))
        return Status::region_capacity;
      std::copy(ev.regions.begin(), ev.regions.end(), regions->data);
    }
    return Status::ok;
  } catch (const std::domain_error&) {
    return Status::void_ratio_out_of_range;
  } catch (const std::invalid_argument&) {
    return Status::response_overflow;  // the only invalid_argument left: a non-finite result
  } catch (...) {
    return Status::iteration_limit;
  }
}

Status Model::evaluate_batch(const Batch& b, Kernels kernels) const noexcept {
  if (b.n == 0) return Status::ok;
  if (!b.q || !b.s || b.q_stride < 6 || b.s_stride < 6 || (b.J && b.J_stride < 36) || b.threads < 0)
    return Status::invalid_argument;
  auto one = [&](std::size_t i) {
    return evaluate_point(b.q + static_cast<std::ptrdiff_t>(i) * b.q_stride,
                          b.s + static_cast<std::ptrdiff_t>(i) * b.s_stride,
                          b.J ? b.J + static_cast<std::ptrdiff_t>(i) * b.J_stride : nullptr, nullptr, nullptr,
                          b.ws ? b.ws + i : nullptr, kernels);
  };
  unsigned threads = b.threads == 0 ? std::max(1u, std::thread::hardware_concurrency()) : unsigned(b.threads);
  threads = static_cast<unsigned>(std::min<std::size_t>(threads, b.n));
  Status first = Status::ok;
  std::size_t first_i = b.n;
  if (threads <= 1) {
    for (std::size_t i = 0; i < b.n; ++i) {
      const Status st = one(i);
      if (b.status) b.status[i] = st;
      if (st != Status::ok && i < first_i) first = st, first_i = i;
    }
    return first;
  }
  // Contiguous chunks, one per thread; each point is independent, so the result does not
  // depend on the thread count. (std::thread may throw: then fall back to one thread.)
  std::vector<Status> firsts(threads, Status::ok);
  std::vector<std::size_t> first_is(threads, b.n);
  try {
    std::vector<std::thread> pool;
    pool.reserve(threads);
    for (unsigned t = 0; t < threads; ++t) {
      pool.emplace_back([&, t] {
        const std::size_t lo = b.n * t / threads, hi = b.n * (t + 1) / threads;
        for (std::size_t i = lo; i < hi; ++i) {
          const Status st = one(i);
          if (b.status) b.status[i] = st;
          if (st != Status::ok && i < first_is[t]) firsts[t] = st, first_is[t] = i;
        }
      });
    }
    for (auto& th : pool) th.join();
  } catch (...) {
    Batch single = b;
    single.threads = 1;
    return evaluate_batch(single, kernels);
  }
  for (unsigned t = 0; t < threads; ++t)
    if (first_is[t] < first_i) first = firsts[t], first_i = first_is[t];
  return first;
}

}  // namespace gt
