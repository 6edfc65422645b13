// The process-wide worker pool of thread_pool.hpp.
//
// A call posts a Job (on the caller's stack) to a list of jobs with tasks left; pool threads
// and the caller claim tasks from it under one mutex; each finished task is counted in the job.
// Pool threads spin a short while for the next job before they sleep (a finite-element loop
// calls the batch again soon, and waking a sleeping thread takes a system call on each side and
// the scheduler's delay); the caller spins a short while for the last task, then sleeps.
#include "runtime/core/thread_pool.hpp"

#include <pthread.h>
#include <sched.h>
#include <signal.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <new>
#include <thread>
#include <vector>

namespace gt::detail {

namespace {

// How long a pool thread looks for a new job before it sleeps, and a caller waits for the
// pool's tasks before it sleeps: longer than the gap between two batch calls of a loop over
// steps, short enough that an idle pool costs nothing noticeable.
constexpr std::chrono::microseconds kIdleSpin{200};
constexpr std::chrono::microseconds kWaitSpin{200};
constexpr unsigned kMaxPoolThreads = 255;  // evaluate_batch uses at most 256 threads a call

inline void cpu_relax() noexcept {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}

// True once done() is; false if it is not after `limit`.
template <class Done>
bool spin_until(Done done, std::chrono::microseconds limit) noexcept {
  const auto t0 = std::chrono::steady_clock::now();
  for (unsigned i = 1;; ++i) {
    if (done()) return true;
    cpu_relax();
    if (i % 64 == 0 && std::chrono::steady_clock::now() - t0 > limit) return done();
  }
}

struct Job {
  Task task;
  void* ctx;
  unsigned count;
  unsigned next = 1;              // the next task nobody has claimed (under Pool::m_); 0 is the caller's
  std::atomic<unsigned> done{0};  // tasks finished by pool threads
  Job* link = nullptr;            // the next job with unclaimed tasks (under Pool::m_)
};

class Pool {
 public:
  explicit Pool(unsigned cpus) : cap_(cpus == 0 ? kMaxPoolThreads : std::min(cpus - 1, kMaxPoolThreads)) {}
  Pool(const Pool&) = delete;
  Pool& operator=(const Pool&) = delete;

  // Starts pool threads up to min(want, CPUs - 1); returns how many run.
  unsigned grow(unsigned want) noexcept {
    want = std::min(want, cap_);
    if (started_.load(std::memory_order_acquire) >= want) return started_.load(std::memory_order_relaxed);
    std::lock_guard<std::mutex> g(grow_m_);
    // Pool threads run no signal handler: they start with every signal blocked.
    sigset_t all, old;
    sigfillset(&all);
    const bool masked = pthread_sigmask(SIG_SETMASK, &all, &old) == 0;
    try {
      threads_.reserve(cap_);
      while (threads_.size() < want) {
        threads_.emplace_back([this] { work(); });
        started_.store(static_cast<unsigned>(threads_.size()), std::memory_order_release);
      }
    } catch (...) {
      // std::system_error (no thread) or bad_alloc: keep the threads started; the caller runs
      // the tasks they would have taken. A later call tries again.
    }
    if (masked) pthread_sigmask(SIG_SETMASK, &old, nullptr);
    return started_.load(std::memory_order_relaxed);
  }

  void run(Job& job) noexcept {
    {
      std::lock_guard<std::mutex> l(m_);
      Job** end = &head_;
      while (*end) end = &(*end)->link;
      *end = &job;
    }
    posted_.fetch_add(1);
    if (sleepers_.load() != 0) posted_.notify_all();
    job.task(job.ctx, 0);
    unsigned mine = 1;
    for (;;) {
      unsigned i;
      {
        std::lock_guard<std::mutex> l(m_);
        if (job.next == job.count) break;
        i = claim(job);
      }
      job.task(job.ctx, i);
      ++mine;
    }
    // The tasks the pool threads claimed; they finish them (no task waits on anything).
    const unsigned theirs = job.count - mine;
    const auto all_in = [&] { return job.done.load(std::memory_order_acquire) == theirs; };
    if (spin_until(all_in, kWaitSpin)) return;
    for (;;) {
      waiters_.fetch_add(1);
      const unsigned seen = finished_.load();  // before the check: a task finished later changes it
      const bool in = all_in();
      if (!in) finished_.wait(seen);
      waiters_.fetch_sub(1);
      if (in || all_in()) return;
    }
  }

  // At exit: the pool threads leave (each after its task, if any) and are joined.
  void shut_down() noexcept {
    {
      std::lock_guard<std::mutex> l(m_);
      stop_ = true;
    }
    posted_.fetch_add(1);
    posted_.notify_all();
    std::lock_guard<std::mutex> g(grow_m_);
    for (std::thread& t : threads_) t.join();
    threads_.clear();
    started_.store(0);
  }

