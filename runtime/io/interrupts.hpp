// Interrupts during a run: SIGINT, SIGTERM, SIGHUP (install_interrupt_cleanup) remove the
// temporary file being written and a "pending" summary.json, send the plot script the same
// signal and wait for it (up to 5 s, then kill it) so that it removes its own temporary PNG, and
// exit with 128 + signal (130, 143, 129). Files already renamed into place are complete and stay.
// The pieces the writers and the plot runner arm are below; everything here that the handler
// calls is async-signal-safe.
#pragma once
#include <csignal>
#include <string>

#include <sys/types.h>

namespace gt {

// For a signal handler (async-signal-safe): removes the temporary file being written and a
// "pending" summary.json, if any, and stops the plotting child process, if one is running
// (sends it `sig`, waits up to 5 s for it to exit, then kills it).
void cleanup_pending_output(int sig) noexcept;
// Installs SIGINT/SIGTERM/SIGHUP handlers that call cleanup_pending_output, say so on stderr
// ("<program>: interrupted (SIGINT): ...", program at most 63 characters) and then _exit with
// 128 + the signal number.
void install_interrupt_cleanup(const char* program = "shearband");

// A path the signal handler removes while it is armed (a fixed buffer and a flag).
class PendingPath {
 public:
  void arm(const std::string& p);  // throws OutputError when the path does not fit
  void disarm();
  void remove_if_armed() const noexcept;

 private:
  char path_[4096];
  volatile std::sig_atomic_t set_ = 0;
};
PendingPath& pending_temp_file();  // the temporary file being written (write_file_atomic, the probe)
PendingPath& pending_summary();    // summary.json of a run that has not finished (plots "pending")

// The child process (the plot script) the handler stops; 0 when there is none.
void set_pending_child(pid_t pid) noexcept;

// Signals the child, gives it up to `grace_ms` to exit (it removes its own temporary files),
// then kills it; reaps it. Async-signal-safe.
void stop_child(pid_t c, int sig, long grace_ms) noexcept;
void sleep_ms(long ms) noexcept;

// Blocks the cleanup signals while in scope (around fork, so that a child is never unknown to
// the handler).
class BlockSignals {
 public:
  BlockSignals();
  ~BlockSignals();
  BlockSignals(const BlockSignals&) = delete;
  BlockSignals& operator=(const BlockSignals&) = delete;
  // In the forked child: the cleanup signals back to their defaults, the mask from before.
  void restore_in_child() const;

 private:
  sigset_t old_;
};

}  // namespace gt
