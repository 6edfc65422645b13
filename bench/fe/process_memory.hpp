// The resident memory of this process (Linux /proc/self): the current RSS, the peak since the last
// reset (VmHWM), and the reset itself (writing 5 to /proc/self/clear_refs, Linux ≥ 4.0), so that
// one benchmark process can measure the peak of each of its runs in turn. The allocator's freed
// pages are returned first (malloc_trim): otherwise a reset after a large run would start from
// that run's retained heap. For bench_fe; a measurement, not a check.
#pragma once
#include <malloc.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

namespace gt::bench {

// A field of /proc/self/status ("VmRSS", "VmHWM") in MiB; −1 if absent.
inline double status_mib(const char* key) {
  std::ifstream f("/proc/self/status");
  std::string line;
  const size_t n = std::strlen(key);
  while (std::getline(f, line))
    if (line.compare(0, n, key) == 0 && line.size() > n && line[n] == ':')
      return std::stod(line.substr(n + 1)) / 1024.0;  // "VmHWM:   12345 kB"
  return -1;
}

// Returns freed heap to the system and resets the peak to the current RSS; false if the kernel
// refused (the peak then covers the whole process).
inline bool reset_peak() {
  malloc_trim(0);
  std::FILE* f = std::fopen("/proc/self/clear_refs", "w");
  if (!f) return false;
  const bool ok = std::fputs("5", f) >= 0;
  return std::fclose(f) == 0 && ok;
}

}  // namespace gt::bench
