// The worker pool behind evaluate_batch (runtime/core/thread_pool.hpp): pool threads do take
// tasks, every task runs exactly once when several user threads call at once, batches from
// concurrent callers give the one-thread bytes, and a forked child (whose parent's pool threads
// do not exist in it) makes its own pool that works, gets the same bytes and exits (its pool
// joined at exit).
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <thread>
#include <vector>

#include "gt/model.hpp"
#include "runtime/core/thread_pool.hpp"

namespace {

// A batch with statuses other than ok among its points, and its one-thread result.
struct Case {
  gt::Model m{[] {
    gt::ModelParams prm;
    prm.k_s = 300, prm.k_ns = 900, prm.chi = 0.2;
    return prm;
  }()};
  static constexpr std::size_t n = 1000;  // 15 chunks of ≥ 64 points
  std::vector<double> q = std::vector<double>(n * 6);
  std::vector<double> s, J;
  std::vector<gt::Status> st;
  gt::Status first = gt::Status::ok;

  explicit Case(unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> U(-1, 1);
    for (std::size_t i = 0; i < n; ++i)
      for (int k = 0; k < 6; ++k) q[i * 6 + k] = (k < 4 ? 3e-3 : 0.3) * U(rng);
    q[300 * 6 + 1] = std::numeric_limits<double>::quiet_NaN();  // non_finite_input
    q[700 * 6 + 0] = q[700 * 6 + 3] = 0.1;                     // void ratio out of range
    first = run(1, s, J, st);
  }
  // evaluate_batch on fresh outputs and fresh workspaces, two passes (the second warm).
  gt::Status run(int threads, std::vector<double>& s_out, std::vector<double>& J_out,
                 std::vector<gt::Status>& st_out) const {
    s_out.assign(n * 6, -1.0), J_out.assign(n * 36, -1.0), st_out.assign(n, gt::Status::ok);
    std::vector<gt::Workspace> ws(n);
    gt::Batch b;
    b.n = n, b.q = q.data(), b.s = s_out.data(), b.J = J_out.data(), b.status = st_out.data(), b.ws = ws.data();
    b.threads = threads;
    m.evaluate_batch(b);
    return m.evaluate_batch(b);
  }
  bool same(const std::vector<double>& s2, const std::vector<double>& J2, const std::vector<gt::Status>& st2) const {
    for (std::size_t i = 0; i < n; ++i) {
      if (st2[i] != st[i]) return false;
      if (st[i] != gt::Status::ok) continue;  // s, J unspecified there
      if (std::memcmp(&s2[i * 6], &s[i * 6], 6 * sizeof(double)) != 0) return false;
      if (std::memcmp(&J2[i * 36], &J[i * 36], 36 * sizeof(double)) != 0) return false;
    }
    return true;
  }
};

// run_tasks of two tasks where task 0 (the caller's) waits for task 1 to start: only a pool
// thread can start it then. The thread that ran task 1. The wait is bounded (10 s, far above a
// wake-up) so that a pool that does not work fails instead of hanging.
std::thread::id second_task_thread() {
  struct Ctx {
    std::atomic<bool> second_started{false};
    std::thread::id second;
  } ctx;
  gt::detail::run_tasks(
      [](void* c, unsigned i) noexcept {
        Ctx& x = *static_cast<Ctx*>(c);
        if (i == 1) {
          x.second = std::this_thread::get_id();
          x.second_started = true;
          return;
        }
        const auto t0 = std::chrono::steady_clock::now();
        while (!x.second_started && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(10))
          std::this_thread::yield();
      },
      &ctx, 2);
  return ctx.second;
}

}  // namespace

TEST_CASE("batch pool: a pool thread takes the task the caller does not reach", "[material][batch]") {
  const std::thread::id second = second_task_thread();
  if (gt::detail::pool_cpus() >= 2) {
    CHECK(second != std::this_thread::get_id());
    CHECK(gt::detail::pool_threads() >= 1);
  } else {  // one CPU (taskset -c 0): no pool thread, the caller runs both
    CHECK(second == std::this_thread::get_id());
  }
}

TEST_CASE("batch pool: user threads calling at once each get every task run exactly once", "[material][batch]") {
  constexpr int kUsers = 4, kCalls = 300;
  std::atomic<int> bad{0};
  std::vector<std::thread> users;
  for (int u = 0; u < kUsers; ++u)
    users.emplace_back([&, u] {
      for (int c = 0; c < kCalls; ++c) {
        const unsigned count = 1 + static_cast<unsigned>(c + u) % 9;
        std::atomic<int> runs[9] = {};
        gt::detail::run_tasks([](void* x, unsigned i) noexcept { static_cast<std::atomic<int>*>(x)[i]++; }, runs,
                              count);
        // run_tasks returned: every task has finished, none is left running on a pool thread.
        for (unsigned i = 0; i < 9; ++i) bad += runs[i].load() != (i < count ? 1 : 0);
      }
    });
  for (auto& t : users) t.join();
  CHECK(bad == 0);
}

TEST_CASE("batch pool: concurrent batches from two user threads give the one-thread bytes", "[material][batch]") {
  const Case a(21), b(22);
  REQUIRE(a.first == gt::Status::non_finite_input);  // the mixed statuses are there
  std::atomic<int> differ{0}, wrong_status{0};
  auto user = [&](const Case& c, int threads) {
    std::vector<double> s, J;
    std::vector<gt::Status> st;
    for (int k = 0; k < 20; ++k) {
      wrong_status += c.run(threads, s, J, st) != c.first;
      differ += !c.same(s, J, st);
    }
  };
  std::thread t1(user, std::cref(a), 2), t2(user, std::cref(b), 3);
  user(a, 8);  // and the main thread too
  t1.join(), t2.join();
  CHECK(wrong_status == 0);
  CHECK(differ == 0);
}

TEST_CASE("batch pool: a forked child makes its own pool, gets the same bytes and exits", "[material][batch]") {
  const Case c(23);
  std::vector<double> s, J;
  std::vector<gt::Status> st;
  REQUIRE(c.run(2, s, J, st) == c.first);  // the parent's pool exists now
  REQUIRE(c.same(s, J, st));
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    alarm(60);  // a child waiting on its parent's threads would hang: SIGALRM ends it (a failure)
    int rc = 0;
    if (c.run(2, s, J, st) != c.first) rc = 11;
    else if (!c.same(s, J, st)) rc = 12;
    // The parent's pool thread is not in the child: without a pool of its own the caller would
    // run every chunk (right bytes, no second thread).
    else if (gt::detail::pool_cpus() >= 2 && second_task_thread() == std::this_thread::get_id()) rc = 13;
    std::exit(rc);  // static destructors: the child's pool stops and is joined
  }
  int wst = 0;
  REQUIRE(waitpid(pid, &wst, 0) == pid);
  INFO("child: exited " << WIFEXITED(wst) << ", code " << WEXITSTATUS(wst) << ", signal "
                        << (WIFSIGNALED(wst) ? WTERMSIG(wst) : 0)
                        << " (11: batch status, 12: bytes differ, 13: no pool thread ran in the child;"
                           " signal 14: hung)");
  CHECK(WIFEXITED(wst));
  CHECK(WEXITSTATUS(wst) == 0);
}
