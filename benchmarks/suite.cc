#include "benchmarks/suite.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <utility>

#include "benchmarks/upper_median.h"
#include "core/common/error.h"
#include "core/common/names.h"

namespace suspopt::bench {

void RegisterBuiltinSuites(SuiteRegistry& registry);  // bench_case.cc

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double QualityOf(const RunRecord& r, const std::string& key) {
  return r.quality.contains(key) && r.quality[key].is_number() ? r.quality[key].get<double>()
                                                               : std::nan("");
}

std::string Formatted(double v, const std::string& format) {
  char text[64];
  std::snprintf(text, sizeof text, format.c_str(), v);
  return text;
}

std::string Short(double v) { return Formatted(v, "%.4g"); }

// One measure's verdict from x to y: 1 worse, -1 better, 0 neither.
int Verdict(const QualityMeasure& m, double x, double y) {
  if (std::isnan(x) && std::isnan(y)) return 0;
  if (std::isnan(y) || (std::isinf(y) && !std::isinf(x))) return 1;
  if (std::isnan(x) || (std::isinf(x) && !std::isinf(y))) return -1;
  if (m.better == QualityMeasure::Better::kHigher) {
    if (y < x - m.floor) return 1;
    if (y > x + m.floor) return -1;
    return 0;
  }
  if (y > std::max(m.factor * x, m.floor) && y - x > m.floor) return 1;
  if (x > std::max(m.factor * y, m.floor) && x - y > m.floor) return -1;
  return 0;
}

}  // namespace

SuiteRegistry& SuiteRegistry::Global() {
  static SuiteRegistry* registry = [] {
    auto* r = new SuiteRegistry;
    RegisterBuiltinSuites(*r);
    return r;
  }();
  return *registry;
}

void SuiteRegistry::Add(Suite suite) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (const std::string problem = PartNameProblem(suite.name); !problem.empty()) {
    throw std::invalid_argument("suite name: " + problem);
  }
  for (const Suite& s : suites_) {
    if (s.name == suite.name) throw std::invalid_argument("suite " + suite.name + " exists");
  }
  if (!suite.make && suite.members.empty()) {
    throw std::invalid_argument("suite " + suite.name + " makes no cases");
  }
  for (const std::string& member : suite.members) {
    if (std::none_of(suites_.begin(), suites_.end(),
                     [&](const Suite& s) { return s.name == member; })) {
      throw std::invalid_argument("suite " + suite.name + ": no member suite " + member);
    }
  }
  suites_.push_back(std::move(suite));
}

const Suite* SuiteRegistry::Find(std::string_view name) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  for (const Suite& s : suites_) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

std::vector<std::string> SuiteRegistry::Names() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> names;
  for (const Suite& s : suites_) names.push_back(s.name);
  return names;
}

std::string SuiteRegistry::NameList() const {
  std::string list;
  for (const std::string& n : Names()) list += (list.empty() ? "" : ", ") + n;
  return list;
}

std::vector<BenchCase> MakeSuite(const std::string& name, const SuiteData& data) {
  const Suite* suite = SuiteRegistry::Global().Find(name);
  if (suite == nullptr) {
    throw InputError("unknown suite " + Quoted(name) + " (expected one of " +
                     SuiteRegistry::Global().NameList() + ")");
  }
  if (suite->members.empty()) return suite->make(data);
  std::vector<BenchCase> cases;
  for (const std::string& member : suite->members) {
    for (BenchCase& c : MakeSuite(member, data)) cases.push_back(std::move(c));
  }
  return cases;
}

