// suspopt.synthesize, optimize, identify and pareto with their result classes
// (python/usecase_bindings.cc).
#pragma once

#include <pybind11/pybind11.h>

namespace suspopt::python {

void AddUseCaseBindings(pybind11::module_& m);

}  // namespace suspopt::python
