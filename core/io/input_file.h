// Reading an input file whole, with a bound on its size.
#pragma once

#include <cstddef>
#include <string>

#include "core/common/error.h"
#include "core/common/input_limits.h"

namespace suspopt {

// The bytes of the regular file at `path` (through symbolic links). Throws InputError "PATH:
// cannot open the WHAT: <system error>" when it cannot be opened or read or the path holds a NUL
// byte, "PATH: is a directory, not a WHAT" for a directory and the same for a named pipe, a
// character or block device and a socket (opened without blocking and refused before any read,
// so a pipe without a writer, /dev/stdin or /dev/zero never hold the reader), and "PATH: larger
// than N MiB, the limit for a WHAT" when more than `max_bytes` can be read (checked while
// reading, so a file that grows stops at the limit).
std::string ReadInputFile(const std::string& path, const std::string& what,
                          std::size_t max_bytes = limits::kMaxInputFileBytes);

}  // namespace suspopt
