// Running shearband-fe from a test: the command's exit code and its stdout + stderr; in the
// background, to signal it or one of its MPI ranks.
#pragma once
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace gt::fe::test {

struct Ran {
  int code;
  std::string out;
};

inline Ran run_command(const std::string& cmd, const std::filesystem::path& log) {
  const int st = std::system((cmd + " > \"" + log.string() + "\" 2>&1").c_str());
  std::ifstream f(log);
  std::stringstream b;
  b << f.rdbuf();
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, b.str()};
}

inline std::string read_text(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream b;
  b << f.rdbuf();
  return b.str();
}

inline std::filesystem::path fresh_dir(const std::string& name) {
  const auto d = std::filesystem::temp_directory_path() / ("gt_fe_test_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// Starts argv in the background (stdout and stderr to log); its pid.
inline pid_t spawn(const std::vector<std::string>& argv, const std::filesystem::path& log) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    ::execvp(args[0], args.data());
    ::_exit(127);
  }
  return pid;
}

// Waits for pid: its exit status, or 128 + the signal that killed it.
inline int wait_exit(pid_t pid) {
  int st = 0;
  while (::waitpid(pid, &st, 0) < 0) {
  }
  return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

// The processes whose parent is pid (from /proc/<pid>/stat).
inline std::vector<pid_t> children_of(pid_t pid) {
  std::vector<pid_t> out;
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    const std::string stat = read_text(e.path() / "stat");
    const auto close = stat.rfind(')');  // the command name may hold spaces
    if (close == std::string::npos) continue;
    std::istringstream rest(stat.substr(close + 2));
    char state;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid == pid) out.push_back(static_cast<pid_t>(std::stol(name)));
  }
  return out;
}

// Whether pid is a live process (not a zombie: mpirun's ranks may be left to a parent that does
// not reap them).
inline bool running(pid_t pid) {
  const std::string stat = read_text("/proc/" + std::to_string(pid) + "/stat");
  const auto close = stat.rfind(')');
  return close != std::string::npos && close + 2 < stat.size() && stat[close + 2] != 'Z';
}

// The MPI rank of a process mpirun started (OMPI_COMM_WORLD_RANK in its environment), -1 if none.
inline int mpi_rank_of(pid_t pid) {
  const std::string env = read_text("/proc/" + std::to_string(pid) + "/environ");
  const std::string key = std::string("OMPI_COMM_WORLD_RANK=");
  for (size_t at = 0; at < env.size(); at = env.find('\0', at) + 1) {
    if (env.compare(at, key.size(), key) == 0) return std::atoi(env.c_str() + at + key.size());
    if (env.find('\0', at) == std::string::npos) break;
  }
  return -1;
}

// Polls every 20 ms until `done` or `seconds` have passed; whether `done` held.
template <class F>
bool wait_for(F done, double seconds) {
  for (int i = 0; i < static_cast<int>(seconds * 50); ++i) {
    if (done()) return true;
    ::usleep(20000);
  }
  return done();
}

}  // namespace gt::fe::test
