// Small helpers of the tests: read a file whole, run the shearband binary and capture it.
#pragma once
#include <catch2/catch.hpp>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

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

}  // namespace gt::test
