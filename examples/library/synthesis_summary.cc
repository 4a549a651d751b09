// Loads a mechanism with a synthesis block, prints a line, then synthesizes it with Ipopt
// isolated (each fit in a forked child, as the command line runs it) and prints each criterion's
// reduction. Its output through a pipe holds every line once: the library flushes the standard
// streams before it forks and its children write nothing to them (docs/library.md "Processes").
#include <suspopt/core/common/error.h>
#include <suspopt/core/io/mechanism_file.h>
#include <suspopt/problems/mechanism_synthesis.h>
#include <suspopt/solvers/solver_registry.h>

#include <cstdio>
#include <iostream>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: synthesis_summary MECHANISM.yaml\n";
    return 2;
  }
  try {
    const suspopt::Mechanism mechanism = suspopt::LoadMechanism(argv[1]);
    std::cout << mechanism.name() << ": synthesis with ipopt\n";
    std::printf("(printed with printf before the solves)\n");
    const suspopt::SynthesisResult result =
        suspopt::Synthesize(mechanism, *suspopt::MakeSolver("ipopt", {.isolate_ipopt = true}), {});
    for (const suspopt::CriterionOutcome& c : result.criteria) {
      std::cout << "  " << c.name << ": " << c.initial_max << " -> " << c.achieved_max << "\n";
    }
    std::cout << result.status << "\n";
    return result.ok() ? 0 : 4;
  } catch (const suspopt::Error& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
