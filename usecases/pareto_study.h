// A Pareto study of the whole mechanism as a library call (docs/optimisation.md "Pareto fronts"):
// the deviation from the target of each chosen criterion an objective (DesignObjectives), the
// front found by ParetoSearch (NSGA-II and the gradient-based polish), its hypervolume, and the
// writers of what `suspopt pareto` prints and writes (front.csv, pareto.json).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json_fwd.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/mechanism.h"
#include "problems/design_objectives.h"
#include "problems/design_targets.h"
#include "solvers/pareto_search.h"
#include "usecases/envelopes.h"

namespace suspopt {

// The largest coordinate of a hypervolume reference point (objectives are deviations in
// tolerances or mm).
inline constexpr double kMaxParetoReference = 1e11;

struct ParetoStudySpec {
  TargetRequest targets;
  std::string mechanism_path;           // the name the mechanism was read from, for messages
  std::vector<std::string> objectives;  // criterion names; empty: every target's
  DeviationMeasure measure = DeviationMeasure::kRms;
  int population = 64;  // NSGA-II: a multiple of 4 from 8
  int generations = 100;
  std::uint64_t seed = 1;
  int threads = 1;
  // Whole-mechanism solver of the polish and the anchors ("ceres", "nlopt-slsqp"), followed by
  // nlopt-slsqp's ε-constraint step; "none": the NSGA-II front alone.
  std::string polish = "ceres";
  int polish_iterations = 200;
  // The hypervolume's reference point, one value per objective; empty: the initial design's
  // objectives, or the front's nadir + 10 % where the initial design does not assemble.
  std::vector<double> reference;
  // Called after every generation with (generation, generations); may be empty.
  std::function<void(int, int)> progress;
};

struct ParetoReport {
  std::string mechanism = {};
  std::string mechanism_file = {};      // the mechanism studied, as a file (MechanismFileText)
  std::vector<std::string> names = {};  // the objectives' columns: MEASURE_CRITERION ("rms_track")
  std::vector<std::string> units = {};  // "tolerances of 1 mm" (rms) or "mm" (max)
  ParetoResult search = {};
  std::vector<std::vector<Vec3>> joints = {};      // per front design, its chassis joints
  std::vector<MechanismDescription> designs = {};  // per front design, the mechanism it makes
  bool initial_assembles = false;
  std::vector<double> reference = {};
  std::string reference_kind = {};  // "given", "initial design" or "front's nadir + 10 %"
  double hypervolume = 0.0;
  int designs_counted = 0;  // front designs inside the reference
  std::string targets_source = {};
  std::vector<std::string> held = {};
  std::string envelopes = {};               // EnvelopedMechanism::source()
  std::vector<std::string> defaulted = {};  // joints that took the default envelope
  std::vector<std::string> joint_ids = {};  // "link.joint", in the mechanism's order
  // The design best in objective k, by index into search.front.
  std::size_t BestIn(std::size_t k) const;
};

// Objective names are checked before anything is read: SpecError "ParetoStudySpec::objectives:
// unknown criterion 'NAME' (known: ...)" for one that is not a criterion.
void CheckParetoObjectives(const std::vector<std::string>& names);

// A study prepared and checked (everything that can be refused is refused here, before anything
// runs or is written), then run.
class ParetoStudy {
 public:
  // Throws SpecError (core/common/error.h) naming the field: objectives (an unknown one, one with
  // no target, fewer than two), reference (the wrong size, a value not in (0, 1e11]),
  // polish_iterations, population (options ParetoOptionsProblem refuses); InputError for an
  // unknown polish solver and where MakeDesignTargets and DesignObjectives refuse the mechanism.
  ParetoStudy(const Mechanism& mechanism, ParetoStudySpec spec);

  const std::vector<std::string>& names() const { return names_; }
  // Throws InputError where pagmo refuses the problem. The front may be empty (no design that
  // assembles).
  ParetoReport Run() const;

 private:
  ParetoStudySpec spec_;
  EnvelopedMechanism initial_;
  DesignTargets targets_;
  std::unique_ptr<DesignObjectives> objectives_;  // owned: it holds the mechanism
  std::unique_ptr<Solver> polisher_, constrained_polisher_;
  std::vector<std::string> names_;
};

// front.csv: design, the objectives, then every chassis joint's coordinates (numbers only).
std::string FrontCsv(const ParetoReport& report);

// pareto.json (docs/optimisation.md "Pareto fronts").
nlohmann::json ToJson(const ParetoReport& report, const ParetoStudySpec& spec);

// The table `suspopt pareto` prints, without the list of files written.
std::string ParetoTable(const ParetoReport& report, const ParetoStudySpec& spec);

}  // namespace suspopt
