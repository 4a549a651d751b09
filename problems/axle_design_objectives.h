// An axle's design as a multi-objective problem (docs/axles.md "Pareto fronts of an axle"): one
// objective per target of an AxleDesignProblem, its RMS deviation in tolerances, for ParetoSearch.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/opt/problem.h"
#include "core/opt/scalarised_solves.h"
#include "problems/axle_design_problem.h"

namespace suspopt {

// Objective c: √(Σ_i r_ci² / n_c), the RMS over target c's rows of (achieved − target)/tolerance
// (the weights ignored). The parameters and bounds are the problem's. Scalarised solves minimise
// Σ_c w_c · objective_c² as the least squares of an AxleDesignProblem whose targets weigh w_c/n_c
// (kOwnWeights: w_c = 1; kSingle: target c alone), on central differences; the ε-constraint is
// not offered (ParetoSearch then polishes by weights). Thread safety: kConstant.
class AxleDesignObjectives final : public Problem, public ScalarisedSolves {
 public:
  // Throws std::invalid_argument for a problem with fewer than two targets.
  explicit AxleDesignObjectives(std::shared_ptr<const AxleDesignProblem> problem);

  std::string name() const override { return "objectives:" + problem_->name(); }
  int parameter_count() const override { return problem_->parameter_count(); }
  Eigen::VectorXd start() const override { return problem_->start(); }
  Eigen::VectorXd lower_bounds() const override { return problem_->lower_bounds(); }
  Eigen::VectorXd upper_bounds() const override { return problem_->upper_bounds(); }
  int objective_count() const override;
  // false, every value kInfeasibleObjective, outside the domain.
  bool Objectives(const double* x, double* values) const override;
  const ScalarisedSolves* scalarised_solves() const override { return this; }
  std::optional<Eigen::VectorXd> SolveScalarised(const Scalarisation& scalarisation,
                                                 const Eigen::VectorXd& start, const Solver& solver,
                                                 ScalarisedTally* tally) const override;

  const AxleDesignProblem& problem() const { return *problem_; }

 private:
  std::shared_ptr<const AxleDesignProblem> problem_;
};

}  // namespace suspopt