  unsigned running() const noexcept { return started_.load(std::memory_order_acquire); }

  Pool* abandoned = nullptr;  // a parent's pools, kept reachable in a forked child

 private:
  // Task `next` of `job` (under m_); the job leaves the list when its last task is claimed.
  unsigned claim(Job& job) noexcept {
    const unsigned i = job.next++;
    if (job.next == job.count) {
      Job** p = &head_;
      while (*p != &job) p = &(*p)->link;
      *p = job.link;
    }
    return i;
  }

  void work() noexcept {
    unsigned seen = posted_.load();  // before looking at the list: a job posted later changes it
    for (;;) {
      Job* job = nullptr;
      unsigned i = 0;
      {
        std::lock_guard<std::mutex> l(m_);
        if (stop_) return;
        if (head_) job = head_, i = claim(*head_);
      }
      if (job) {
        job->task(job->ctx, i);
        job->done.fetch_add(1);  // the last access to *job: its caller may return once it sees this
        finished_.fetch_add(1);
        if (waiters_.load() != 0) finished_.notify_all();
      } else if (!spin_until([&] { return posted_.load(std::memory_order_relaxed) != seen; }, kIdleSpin)) {
        sleepers_.fetch_add(1);
        posted_.wait(seen);  // returns at once if a job was posted since `seen`
        sleepers_.fetch_sub(1);
      }
      seen = posted_.load();
    }
  }

  const unsigned cap_;
  std::mutex m_;            // the job list, claims, stop_
  Job* head_ = nullptr;     // jobs with unclaimed tasks, oldest first
  bool stop_ = false;
  std::atomic<unsigned> posted_{0};    // jobs posted (and the stop): pool threads wait on it
  std::atomic<unsigned> sleepers_{0};  // pool threads asleep on posted_, or going to sleep
  std::atomic<unsigned> finished_{0};  // tasks finished by pool threads: callers wait on it
  std::atomic<unsigned> waiters_{0};   // callers asleep on finished_, or going to sleep
  std::mutex grow_m_;                  // threads_
  std::vector<std::thread> threads_;
  std::atomic<unsigned> started_{0};
};

std::atomic<Pool*> g_pool{nullptr};
Pool* g_abandoned = nullptr;  // written only in a forked child, single-threaded there

// In a forked child the parent's pool threads do not exist (and its mutexes may be held): the
// child forgets the pool, never touching it, and makes its own on its first batch.
void forget_pool_in_child() noexcept {
  if (Pool* p = g_pool.exchange(nullptr)) {
    p->abandoned = g_abandoned;
    g_abandoned = p;
  }
}

// The CPUs this process may run on (its affinity mask: taskset, cpusets, an MPI rank bound to
// its cores), else the hardware threads: pool threads beyond it would share a CPU with the
// caller and spin against it.
unsigned cpus() noexcept {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof set, &set) == 0) return static_cast<unsigned>(CPU_COUNT(&set));
  return std::thread::hardware_concurrency();
}

Pool* pool() noexcept {
  Pool* p = g_pool.load(std::memory_order_acquire);
  if (p) return p;
  // Without the fork handler (pthread_atfork failed: no memory) a forked child would wait for
  // threads it does not have: no pool then, the callers run their tasks.
  static const bool forks_handled = pthread_atfork(nullptr, nullptr, forget_pool_in_child) == 0;
  if (!forks_handled) return nullptr;
  Pool* fresh = new (std::nothrow) Pool(cpus());
  if (!fresh) return nullptr;
  if (!g_pool.compare_exchange_strong(p, fresh)) {
    delete fresh;  // another thread made it first
    return p;
  }
  return fresh;
}

struct ShutDownAtExit {
  ~ShutDownAtExit() {
    if (Pool* p = g_pool.exchange(nullptr)) {
      p->shut_down();
      delete p;
    }
  }
} g_shut_down_at_exit;

}  // namespace

void run_tasks(Task task, void* ctx, unsigned count) noexcept {
  Pool* p = count > 1 ? pool() : nullptr;
  if (!p || p->grow(count - 1) == 0) {
    for (unsigned i = 0; i < count; ++i) task(ctx, i);
    return;
  }
  Job job{task, ctx, count};
  p->run(job);
}

unsigned pool_cpus() noexcept { return cpus(); }

unsigned pool_threads() noexcept {
  const Pool* p = g_pool.load(std::memory_order_acquire);
  return p ? p->running() : 0;
}

}  // namespace gt::detail
