// Writing the outputs of a command: atomically, with every error reported.
//
// The promise: after WriteOutputFile returns, `path` holds exactly `content`; if it throws, or the
// process is killed while it runs, `path` holds what it held before (or does not exist). The
// content goes to a temporary file in the same directory (".NAME.XXXXXX", mode 0666 less the
// umask, or the mode of the file it replaces), is flushed to the disk, closed, and renamed over
// `path`. A killed run may leave that hidden temporary file behind; it never leaves a truncated
// NAME. Paths that are not regular files (/dev/stdout, a pipe, /dev/full) are written in place,
// with the same error checks.
#pragma once

#include <string>
#include <string_view>

namespace suspopt {

// Creates the directory of `path` (and its parents) when it is missing, as every command's
// directory outputs do. Throws OutputError "PATH: cannot write: <system error>" when any step
// fails (a directory that cannot be made, a read-only one, a full disk, ...); the temporary file
// is then removed.
void WriteOutputFile(const std::string& path, std::string_view content);

// `path` with `tag` before its extension, for one output per solver: "out/r.yaml" + "ceres" →
// "out/r.ceres.yaml", "out/r" → "out/r.ceres"; a dot in a directory name is not an extension.
std::string TaggedPath(const std::string& path, const std::string& tag);

// Creates `dir` (and its parents) when missing and checks that a file can be created in it, so
// that a long computation does not end in an unwritable directory. Throws OutputError "DIR:
// cannot write: <system error>".
void CheckWritableDirectory(const std::string& dir);

}  // namespace suspopt
