// Runs the suspopt executable for end-to-end tests.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace suspopt::testing {

struct CommandResult {
  int exit_code = -1;
  std::string stdout_text;
  std::string stderr_text;
};

inline std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Runs `command_line` through the shell with its stderr sent to `stderr_path`; stdout and
// stderr come back separately.
inline CommandResult RunShell(const std::string& command_line, const std::string& stderr_path) {
  CommandResult result;
  FILE* pipe = popen((command_line + " 2>'" + stderr_path + "'").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.stdout_text.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.stderr_text = ReadFile(stderr_path);
  return result;
}

// Runs `suspopt ARGS` through the shell; stdout and stderr are captured separately.
inline CommandResult RunCli(const std::string& args, const std::string& scratch) {
  return RunShell(std::string(SUSPOPT_CLI) + " " + args, scratch + "/stderr.txt");
}

// A scratch directory of the running test's own: ctest runs tests in parallel.
inline std::string Scratch() {
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : name) {
    if (c == '/' || c == ' ') c = '_';
  }
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / ("suspopt_" + name);
  std::filesystem::create_directories(dir);
  return dir.string();
}

inline void WriteFile(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// `text` with the first `from` replaced by `to`; throws when `from` is not in it (a test edit
// that no longer applies must not pass silently).
inline std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::logic_error("test edit not found: " + from);
  return text.replace(at, from.size(), to);
}

// Whether `text` (an aligned table, core/io/text_table.h) has a line whose columns, two or more
// spaces apart, begin with `cells`.
inline bool HasRow(const std::string& text, const std::vector<std::string>& cells) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> columns;
    for (std::size_t begin = line.find_first_not_of(' '); begin != std::string::npos;) {
      std::size_t end = line.find("  ", begin);
      columns.push_back(line.substr(begin, end == std::string::npos ? end : end - begin));
      begin = end == std::string::npos ? end : line.find_first_not_of(' ', end);
    }
    if (columns.size() >= cells.size() && std::equal(cells.begin(), cells.end(), columns.begin())) {
      return true;
    }
  }
  return false;
}

// True when process `pid` no longer runs: gone, or a zombie waiting for its reaper.
inline bool ProcessEnded(int pid) {
  const std::string stat = ReadFile("/proc/" + std::to_string(pid) + "/stat");
  const std::size_t paren = stat.rfind(')');
  return stat.empty() || (paren != std::string::npos && paren + 2 < stat.size() &&
                          (stat[paren + 2] == 'Z' || stat[paren + 2] == 'X'));
}

}  // namespace suspopt::testing
