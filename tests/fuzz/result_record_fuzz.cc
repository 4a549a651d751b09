// libFuzzer target: the result-record reader of `suspopt report` (docs/report.md "Records"). Any
// input gives a record or an InputError; every other exception, a crash, a hang or a leak is a
// bug. An accepted record holds every chassis joint of its mechanism in each of its designs, and
// the report's tables of it (criteria, joints, front) are built, in time linear in its size.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/common/error.h"
#include "usecases/html_report.h"
#include "usecases/result_record.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const suspopt::ResultRecord record = suspopt::ParseResult(text, "record.json");
    for (const suspopt::ResultDesign& design : record.designs) {
      if (design.joints.size() != record.mechanism.chassis_joints().size()) __builtin_trap();
      for (const suspopt::Vec3& p : design.joints) {
        if (!p.allFinite()) __builtin_trap();
      }
    }
    if (suspopt::RecordTables(record).empty()) __builtin_trap();
  } catch (const suspopt::InputError&) {
  }
  return 0;
}
