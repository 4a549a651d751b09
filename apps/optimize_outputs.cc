#include "apps/optimize_outputs.h"

#include <nlohmann/json.hpp>
#include <sstream>

#include "apps/optimize_plot.h"
#include "apps/plot_files.h"
#include "core/io/mechanism_file.h"
#include "core/io/output_file.h"

namespace suspopt::cli {

std::vector<std::string> OptimizeOutputs::Paths() const {
  std::vector<std::string> paths;
  for (const std::string& path : {mechanism, report}) {
    if (!path.empty()) paths.push_back(path);
  }
  if (!plot_stem.empty()) {
    for (const std::string& path : PlotPaths(plot_stem)) paths.push_back(path);
  }
  return paths;
}

void OptimizeOutputs::Write(const OptimizeResult& result, const nlohmann::json& report_json,
                            const std::string& written_by) const {
  if (!report.empty()) WriteOutputFile(report, report_json.dump(1) + "\n");
  if (!plot_stem.empty()) PlotOptimization(result, plot_stem, measured);
  if (!mechanism.empty()) {
    std::ostringstream file;
    WriteMechanismFile(result.result->description(), file, written_by);
    WriteOutputFile(mechanism, file.str());
  }
}

}  // namespace suspopt::cli
