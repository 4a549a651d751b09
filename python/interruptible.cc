#include "python/interruptible.h"

#include "core/common/interrupt.h"

namespace py = pybind11;

namespace suspopt::python {
namespace {

// Scopes alive, counted with the GIL held.
int depth = 0;

void OnInterrupt(int) { RequestInterrupt(); }

// Whether Python would raise KeyboardInterrupt for a SIGINT here: the main thread, with the
// default handler (a program's own handler, or SIG_IGN, is left alone).
bool PythonWouldInterrupt() {
  const py::module_ threading = py::module_::import("threading");
  if (!threading.attr("current_thread")().is(threading.attr("main_thread")())) return false;
  const py::module_ signal_module = py::module_::import("signal");
  return signal_module.attr("getsignal")(signal_module.attr("SIGINT"))
      .is(signal_module.attr("default_int_handler"));
}

}  // namespace

InterruptScope::InterruptScope() : outermost_(depth++ == 0) {
  if (!outermost_ || !PythonWouldInterrupt()) return;
  struct sigaction action {};
  action.sa_handler = OnInterrupt;
  sigemptyset(&action.sa_mask);
  installed_ = sigaction(SIGINT, &action, &previous_) == 0;
}

InterruptScope::~InterruptScope() {
  --depth;
  if (installed_) sigaction(SIGINT, &previous_, nullptr);
  if (outermost_) ClearInterrupt();
}

void RaiseIfInterrupted() {
  if (!InterruptRequested()) return;
  ClearInterrupt();
  PyErr_SetNone(PyExc_KeyboardInterrupt);
  throw py::error_already_set();
}

}  // namespace suspopt::python
