#include "runtime/io/atomic_file.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

#include "runtime/io/interrupts.hpp"

namespace gt {

namespace {

// Testing aid (GT_TEST_WRITE_DELAY_MS): a pause between writing a temporary file and renaming
// it, so that a test can interrupt a run while a temporary file exists.
long test_write_delay_ms() {
  static const long ms = [] {
    const char* e = std::getenv("GT_TEST_WRITE_DELAY_MS");
    return e && *e ? std::clamp(std::strtol(e, nullptr, 10), 0L, 60000L) : 0L;
  }();
  return ms;
}

}  // namespace

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  PendingPath& pending = pending_temp_file();
  const std::string final_name = path.string();
  const std::string tmp = final_name + ".tmp";
  auto fail = [&](const char* what) {
    const std::string err = std::strerror(errno);
    ::unlink(tmp.c_str());
    pending.disarm();
    throw OutputError(std::string("cannot ") + what + " '" + tmp + "': " + err);
  };
  pending.arm(tmp);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("create");
  const char* p = content.data();
  size_t left = content.size();
  while (left > 0) {  // each successful write makes progress; EINTR retries
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int e = errno;
      ::close(fd);
      errno = e;
      fail("write");
    }
    p += n;
    left -= static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const int e = errno;
    ::close(fd);
    errno = e;
    fail("sync");
  }
  if (::close(fd) != 0) fail("close");
  if (const long ms = test_write_delay_ms()) sleep_ms(ms);
  if (std::rename(tmp.c_str(), final_name.c_str()) != 0) fail("rename");
  pending.disarm();
}

void prepare_output_dir(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  PendingPath& pending = pending_temp_file();
  const std::string d = dir.string();
  const std::string need = "; --out must name a directory that can be created and written";
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw OutputError("output directory '" + d + "' exists and is not a directory" + need);
  fs::create_directories(dir, ec);
  if (ec) throw OutputError("output directory '" + d + "' cannot be created: " + ec.message() + need);
  // Unwritable output is found before any work is done: create and remove a probe file.
  const std::string probe = (dir / ".write_probe.tmp").string();
  pending.arm(probe);
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) {
    const std::string err = std::strerror(errno);
    pending.disarm();
    throw OutputError("output directory '" + d + "' is not writable: " + err + need);
  }
  ::close(fd);
  ::unlink(probe.c_str());
  pending.disarm();
  // Temporary files of an earlier run that was killed (SIGKILL leaves them): <file>.tmp of a
  // result file (shearband-fe: its VTU pieces and records too). Two runs into one directory at the
  // same time are not supported.
  std::vector<fs::path> stale;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string f = e.path().filename().string();
    for (const std::string x : {".csv.tmp", ".json.tmp", ".png.tmp", ".toml.tmp", ".vtu.tmp", ".pvtu.tmp"})
      if (f.size() > x.size() && f.compare(f.size() - x.size(), x.size(), x) == 0) stale.push_back(e.path());
  }
  for (const auto& f : stale) fs::remove(f, ec);
}

}  // namespace gt
