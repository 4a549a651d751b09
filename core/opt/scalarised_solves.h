// A multi-objective problem's own solves of one objective made of its several: what ParetoSearch's
// gradient-based polish asks of a problem that offers them (Problem::scalarised_solves()).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace suspopt {

class Solver;  // core/opt/solver.h

// Which objective a polish solve minimises.
struct Scalarisation {
  enum class Kind {
    kOwnWeights,         // every objective, weighed as the problem weighs them itself
    kWeighted,           // every objective, weighed by `weights`
    kSingle,             // objective `objective` alone
    kEpsilonConstraint,  // the others by `weights`, objective `objective` held within `slack` of
                         // its value at the start
  };
  Kind kind = Kind::kOwnWeights;
  std::vector<double> weights = {};  // one per objective (kWeighted, kEpsilonConstraint)
  int objective = -1;                // kSingle, kEpsilonConstraint
  double slack = 0.0;                // kEpsilonConstraint, in the objective's unit
};

// The solves a scalarised solve ran, for the search's record.
struct ScalarisedTally {
  int solves = 0;
  long long calls = 0;  // calls to their problems: residuals, Jacobians, objectives, ... one each
};

class ScalarisedSolves {
 public:
  virtual ~ScalarisedSolves() = default;
  // The parameters a solve of `scalarisation` from `start` by `solver` reaches, or nullopt when it
  // returns none inside the domain; adds what it ran to *tally. Const and sharing nothing between
  // calls: ParetoSearch runs several at once when the problem's thread_safety() allows.
  virtual std::optional<Eigen::VectorXd> SolveScalarised(const Scalarisation& scalarisation,
                                                         const Eigen::VectorXd& start,
                                                         const Solver& solver,
                                                         ScalarisedTally* tally) const = 0;
  // What one unit of objective c is worth when the polish weighs the objectives by the inverse
  // of their values (1: the objectives are already comparable).
  virtual double objective_scale(int /*c*/) const { return 1.0; }
};

}  // namespace suspopt
