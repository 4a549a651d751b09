// `suspopt report RESULT.json --html OUT.html` as a library call (docs/report.md): the record of
// an analyze, synthesize, optimize, identify or pareto run read back, the mechanism it came from
// and its result designs swept again, and one self-contained page written: the record's tables,
// the curves (SVG, drawn by d3), the joints with their envelope use, and a 3D view (three.js) that
// the reader rotates and scrubs along the travel, the initial design and the result overlaid.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/error.h"
#include "usecases/result_record.h"

namespace suspopt {

// The most travel positions a page holds: a finer travel is drawn at a coarser step (the data's
// "note" says which).
inline constexpr std::size_t kMaxPagePositions = 1001;
// The most points a page draws per position (a corner has 15 to 40): a mechanism file with
// thousands of carrier points would make a page of hundreds of megabytes.
inline constexpr std::size_t kMaxPagePoints = 200;

// The record's own tables, as the page shows them: its "criteria" (a column per field of
// CriterionFields that some criterion gives), the chassis joints of every design (where each
// is, how far it moved, its envelope use) and, for pareto, the front (design, origin and the
// objectives). Linear in the record's size.
nlohmann::json RecordTables(const ResultRecord& record);

// What the page shows, as the JSON its script reads (docs/report.md "The page's data"): every
// design swept over the mechanism's travel (its scene, MechanismScene, and every applicable
// channel), the tables, the summary. A design that does not assemble over the whole travel keeps
// the part it reached and says why under "failure". Throws InputError for a mechanism of more
// than kMaxPagePoints points.
nlohmann::json ReportData(const ResultRecord& record);

// `page_template` (the bundled page, web/report.html built) with `data` in place of its one
// placeholder, as a JSON script element's text: every '<', '>' and '&' escaped, invalid UTF-8
// replaced, so no text of the record can close the element or inject markup. Throws
// std::invalid_argument when the template does not hold the placeholder exactly once.
std::string ReportPage(const nlohmann::json& data, std::string_view page_template);
inline constexpr std::string_view kReportDataPlaceholder = "/*SUSPOPT_REPORT_DATA*/";

struct ReportOutcome {
  // The designs whose sweep stopped short of the travel, one line each ("result: ..."); the page
  // is written all the same.
  std::vector<std::string> incomplete;
};

// ReadResult, ReportData and ReportPage, then the page written atomically to `html_path`. Throws
// InputError for the record (or a template that cannot be read: "PATH: cannot open ..."),
// OutputError when the page cannot be written.
ReportOutcome WriteHtmlReport(const std::string& result_path, const std::string& template_path,
                              const std::string& html_path);

}  // namespace suspopt
