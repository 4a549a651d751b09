// suspopt.optimize_axle and its result class (python/axle_bindings.cc).
#pragma once

#include <pybind11/pybind11.h>

namespace suspopt::python {

void AddAxleBindings(pybind11::module_& m);

}  // namespace suspopt::python
