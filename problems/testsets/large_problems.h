// Scalable sparse problems, for studies at 10² to 10⁵ unknowns (the `large` suite). Least squares
// with known solutions: five of Moré, Garbow and Hillstrom's variable-dimension functions
// (extended Rosenbrock 21, Broyden tridiagonal 30, Broyden banded 31, discrete boundary value 28,
// and the discrete integral equation 29, lifted: its two running sums as unknowns, so that its
// Jacobian, dense in MGH's form, is sparse) and the Bratu problem of COPS (Dolan, Moré & Munson
// 2004) as its discretised equations, each with a zero-residual solution (f* = 0) and a few
// unknowns per residual; Jacobians exact and sparse (core/opt/sparse_autodiff_problem.h). And COPS'
// minimal surface with obstacle, a scalar objective (the area) with bounds (the obstacle), whose
// optimum is known by its first-order conditions only; gradient and Hessian exact, the Hessian
// sparse (core/opt/sparse_autodiff_objective.h).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/opt/problem.h"

namespace suspopt {

// "extended_rosenbrock", "broyden_tridiagonal", "broyden_banded", "discrete_boundary_value",
// "discrete_integral_equation", "bratu" (least squares), "minimal_surface" (a scalar objective
// with bounds).
const std::vector<std::string>& LargeProblemNames();

// The sizes the `large` suite runs each problem at.
inline const std::vector<int>& LargeProblemSizes() {
  static const std::vector<int> sizes = {100, 1000, 10000, 100000};
  return sizes;
}

// Problem `name` with about `n` unknowns: exactly n, except the extended Rosenbrock's (n rounded
// down to even), the discrete integral equation's (3 k for MGH's k = n / 3, rounded down), Bratu's
// and the minimal surface's (the largest m² ≤ n on an m × m grid). Named
// "NAME_nN" with the actual N. Throws InputError for an unknown name or n outside [4, 10⁷].
std::unique_ptr<Problem> MakeLargeProblem(const std::string& name, int n);

}  // namespace suspopt
