// libFuzzer target: the study reader of `bench compare` (results.json). Any input gives a study
// or an InputError; every other exception, a crash, a hang or a leak is a bug. An accepted study
// written back reads as the same runs.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "benchmarks/study.h"
#include "core/common/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const suspopt::bench::Study study = suspopt::bench::ParseStudy(text, "results.json");
    nlohmann::json again = {{"runs", nlohmann::json::array()}};
    for (const suspopt::bench::RunRecord& run : study.runs) again["runs"].push_back(ToJson(run));
    const suspopt::bench::Study reread = suspopt::bench::ParseStudy(again.dump(), "rewritten.json");
    if (reread.runs.size() != study.runs.size()) __builtin_trap();
    for (std::size_t k = 0; k < study.runs.size(); ++k) {
      if (ToJson(reread.runs[k]) != ToJson(study.runs[k])) __builtin_trap();
    }
  } catch (const suspopt::InputError&) {
  }
  return 0;
}
