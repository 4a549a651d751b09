// How much memory this process may use: for estimates checked before a large allocation, so that
// a request that cannot fit is refused with one line instead of failing deep inside a library.
#pragma once

#include <cstddef>
#include <string>

namespace suspopt {

// The least of the machine's physical memory, the address-space and data-segment limits
// (setrlimit, `ulimit -v`) and the cgroup's memory.max (containers, systemd slices), in bytes.
std::size_t MemoryLimitBytes();

// `bytes` for people: "160 GB", "2.15 GB", "512 MB".
std::string FormatBytes(std::size_t bytes);

}  // namespace suspopt
