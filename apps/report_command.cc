#include "apps/report_command.h"

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "apps/exit_codes.h"
#include "apps/installed_data.h"
#include "apps/option_checks.h"
#include "core/common/error.h"
#include "usecases/html_report.h"

namespace suspopt::cli {
namespace {

struct ReportOptions {
  std::string result;
  std::string html;
  std::string page_template;
  bool quiet = false;
};

int RunReport(const ReportOptions& options) {
  std::string page_template = options.page_template;
  if (page_template.empty()) {
    page_template = DefaultReportTemplate();
    if (page_template.empty()) {
      throw InputError(
          "the report's page was not built (its scripts are bundled from npm at build time: "
          "scripts/setup installs Node.js and builds it); give one with --template");
    }
  }
  CheckOutputPaths({options.result, page_template}, {options.html});
  const ReportOutcome outcome = WriteHtmlReport(options.result, page_template, options.html);
  for (const std::string& line : outcome.incomplete) {
    std::cerr << "suspopt report: " << options.result << ": " << line << "\n";
  }
  if (!options.quiet) std::cout << "wrote " << options.html << "\n";
  return outcome.incomplete.empty() ? kSuccess : kIncompleteSweep;
}

}  // namespace

void AddReportCommand(CLI::App& app, std::function<int()>* run) {
  auto options = std::make_shared<ReportOptions>();
  CLI::App* cmd = app.add_subcommand(
      "report",
      "A result as one self-contained HTML page: its tables, the curves, the joints with their "
      "envelope use and a 3D view of the mechanism to rotate and move along the travel, the "
      "initial design and the result overlaid");
  cmd->add_option("result", options->result,
                  "The result record: analyze --out FILE.json, synthesize/optimize/identify "
                  "--report FILE.json, or pareto's DIR/pareto.json")
      ->required();
  cmd->add_option("--html", options->html, "The page to write (HTML)")->required();
  cmd->add_option("--template", options->page_template,
                  "The page template (default: the one built with suspopt, web/report.html)");
  cmd->add_flag("--quiet", options->quiet, "Print nothing but errors");
  cmd->callback([options, run] { *run = [options] { return RunReport(*options); }; });
}

}  // namespace suspopt::cli
