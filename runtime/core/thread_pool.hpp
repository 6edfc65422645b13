// The worker threads behind Model::evaluate_batch (internal, not installed): one pool per
// process, started on first use and kept, so that a batch call costs a wake-up, not a thread
// start (bench_material: per-call threads gave 2 threads 1.0x one thread at 256 points a call).
#pragma once

namespace gt::detail {

// One task of a call: task(ctx, i) for i in [0, count).
using Task = void (*)(void* ctx, unsigned i) noexcept;

// Runs task(ctx, i) for every i in [0, count) and returns when all have finished. The calling
// thread runs task 0, then claims whatever tasks no pool thread has taken yet; pool threads
// (up to count - 1, and fewer than pool_cpus()) take the others. Tasks run whole and
// on one thread each, so what a task computes does not depend on which thread runs it or on
// how many helped. Never throws, never waits for other callers' tasks: if the pool cannot be
// made (no memory, no threads) or every pool thread is busy, the caller runs the tasks itself.
// Safe to call from several threads at once, and after fork() (a child makes its own pool:
// the parent's threads are not in it). Allocates only while starting pool threads (when
// count - 1 exceeds those running and there are more CPUs).
void run_tasks(Task task, void* ctx, unsigned count) noexcept;

// The CPUs the process may run on (its affinity mask; else the hardware threads): the pool
// has at most one thread fewer, so that under taskset -c 0 (or an MPI rank bound to one core)
// a batch runs on the caller alone instead of two threads spinning on one CPU.
unsigned pool_cpus() noexcept;

// The pool threads running in this process now (tests and benchmarks).
unsigned pool_threads() noexcept;

}  // namespace gt::detail