std::string SummarizeQuality(const Suite& suite, const std::vector<const RunRecord*>& runs) {
  if (runs.empty()) return "-";
  if (suite.summarize) return suite.summarize(runs);
  std::string text;
  for (const QualityMeasure& m : suite.quality) {
    std::vector<double> values;
    bool any = false;
    for (const RunRecord* r : runs) {
      const double v = QualityOf(*r, m.key);
      any = any || !std::isnan(v);
      values.push_back(std::isnan(v) && m.summary != QualityMeasure::Summary::kMean ? kInf : v);
    }
    if (!any) continue;  // no run measured it (a program's cases without a known best cost)
    double value = 0.0;
    switch (m.summary) {
      case QualityMeasure::Summary::kMean:
        for (double v : values) value += v;
        value /= static_cast<double>(values.size());
        break;
      case QualityMeasure::Summary::kMax:
        for (double v : values) value = std::max(value, v);
        break;
      case QualityMeasure::Summary::kMedian:
        value = UpperMedian(values);
        break;
    }
    text += (text.empty() ? "" : ", ") + (m.label.empty() ? m.key : m.label) + " " +
            Formatted(value, m.format);
  }
  return text.empty() ? "-" : text;
}

QualityMeasure CostErrorMeasure() {
  return {
      .key = "f_error", .factor = 10.0, .floor = 1e-9, .label = "max |f − f*|", .format = "%.1e"};
}

const Suite& SuiteOrCustom(std::string_view name) {
  static const Suite custom{.name = "custom",
                            .description = "a program's own cases",
                            .solved_when =
                                "as the program's cases judge (their f_error where "
                                "they know the optimum)",
                            .quality = {CostErrorMeasure()},
                            .make = {}};
  const Suite* suite = SuiteRegistry::Global().Find(name);
  return suite != nullptr ? *suite : custom;
}

int CompareQuality(const RunRecord& before, const RunRecord& after, std::string* detail) {
  const Suite* suite = &SuiteOrCustom(before.suite);
  int verdict = 0;
  std::string first_detail, verdict_detail;
  for (const QualityMeasure& m : suite->quality) {
    const double x = QualityOf(before, m.key), y = QualityOf(after, m.key);
    const std::string text = m.key + " " + Short(x) + " -> " + Short(y);
    if (first_detail.empty()) first_detail = text;
    const int v = Verdict(m, x, y);
    if (v > verdict || (v != 0 && verdict == 0)) {
      verdict = v;
      verdict_detail = text;
    }
  }
  *detail = verdict != 0 ? verdict_detail : first_detail;
  return verdict;
}

void FillFromSummary(const SolverSummary& s, RunRecord& record, double cost_factor) {
  record.status = ToString(s.status);
  record.message = s.message;
  record.cost = cost_factor * s.final_cost;
  record.parameters = static_cast<int>(s.parameters.size());
  record.initial_cost = cost_factor * s.initial_cost;
  record.x.assign(s.parameters.data(), s.parameters.data() + s.parameters.size());
  record.gradient_norm = cost_factor * s.gradient_norm;
  record.iterations = s.iterations;
  record.evaluations = s.evaluations.function_evaluations();
  record.derivative_evaluations = s.evaluations.derivative_evaluations();
  record.history = s.history;
  for (HistoryPoint& p : record.history) p.best_cost *= cost_factor;
}

BenchCase CaseFromProblem(std::shared_ptr<const Problem> problem, std::string suite,
                          std::string start,
                          std::function<nlohmann::json(const SolverSummary&)> quality,
                          std::function<bool(const SolverSummary&)> solved) {
  BenchCase c;
  c.suite = std::move(suite);
  c.problem = problem->name();
  c.start = std::move(start);
  DescribeProblem(*problem, c);
  c.unsupported = [problem](const Solver& solver) { return solver.Unsupported(*problem); };
  c.run = [problem, quality = std::move(quality), solved = std::move(solved)](
              const Solver& solver, const SolveLimits& limits, RunRecord& record) {
    const SolverSummary s = solver.Solve(*problem, limits);
    FillFromSummary(s, record);
    record.quality = quality ? quality(s) : nlohmann::json::object();
    record.solved = solved(s);
  };
  return c;
}

}  // namespace suspopt::bench
