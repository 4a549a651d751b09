// A request to stop the computation under way as soon as it can: Ctrl-C in the Python module (its
// SIGINT handler sets it while the library works without the GIL), a KeyboardInterrupt raised
// in a Python callback, or a program's own thread. It is read at the library's progress points:
// every evaluation of a problem through the solve protocol (which then fails, and every solver
// stops at its next check, as for a spent evaluation budget), every generation of a Pareto
// search and every run of a benchmark grid. The library never clears it; whoever set it does,
// after the call it interrupted has returned.
//
// Thread safety: a lock-free atomic flag; RequestInterrupt is async-signal-safe.
#pragma once

namespace suspopt {

void RequestInterrupt() noexcept;
bool InterruptRequested() noexcept;
void ClearInterrupt() noexcept;

}  // namespace suspopt
