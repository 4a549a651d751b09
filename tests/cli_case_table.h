// The table machinery of the end-to-end tests against hostile input (docs/robustness.md): a case
// is an input, a command, the exit status, the one line expected on stderr and the files left.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "cli_test_support.h"

namespace suspopt::testing {

// Where the payloads try to create files: outside every test's directory.
inline std::string Marker() { return "/tmp/suspopt_pwned_" + std::to_string(getpid()); }

// A YAML double-quoted scalar: the payloads travel through the file exactly.
inline std::string YamlQuoted(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

// Runs `command` (a shell command line that uses $S for the suspopt executable) in `dir`.
inline CommandResult Shell(const std::string& command, const std::string& dir) {
  const std::string err = dir + "/.stderr";
  CommandResult result =
      RunShell("cd '" + dir + "' && export S='" + SUSPOPT_CLI + "' && { " + command + " ; }", err);
  std::filesystem::remove(err);
  return result;
}

inline std::set<std::string> Listing(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    names.insert(entry.path().filename().string());
  }
  return names;
}

// The offset of the first byte in `text` that a terminal would act on: a C0 control other than
// the line feed, DEL, a C1 control (U+0080 to U+009F) or a bidirectional override or isolate;
// npos when there is none.
inline std::size_t FirstRawControl(const std::string& text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if ((c < 0x20 && c != '\n') || c == 0x7F) return i;
    if (c == 0xC2 && i + 1 < text.size()) {
      const unsigned char d = static_cast<unsigned char>(text[i + 1]);
      if (d >= 0x80 && d <= 0x9F) return i;
    }
    if (c == 0xE2 && i + 2 < text.size()) {
      const unsigned char d = static_cast<unsigned char>(text[i + 1]);
      const unsigned char e = static_cast<unsigned char>(text[i + 2]);
      if ((d == 0x80 && e >= 0xAA && e <= 0xAE) || (d == 0x81 && e >= 0xA6 && e <= 0xA9)) return i;
    }
  }
  return std::string::npos;
}

struct Case {
  const char* label;
  std::string input;    // written to mech.yaml in the test directory (when not empty)
  std::string command;  // run in the test directory; $S is suspopt
  int exit_code;
  std::string message;          // expected in stderr (one line); empty: stderr is empty
  std::set<std::string> files;  // what the test directory holds afterwards, besides mech.yaml
  std::map<std::string, std::string> other_inputs = {};  // further files written before the run
};

inline void PrintTo(const Case& c, std::ostream* os) { *os << c.label; }

// Runs the case in a clean scratch directory: the exit status, stderr as the one expected line,
// no raw control byte on either stream, no payload run, and exactly the expected files left.
inline void Check(const Case& c) {
  const std::string dir = Scratch();
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    std::filesystem::remove_all(entry.path());
  }
  std::filesystem::remove(Marker());
  if (!c.input.empty()) WriteFile(dir + "/mech.yaml", c.input);
  for (const auto& [name, text] : c.other_inputs) {
    std::filesystem::create_directories(std::filesystem::path(dir + "/" + name).parent_path());
    WriteFile(dir + "/" + name, text);
  }
  const auto r = Shell(c.command, dir);
  EXPECT_EQ(r.exit_code, c.exit_code) << r.stderr_text;
  if (c.message.empty()) {
    EXPECT_EQ(r.stderr_text, "");
  } else {
    EXPECT_NE(r.stderr_text.find(c.message), std::string::npos) << r.stderr_text;
    EXPECT_EQ(std::count(r.stderr_text.begin(), r.stderr_text.end(), '\n'), 1) << r.stderr_text;
  }
  EXPECT_EQ(FirstRawControl(r.stdout_text), std::string::npos) << "stdout: " << r.stdout_text;
  EXPECT_EQ(FirstRawControl(r.stderr_text), std::string::npos) << "stderr: " << r.stderr_text;
  EXPECT_FALSE(std::filesystem::exists(Marker())) << "a payload ran: " << c.label;
  std::set<std::string> expected = c.files;
  if (!c.input.empty()) expected.insert("mech.yaml");
  for (const auto& [name, text] : c.other_inputs) {
    expected.insert(std::filesystem::path(name).begin()->string());
  }
  EXPECT_EQ(Listing(dir), expected);
}

}  // namespace suspopt::testing
