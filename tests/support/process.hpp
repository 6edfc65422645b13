// Small helpers of the tests: read a file whole, run the shearband binary and capture it.
#pragma once
#include <catch2/catch.hpp>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>
#include <vector>

namespace gt::test {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Run {
  int status;  // exit status, -1 if the process did not exit normally
  std::string out, err;
};

// Runs the shearband binary with `args`; `env` is prepended to the command (NAME=value ...).
inline Run shearband(const std::string& args, const std::string& env = "") {
  static int counter = 0;
  namespace fs = std::filesystem;
  const auto dir = fs::temp_directory_path();
  const std::string tag = std::to_string(::getpid()) + "_" + std::to_string(counter++);
  const auto o = dir / ("gt_run_out_" + tag), e = dir / ("gt_run_err_" + tag);
  const std::string cmd = env + " " + GT_SHEARBAND_EXE + " " + args + " > " + o.string() + " 2> " + e.string();
  const int rc = std::system(cmd.c_str());
  Run r{WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(o), slurp(e)};
  fs::remove(o);
  fs::remove(e);
  // Under the asan preset a sanitizer report in the child fails the test, also where the test
  // expects a non-zero exit (the report would otherwise hide in the captured stderr).
  for (const char* report : {"ERROR: AddressSanitizer", "ERROR: LeakSanitizer", ": runtime error: "})
    if (r.err.find(report) != std::string::npos) {
      INFO("shearband " << args << "\nstderr:\n" << r.err);
      FAIL("sanitizer report in the stderr of shearband");
    }
  return r;
}

// A shearband process started in the background (for tests that signal it).
struct Child {
  pid_t pid = -1;
  std::filesystem::path out, err;  // its stdout and stderr
};

// Starts the shearband binary with `args` and extra environment variables `env`; stdout and
// stderr go to temporary files (read back by finish()).
inline Child spawn_shearband(const std::vector<std::string>& args,
                             const std::vector<std::pair<std::string, std::string>>& env = {}) {
  static int counter = 0;
  namespace fs = std::filesystem;
  const std::string tag = std::to_string(::getpid()) + "_bg_" + std::to_string(counter++);
  Child c;
  c.out = fs::temp_directory_path() / ("gt_run_out_" + tag);
  c.err = fs::temp_directory_path() / ("gt_run_err_" + tag);
  std::vector<std::string> argv_s = {GT_SHEARBAND_EXE};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  c.pid = ::fork();
  if (c.pid == 0) {
    for (const auto& [k, v] : env) ::setenv(k.c_str(), v.c_str(), 1);
    const int o = ::open(c.out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(c.err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, STDOUT_FILENO);
    ::dup2(e, STDERR_FILENO);
    std::vector<char*> argv;
    for (auto& a : argv_s) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return c;
}

// Waits for the child; status is its exit status, or 1000 + the signal that killed it.
inline Run finish(Child& c) {
  int st = 0;
  while (::waitpid(c.pid, &st, 0) < 0 && errno == EINTR) {
  }
  Run r{WIFEXITED(st) ? WEXITSTATUS(st) : WIFSIGNALED(st) ? 1000 + WTERMSIG(st) : -1, slurp(c.out), slurp(c.err)};
  std::filesystem::remove(c.out);
  std::filesystem::remove(c.err);
  c.pid = -1;
  return r;
}

}  // namespace gt::test
