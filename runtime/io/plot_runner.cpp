#include "runtime/io/plot_runner.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <system_error>

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include "gt/params.hpp"
#include "runtime/core/text.hpp"
#include "runtime/io/interrupts.hpp"

// The installed script relative to the installed executable's directory (from the install
// directories of CMakeLists.txt; these are the defaults).
#ifndef GT_PLOT_SCRIPT_FROM_BINDIR
#define GT_PLOT_SCRIPT_FROM_BINDIR "../share/gtshearband/plot.py"
#endif

namespace gt {

namespace {

namespace fs = std::filesystem;

// Where an executable without a given script looks: beside itself, then in the install layout
// (<prefix>/bin/shearband, <prefix>/share/gtshearband/plot.py). No source path is compiled in.
// (/proc/self/exe: Linux, the platform of the project.)
std::vector<fs::path> plot_script_candidates() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec || exe.empty()) return {};
  const fs::path dir = exe.parent_path();
  return {dir / "plot.py", (dir / GT_PLOT_SCRIPT_FROM_BINDIR).lexically_normal()};
}

}  // namespace

std::string find_python(const std::string& given) {
  if (!given.empty()) return given;
  if (const char* e = std::getenv("GT_PYTHON"); e && *e) return e;
  if (::access("/usr/bin/python3", X_OK) == 0) return "/usr/bin/python3";
  return "python3";
}

double find_plot_timeout(double given) {
  if (given > 0) return given;
  if (const char* e = std::getenv("GT_PLOT_TIMEOUT_S"); e && *e) {
    char* end = nullptr;
    const double v = std::strtod(e, &end);
    if (end != e && *end == 0 && v > 0 && std::isfinite(v)) return v;
  }
  return 600.0;
}

std::string find_plot_script(const std::string& given) {
  if (!given.empty()) return given;
  if (const char* e = std::getenv("GT_PLOT_SCRIPT"); e && *e) return e;
  for (const fs::path& p : plot_script_candidates())
    if (::access(p.c_str(), R_OK) == 0) return p.string();
  return {};
}

PlotOutcome run_plot_script(const std::string& python, const std::string& script, const std::filesystem::path& dir,
                            double timeout_s, const std::vector<std::string>& args) {
  PlotOutcome r;
  if (script.empty()) {
    r.status = "failed";
    r.message = "plot script not found: ";
    const std::vector<fs::path> looked = plot_script_candidates();
    if (looked.empty()) r.message += "the executable's path is unknown";
    for (size_t i = 0; i < looked.size(); ++i) {
      r.message.append(i ? " nor '" : "neither '").append(looked[i].string()).append("'");
      if (i + 1 == looked.size()) r.message.append(" exists");
    }
    r.message.append(" (set $GT_PLOT_SCRIPT)");
    return r;
  }
  if (::access(script.c_str(), R_OK) != 0) {
    r.status = "failed";
    r.message = "plot script '" + script + "' not found";
    return r;
  }
  // The child's argv, built before fork (nothing allocates between fork and exec).
  const std::string d = dir.string();
  std::vector<const char*> argv{python.c_str(), script.c_str(), d.c_str()};
  for (const auto& a : args) argv.push_back(a.c_str());
  argv.push_back(nullptr);
  int fds[2];
  if (::pipe(fds) != 0) {
    r.status = "failed";
    r.message = std::string("pipe: ") + std::strerror(errno);
    return r;
  }
  std::fflush(nullptr);
  std::cout.flush();
  std::cerr.flush();
  pid_t pid = -1;
  {
    // No signal between fork and set_pending_child: the handler must know the child to stop it.
    const BlockSignals block;
    pid = ::fork();
    if (pid == 0) {
      block.restore_in_child();
      ::dup2(fds[1], STDOUT_FILENO);
      ::close(fds[0]);
      ::close(fds[1]);
      ::execvp(python.c_str(), const_cast<char* const*>(argv.data()));
      ::_exit(127);
    }
    if (pid > 0) set_pending_child(pid);
  }
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    r.status = "failed";
    r.message = std::string("fork: ") + std::strerror(errno);
    return r;
  }
  ::close(fds[1]);
  // Read its output until end of file or the deadline (a script that hangs, or a grandchild
  // that keeps the pipe open, must not hang the run).
  std::string out;
  char buf[4096];
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  bool timed_out = false;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    if (left.count() <= 0) {
      timed_out = true;
      break;
    }
    pollfd pfd{fds[0], POLLIN, 0};
    const int pr = ::poll(&pfd, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
    if (pr < 0 && errno == EINTR) continue;
    if (pr < 0) break;
    if (pr == 0) continue;
    const ssize_t n = ::read(fds[0], buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    out.append(buf, static_cast<size_t>(n));
  }
  ::close(fds[0]);
  int status = -1;  // (not an exit status: a failed waitpid reads as a failure)
  if (timed_out) {
    stop_child(pid, SIGTERM, 5000);
  } else {
    // End of file: the script has closed its output; it exits now (bounded like the read).
    for (long waited = 0;; waited += 10) {
      const pid_t w = ::waitpid(pid, &status, WNOHANG);
      if (w == pid || (w < 0 && errno != EINTR)) break;
      if (waited >= 5000) {
        stop_child(pid, SIGTERM, 5000);
        timed_out = true;
        break;
      }
      sleep_ms(10);
    }
  }
  set_pending_child(0);
  if (timed_out) {
    r.status = "failed";
    r.message = "plot script " + script + " did not finish within " + format_double(timeout_s) +
                " s ($GT_PLOT_TIMEOUT_S) and was stopped";
    return r;
  }
  size_t pos = 0;
  while (pos < out.size()) {
    const size_t e = out.find('\n', pos);
    const std::string line = out.substr(pos, e == std::string::npos ? std::string::npos : e - pos);
    if (line.rfind("wrote ", 0) == 0) r.files.push_back(line.substr(6));
    if (e == std::string::npos) break;
    pos = e + 1;
  }
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (code == 0) {
    r.status = "ok";
  } else if (code == 3) {
    r.status = "skipped";
    r.message = "matplotlib is not available for " + python + "; CSV and JSON were written, PNGs were not";
  } else if (code == 127) {
    r.status = "skipped";
    r.message = "python '" + python + "' could not be run; CSV and JSON were written, PNGs were not";
  } else {
    r.status = "failed";
    r.message = "plot script " + script + " failed (exit status " + std::to_string(code) + ")";
  }
  return r;
}

}  // namespace gt
