// The suspopt command line tool: apps/cli.h does the work.
#include "apps/cli.h"

int main(int argc, char** argv) { return suspopt::cli::RunSuspopt(argc, argv); }
