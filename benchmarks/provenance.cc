#include "benchmarks/provenance.h"

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <thread>

#include "solvers/library_versions.h"
#include "suspopt_build_stamp.h"

namespace suspopt::bench {
namespace {

std::string CpuModel() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  for (std::string line; std::getline(cpuinfo, line);) {
    if (line.rfind("model name", 0) == 0) {
      const std::size_t colon = line.find(':');
      if (colon != std::string::npos && colon + 2 <= line.size()) return line.substr(colon + 2);
    }
  }
  return "unknown";
}

std::string HostName() {
  char name[256] = {};
  return gethostname(name, sizeof name - 1) == 0 ? std::string(name) : std::string("unknown");
}

std::string UtcNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

}  // namespace

std::string VersionLine() {
  return std::string("suspopt ") + SUSPOPT_VERSION + " (commit " + SUSPOPT_GIT_COMMIT + ", " +
         SUSPOPT_BUILD_TYPE + " build)";
}

std::vector<std::string> ProcessCommandLine() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::vector<std::string> args;
  for (std::string arg; std::getline(in, arg, '\0');) args.push_back(arg);
  return args;
}

nlohmann::json Provenance(const std::vector<const Solver*>& solvers,
                          const std::vector<std::string>& command_line,
                          const std::string& data_dir) {
  nlohmann::json options = nlohmann::json::object();
  for (const Solver* s : solvers) options[s->name()] = s->options();
  return {
      {"suspopt",
       {{"version", SUSPOPT_VERSION},
        {"commit", SUSPOPT_GIT_COMMIT},
        {"build_type", SUSPOPT_BUILD_TYPE}}},
      {"libraries", SolverLibraryVersions()},
      {"compiler", std::string(
#if defined(__clang__)
                       "clang "
#elif defined(__GNUC__)
                       "g++ "
#endif
                       ) +
                       __VERSION__},
      {"machine",
       {{"cpu", CpuModel()}, {"cores", std::thread::hardware_concurrency()}, {"host", HostName()}}},
      {"date", UtcNow()},
      {"command_line", command_line},
      {"data_dir", data_dir},
      {"solvers", options}};
}

}  // namespace suspopt::bench
