#include "runtime/io/interrupts.hpp"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <ctime>

#include <sys/wait.h>
#include <unistd.h>

#include "runtime/io/output_error.hpp"

namespace gt {

namespace {

PendingPath g_tmp;         // the temporary file being written (write_file_atomic, the probe)
PendingPath g_incomplete;  // summary.json of a run that has not finished (plots "pending")
std::atomic<pid_t> g_child{0};
volatile std::sig_atomic_t g_stderr_tty = 0;
char g_program[64] = "shearband";  // the program the messages name (install_interrupt_cleanup)
static_assert(std::atomic<pid_t>::is_always_lock_free);

constexpr int kCleanupSignals[] = {SIGINT, SIGTERM, SIGHUP};

void write_stderr(const char* m) {
  const ssize_t n = ::write(STDERR_FILENO, m, std::strlen(m));
  (void)n;
}

void signal_handler(int sig) {
  cleanup_pending_output(sig);
  const char* m = sig == SIGINT    ? ": interrupted (SIGINT): temporary files removed, exit status 130\n"
                  : sig == SIGTERM ? ": terminated (SIGTERM): temporary files removed, exit status 143\n"
                                   : ": hung up (SIGHUP): temporary files removed, exit status 129\n";
  if (g_stderr_tty) write_stderr("\r\033[K");  // clear a progress line first
  char line[160];  // one write: the line stays whole beside other ranks' output
  const size_t np = std::strlen(g_program), nm = std::strlen(m);
  std::memcpy(line, g_program, np);
  std::memcpy(line + np, m, nm + 1);
  write_stderr(line);
  ::_exit(128 + sig);  // 130 for SIGINT, 143 for SIGTERM, 129 for SIGHUP
}

}  // namespace

void PendingPath::arm(const std::string& p) {
  if (p.size() + 1 > sizeof path_) throw OutputError("path too long: " + p);
  set_ = 0;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  std::memcpy(path_, p.c_str(), p.size() + 1);
  std::atomic_signal_fence(std::memory_order_seq_cst);
  set_ = 1;
}

void PendingPath::disarm() {
  std::atomic_signal_fence(std::memory_order_seq_cst);
  set_ = 0;
}

void PendingPath::remove_if_armed() const noexcept {
  if (set_) ::unlink(path_);
}

PendingPath& pending_temp_file() { return g_tmp; }
PendingPath& pending_summary() { return g_incomplete; }

void set_pending_child(pid_t pid) noexcept { g_child.store(pid); }

void sleep_ms(long ms) noexcept {
  timespec ts{ms / 1000, (ms % 1000) * 1000000L};
  while (::nanosleep(&ts, &ts) != 0 && errno == EINTR) {
  }
}

void stop_child(pid_t c, int sig, long grace_ms) noexcept {
  ::kill(c, sig);
  for (long waited = 0;; waited += 10) {
    const pid_t r = ::waitpid(c, nullptr, WNOHANG);
    if (r == c || (r < 0 && errno != EINTR)) return;
    if (waited >= grace_ms) break;
    sleep_ms(10);
  }
  ::kill(c, SIGKILL);
  while (::waitpid(c, nullptr, 0) < 0 && errno == EINTR) {
  }
}

void cleanup_pending_output(int sig) noexcept {
  g_tmp.remove_if_armed();
  g_incomplete.remove_if_armed();
  const pid_t c = g_child.load();
  if (c > 0) stop_child(c, sig, 5000);
}

void install_interrupt_cleanup(const char* program) {
  std::strncpy(g_program, program, sizeof g_program - 1);
  g_stderr_tty = ::isatty(STDERR_FILENO) == 1;
  struct sigaction sa {};
  sa.sa_handler = signal_handler;
  sigemptyset(&sa.sa_mask);
  for (int sig : kCleanupSignals) sigaddset(&sa.sa_mask, sig);  // one cleanup at a time
  for (int sig : kCleanupSignals) ::sigaction(sig, &sa, nullptr);
}

BlockSignals::BlockSignals() {
  sigset_t s;
  sigemptyset(&s);
  for (int sig : kCleanupSignals) sigaddset(&s, sig);
  ::sigprocmask(SIG_BLOCK, &s, &old_);
}

BlockSignals::~BlockSignals() { ::sigprocmask(SIG_SETMASK, &old_, nullptr); }

void BlockSignals::restore_in_child() const {
  for (int sig : kCleanupSignals) ::signal(sig, SIG_DFL);
  ::sigprocmask(SIG_SETMASK, &old_, nullptr);
}

}  // namespace gt
