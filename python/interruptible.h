// The library's long calls from Python (docs/python.md "Ctrl-C"): without the GIL, with Ctrl-C
// turned into an interrupt request (core/common/interrupt.h) that stops the solvers, the Pareto
// search and the benchmark grid at their next progress point, and raised as KeyboardInterrupt
// when the call returns: within a second, where Python's own handler would wait for the whole
// computation to end.
#pragma once

#include <pybind11/pybind11.h>
#include <signal.h>

#include <type_traits>

namespace suspopt::python {

// While it lives, in the main thread and where Python's SIGINT handler is its default one, a
// SIGINT requests an interrupt instead of waiting for the interpreter. Construct and destroy it
// with the GIL held; nested scopes install the handler once, and the outermost clears the
// request when it ends, so that no later call starts interrupted.
class InterruptScope {
 public:
  InterruptScope();
  ~InterruptScope();
  InterruptScope(const InterruptScope&) = delete;
  InterruptScope& operator=(const InterruptScope&) = delete;

 private:
  bool outermost_ = false;
  bool installed_ = false;
  struct sigaction previous_ {};
};

// With the GIL: when an interrupt was requested, clears it and raises KeyboardInterrupt
// (py::error_already_set).
void RaiseIfInterrupted();

// Runs `work` without the GIL inside an InterruptScope, then RaiseIfInterrupted; returns what
// `work` returns.
template <class Work>
auto Interruptible(Work&& work) {
  InterruptScope scope;
  if constexpr (std::is_void_v<decltype(work())>) {
    {
      pybind11::gil_scoped_release release;
      work();
    }
    RaiseIfInterrupted();
  } else {
    auto result = [&] {
      pybind11::gil_scoped_release release;
      return work();
    }();
    RaiseIfInterrupted();
    return result;
  }
}

}  // namespace suspopt::python
