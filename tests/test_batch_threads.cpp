// evaluate_batch when the operating system refuses a thread: the chunks that have no thread run
// on the calling thread, with results bit for bit those of a one-thread batch. The refusal is
// real, not simulated: a forked child lowers its address-space limit (RLIMIT_AS, which binds
// root too) below what a new thread stack needs, after taking every cached stack with threads
// that it keeps blocked, so pthread_create fails inside evaluate_batch.
#include <catch2/catch.hpp>

// The sanitizers reserve terabytes of shadow memory and map more on demand: an address-space
// limit would stop them, not the thread. The release suite runs this test.
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <condition_variable>
#include <cstring>
#include <fstream>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

#include "gt/model.hpp"

namespace {

// Exit codes of the child, each a distinct way to fail.
enum Child : int { equal = 0, not_provoked = 10, batch_status = 11, differs = 12, still_limited_lost = 13 };

long address_space_bytes() {
  std::ifstream f("/proc/self/statm");
  long pages = 0;
  f >> pages;  // total program size in pages
  return pages * sysconf(_SC_PAGESIZE);
}

int child(const gt::Model& m, gt::Batch b, const std::vector<double>& s_ref, std::vector<double>& s) {
  std::mutex mu;
  std::condition_variable cv;
  bool release = false;
  std::vector<std::thread> blockers;
  blockers.reserve(4096);  // before the limit: push_back must not allocate under it
  // A limit 1 MiB above what is mapped now: less than one default thread stack (8 MiB).
  const rlimit lim{static_cast<rlim_t>(address_space_bytes() + (1L << 20)), RLIM_INFINITY};
  if (setrlimit(RLIMIT_AS, &lim) != 0) return not_provoked;
  // Take every stack glibc has cached from the parent's earlier threads; then a new thread
  // needs a new mapping, which the limit refuses.
  bool refused = false;
  for (int i = 0; i < 4096 && !refused; ++i) {
    try {
      blockers.emplace_back([&] {
        std::unique_lock<std::mutex> l(mu);
        cv.wait(l, [&] { return release; });
      });
    } catch (...) {  // std::system_error (EAGAIN), or bad_alloc for the thread's state
      refused = true;
    }
  }
  int rc = equal;
  if (!refused) {
    rc = not_provoked;
  } else {
    if (m.evaluate_batch(b) != gt::Status::ok) rc = batch_status;
    else if (std::memcmp(s.data(), s_ref.data(), s.size() * sizeof(double)) != 0) rc = differs;
    // The batch ran under the same refusal: a thread still cannot be made.
    try {
      std::thread t([] {});
      t.join();
      rc = still_limited_lost;
    } catch (...) {
    }
  }
  {
    std::lock_guard<std::mutex> l(mu);
    release = true;
  }
  cv.notify_all();
  for (auto& t : blockers) t.join();
  return rc;
}

}  // namespace

TEST_CASE("material point: a batch whose threads the system refuses runs them on the caller, same bits",
          "[material][batch]") {
  const gt::Model m{gt::ModelParams{}};
  constexpr std::size_t n = 4 * 512;  // 4 threads' worth (evaluate_batch: ≥ 64 points a thread)
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<double> q(n * 6);
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 6; ++k) q[i * 6 + k] = (k < 4 ? 2e-3 : 0.2) * U(rng);
  std::vector<double> s_ref(n * 6), s(n * 6, -1.0);
  gt::Batch b;
  b.n = n, b.q = q.data(), b.q_stride = 6, b.s_stride = 6, b.threads = 1;
  b.s = s_ref.data();
  REQUIRE(m.evaluate_batch(b) == gt::Status::ok);
  b.s = s.data(), b.threads = 4;
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) _exit(child(m, b, s_ref, s));
  int wst = 0;
  REQUIRE(waitpid(pid, &wst, 0) == pid);
  REQUIRE(WIFEXITED(wst));
  INFO("child exit code " << WEXITSTATUS(wst) << " (10: no refusal provoked, 11: batch status, 12: results "
       "differ from one thread, 13: the limit was lost)");
  CHECK(WEXITSTATUS(wst) == equal);
}

#endif
