#include "core/io/internal/memory_limit.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <string>

namespace suspopt {

std::size_t MemoryLimitBytes() {
  std::size_t limit = static_cast<std::size_t>(-1);
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long page_size = sysconf(_SC_PAGESIZE);
  if (pages > 0 && page_size > 0) {
    limit = static_cast<std::size_t>(pages) * static_cast<std::size_t>(page_size);
  }
  for (const int resource : {RLIMIT_AS, RLIMIT_DATA}) {
    struct rlimit r {};
    if (getrlimit(resource, &r) == 0 && r.rlim_cur != RLIM_INFINITY) {
      limit = std::min(limit, static_cast<std::size_t>(r.rlim_cur));
    }
  }
  // cgroup v2: "max" or a number of bytes.
  std::ifstream cgroup("/sys/fs/cgroup/memory.max");
  std::string text;
  if (cgroup >> text && !text.empty() && text != "max") {
    try {
      limit = std::min(limit, static_cast<std::size_t>(std::stoull(text)));
    } catch (const std::exception&) {
    }
  }
  return limit;
}

std::string FormatBytes(std::size_t bytes) {
  char buffer[32];
  const double b = static_cast<double>(bytes);
  if (b >= 1e9) {
    std::snprintf(buffer, sizeof buffer, "%.3g GB", b / 1e9);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.3g MB", b / 1e6);
  }
  return buffer;
}

}  // namespace suspopt
