// suspopt.Problem, suspopt.solve and suspopt.solver_names (python/problem_bindings.cc).
#pragma once

#include <pybind11/pybind11.h>

namespace suspopt::python {

void AddProblemBindings(pybind11::module_& m);

}  // namespace suspopt::python
