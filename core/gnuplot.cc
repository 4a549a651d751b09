#include "core/gnuplot.h"

#include <cstdio>

#include "core/error.h"

namespace suspopt {

std::string GnuplotString(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

void RunGnuplot(const std::string& script_path) {
  std::string quoted = "'";  // for the shell: ' becomes '\''
  for (char c : script_path) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  quoted += "'";
  const std::string command = "gnuplot " + quoted + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) throw InputError("cannot run gnuplot (install gnuplot-nox)");
  std::string output;
  char buffer[512];
  while (fgets(buffer, sizeof buffer, pipe) != nullptr) output += buffer;
  if (pclose(pipe) != 0) {
    throw InputError("gnuplot failed on " + script_path +
                     (output.empty() ? " (is gnuplot-nox installed?)" : ": " + output));
  }
}

}  // namespace suspopt
