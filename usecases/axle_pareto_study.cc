#include "usecases/axle_pareto_study.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/common/error.h"
#include "solvers/solver_registry.h"
#include "usecases/optimize_axle.h"
#include "usecases/pareto_study.h"

namespace suspopt {
namespace {

std::string FrontNumber(double v, const char* format = "%.10g") {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, format, v);
  return buffer;
}

std::string CoordinateName(const AxleDesignCoordinate& k) {
  return k.ref.name + "_" + std::string(1, "xyz"[k.axis]) + "_mm" +
         (k.ref.side == Side::kRight ? "_right" : "");
}

}  // namespace

void CheckAxleParetoSpec(const AxleParetoSpec& spec) {
  if (spec.design.targets.size() < 2) {
    throw SpecError("AxleParetoSpec", "design.targets",
                    "a Pareto front needs two targets or more (each an objective)");
  }
  if (!spec.reference.empty() && spec.reference.size() != spec.design.targets.size()) {
    throw SpecError("AxleParetoSpec", "reference",
                    std::to_string(spec.design.targets.size()) +
                        " values expected (one per objective), got " +
                        std::to_string(spec.reference.size()));
  }
  for (const double r : spec.reference) {
    if (!(r > 0.0 && r <= kMaxParetoReference)) {
      throw SpecError("AxleParetoSpec", "reference", "every value must be a number in (0, 1e11]");
    }
  }
}

AxleParetoReport AxleParetoFront(AxleDesign design, const AxleParetoSpec& spec) {
  CheckAxleParetoSpec(spec);
  if (spec.free_sides) design = WithExplicitRight(std::move(design), spec.right_file);
  AxleParetoReport report;
  auto problem = std::make_shared<const AxleDesignProblem>(std::move(design), spec.design);
  CheckEveryTargetMoves(problem);
  report.objectives = std::make_shared<const AxleDesignObjectives>(problem);
  for (std::size_t t = 0; t < spec.design.targets.size(); ++t) {
    report.names.push_back("rms_" + problem->target_name(t));
  }
  std::unique_ptr<Solver> polisher;
  if (spec.polish != "none") {
    polisher = MakeWholeMechanismSolver(spec.polish, {spec.polish_iterations, false});
  }
  const ParetoOptions options{.population = spec.population,
                              .generations = spec.generations,
                              .seed = spec.seed,
                              .threads = spec.threads,
                              .polisher = polisher.get(),
                              .progress = spec.progress};
  if (const auto refusal = RefuseParetoOptions(*report.objectives, options)) {
    if (refusal->option.empty()) throw InputError(refusal->reason);
    throw SpecError("AxleParetoSpec", refusal->option, refusal->reason);
  }
  report.search = ParetoSearch(*report.objectives, options);
  for (const ParetoDesign& d : report.search.front) {
    report.designs.push_back(problem->DesignAt(d.parameters));
  }
  if (report.search.front.empty()) return report;
  std::vector<std::vector<double>> points;
  for (const ParetoDesign& d : report.search.front) points.push_back(d.objectives);
  HypervolumeReference reference = ReferenceFor(report.search, spec.reference);
  report.reference = std::move(reference.point);
  report.reference_kind = std::move(reference.kind);
  report.hypervolume = Hypervolume(points, report.reference, &report.designs_counted);
  return report;
}

std::string AxleFrontCsv(const AxleParetoReport& report) {
  const AxleDesignProblem& problem = report.objectives->problem();
  std::ostringstream csv;
  csv << "design";
  for (const std::string& n : report.names) csv << "," << n;
  for (const AxleDesignCoordinate& k : problem.coordinates()) csv << "," << CoordinateName(k);
  csv << "\n";
  for (std::size_t d = 0; d < report.search.front.size(); ++d) {
    const ParetoDesign& design = report.search.front[d];
    csv << d;
    for (double f : design.objectives) csv << "," << FrontNumber(f);
    for (Eigen::Index i = 0; i < design.parameters.size(); ++i) {
      csv << "," << FrontNumber(design.parameters[i]);
    }
    csv << "\n";
  }
  return csv.str();
}

nlohmann::json ToJson(const AxleParetoReport& report) {
  const AxleDesignProblem& problem = report.objectives->problem();
  nlohmann::json front = nlohmann::json::array();
  for (const ParetoDesign& d : report.search.front) {
    front.push_back({{"origin", ToString(d.origin)}, {"objectives", d.objectives}});
  }
  nlohmann::json targets = nlohmann::json::array();
  for (std::size_t t = 0; t < problem.spec().targets.size(); ++t) {
    targets.push_back({{"target", problem.target_name(t)},
                       {"objective", report.names[t]},
                       {"tolerance", problem.tolerances()[t]}});
  }
  const ParetoResult& s = report.search;
  return {{"command", "pareto"},
          {"axle", problem.initial().left.name},
          {"sides", problem.initial().mirrored() ? "mirrored" : "free"},
          {"coordinates", problem.parameter_count()},
          {"targets", std::move(targets)},
          {"initial_objectives", s.initial_objectives},
          {"front", std::move(front)},
          {"evaluations", s.evaluations},
          {"unassembled_evaluations", s.unassembled_evaluations},
          {"evolution_seconds", s.evolution_seconds},
          {"polish_solves", s.polish_solves},
          {"polish_seconds", s.polish_seconds},
          {"front_from_polish", s.front_from_polish},
          {"reference", report.reference},
          {"reference_kind", report.reference_kind},
          {"hypervolume", report.hypervolume},
          {"designs_counted", report.designs_counted}};
}

std::string AxleParetoTable(const AxleParetoReport& report) {
  const ParetoResult& s = report.search;
  std::ostringstream out;
  out << report.objectives->problem().initial().left.name << ": " << s.front.size()
      << " designs on the front (" << s.evaluations << " NSGA-II evaluations, " << s.polish_solves
      << " polish solves; " << FrontNumber(s.evolution_seconds + s.polish_seconds, "%.1f")
      << " s)\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %-8s %-9s", "design", "origin");
  out << line;
  for (const std::string& n : report.names) out << " " << n;
  out << "\n";
  std::snprintf(line, sizeof line, "  %-8s %-9s", "initial", "");
  out << line;
  for (std::size_t k = 0; k < report.names.size(); ++k) {
    std::snprintf(line, sizeof line, " %*.4f", static_cast<int>(report.names[k].size()),
                  s.initial_objectives[k]);
    out << line;
  }
  out << "\n";
  for (std::size_t d = 0; d < s.front.size(); ++d) {
    std::snprintf(line, sizeof line, "  %-8zu %-9s", d,
                  std::string(ToString(s.front[d].origin)).c_str());
    out << line;
    for (std::size_t k = 0; k < report.names.size(); ++k) {
      std::snprintf(line, sizeof line, " %*.4f", static_cast<int>(report.names[k].size()),
                    s.front[d].objectives[k]);
      out << line;
    }
    out << "\n";
  }
  out << "  hypervolume " << FrontNumber(report.hypervolume, "%.6g") << " up to (";
  for (std::size_t k = 0; k < report.reference.size(); ++k) {
    out << (k ? ", " : "") << FrontNumber(report.reference[k], "%.4g");
  }
  out << ") (" << report.reference_kind << "), " << report.designs_counted << " of "
      << s.front.size() << " designs inside it\n";
  return out.str();
}

}  // namespace suspopt
