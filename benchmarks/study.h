// A benchmark study as `suspopt bench` wrote it (DIR/results.json), read back for `bench
// compare`: an untrusted file, checked against the schema of docs/benchmarks.md "Study files".
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "benchmarks/run_record.h"
#include "core/common/error.h"

namespace suspopt::bench {

// The largest results.json `bench compare` reads: 64 MiB (a study of every suite and the seven
// default solvers, histories included, is about 3 MiB). Checked while reading.
inline constexpr std::size_t kMaxStudyFileBytes = std::size_t{64} << 20;

struct Study {
  std::string dir;
  nlohmann::json provenance = nlohmann::json::object();
  std::vector<RunRecord> runs;
};

// The study in `text`, read from `path` (for messages): a JSON object with a "runs" array of run
// records (RunRecordFromJson), an optional "provenance" object and "wall_time_s" number; each
// (suite, problem, start, solver) at most once. Runs are converted as they are parsed, so the
// memory needed stays near the text's size. Throws InputError "PATH: what" for text that is not
// JSON (NUL bytes and anything after the value included) and "PATH: runs[K].KEY: what" for a
// run that breaks the schema or repeats another.
Study ParseStudy(std::string_view text, const std::string& path);

// Reads DIR/results.json (at most kMaxStudyFileBytes). Throws UsageError (exit 2: the argument is
// wrong) with one line when DIR has no results.json, it cannot be read, is too large, or
// ParseStudy refuses it.
Study ReadStudy(const std::string& dir);

}  // namespace suspopt::bench
