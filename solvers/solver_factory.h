// Creates solver adapters by name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/solver.h"

namespace suspopt {

// Settings common to the adapters; 0 keeps each solver's default.
struct SolverSettings {
  int max_iterations = 0;
};

// "lls", "ceres" or "ipopt"; throws InputError naming the known solvers otherwise.
std::unique_ptr<Solver> MakeSolver(const std::string& name, const SolverSettings& settings = {});
std::vector<std::string> SolverNames();

}  // namespace suspopt
