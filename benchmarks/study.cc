#include "benchmarks/study.h"

#include <filesystem>
#include <map>

#include "core/common/error.h"
#include "core/common/names.h"
#include "core/io/input_file.h"
#include "core/io/internal/json_input.h"

namespace suspopt::bench {
namespace {

using Event = nlohmann::json::parse_event_t;

// What the parser's callback tracks: runs are converted (and their JSON dropped) as each one
// ends, so that a large study is never held twice.
struct StudyBuilder {
  std::string path;
  Study study{};
  std::map<std::string, std::size_t> seen{};  // run id → index
  std::string top_key{};                      // the top-level key being read
  bool in_runs = false;                       // inside the top-level "runs" array
  bool runs_seen = false;

  std::string Where(std::size_t k) const { return path + ": runs[" + std::to_string(k) + "]"; }

  // Returns whether the parser keeps `parsed`.
  bool operator()(int depth, Event event, nlohmann::json& parsed) {
    if (depth == 1 && event == Event::key) {
      top_key = parsed.get<std::string>();
      if (top_key == "runs") {
        if (runs_seen) throw InputError(path + ": \"runs\" appears twice");
        runs_seen = true;
      }
      return true;
    }
    if (depth == 1 && event == Event::array_start && top_key == "runs") in_runs = true;
    if (depth == 1 && event == Event::array_end && top_key == "runs") in_runs = false;
    if (!in_runs || depth != 2) return true;
    // An element of "runs" ends: an object (a run), or anything else (refused).
    if (event == Event::value || event == Event::array_end || event == Event::object_end) {
      const std::size_t k = study.runs.size();
      RunRecord run = RunRecordFromJson(parsed, Where(k));
      const auto [it, added] = seen.emplace(run.id(), k);
      if (!added) {
        throw InputError(Where(k) + ": the run " + Printable(run.id(), 200) +
                         " appears twice (also runs[" + std::to_string(it->second) + "])");
      }
      study.runs.push_back(std::move(run));
      return false;
    }
    return true;
  }
};

}  // namespace

Study ParseStudy(std::string_view text, const std::string& path) {
  RefuseNulBytes(text, path, "study");
  StudyBuilder builder{.path = path};
  nlohmann::json top;
  try {
    top = nlohmann::json::parse(text, [&](int depth, Event event, nlohmann::json& parsed) {
      return builder(depth, event, parsed);
    });
  } catch (const nlohmann::json::exception& e) {
    throw NotJsonError(e, path);
  }
  if (!top.is_object()) throw InputError(path + ": expected a JSON object with a \"runs\" list");
  if (!builder.runs_seen || !top.at("runs").is_array()) {
    throw InputError(path + ": not a benchmark study's results: no \"runs\" list");
  }
  if (const auto it = top.find("provenance"); it != top.end()) {
    if (!it->is_object()) throw InputError(path + ": provenance: expected an object");
    builder.study.provenance = std::move(*it);
  }
  if (const auto it = top.find("wall_time_s"); it != top.end() && !it->is_number()) {
    throw InputError(path + ": wall_time_s: expected a number of seconds");
  }
  return std::move(builder.study);
}

Study ReadStudy(const std::string& dir) {
  const std::string path = dir + "/results.json";
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw UsageError(Printable(dir, 200) + " is not a benchmark study: it has no results.json");
  }
  try {
    Study study = ParseStudy(ReadInputFile(path, "study's results", kMaxStudyFileBytes), path);
    study.dir = dir;
    return study;
  } catch (const InputError& e) {
    throw UsageError(e.what());
  }
}

}  // namespace suspopt::bench
