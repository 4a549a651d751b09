// suspopt.optimize and suspopt.identify with their result classes (python/fit_bindings.cc).
#pragma once

#include <pybind11/pybind11.h>

namespace suspopt::python {

void AddFitBindings(pybind11::module_& m);

}  // namespace suspopt::python
