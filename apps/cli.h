// The suspopt command line: parses the arguments, runs the command and prints, with the exit
// statuses of apps/exit_codes.h. A library function, so that a test (or a program that adds its
// own solvers and criteria to the registries) runs the very command a user types.
#pragma once

namespace suspopt::cli {

// Runs `suspopt ARGS...` (argv[0] is the program's name) on this process's standard streams and
// returns the exit status. Never throws.
int RunSuspopt(int argc, char** argv);

}  // namespace suspopt::cli
