#include "core/io/internal/yaml_reader.h"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <unordered_set>

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/common/internal/utf8.h"
#include "core/common/names.h"

namespace suspopt {
namespace {

// Counts documents without building them; only the start of the second one is kept.
class DocumentStarts final : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override { line_ = mark.line; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
  int line() const { return line_; }

 private:
  int line_ = -1;
};

// The 1-based line where a second YAML document starts, 0 when there is none. Two calls of
// HandleNextDocument at most: yaml-cpp 0.7's LoadAll loops forever, allocating, on input such as
// "," (its issue #1040), so it is not used.
int SecondDocumentLine(std::string_view text) {
  std::istringstream in{std::string(text)};
  YAML::Parser parser(in);
  DocumentStarts starts;
  if (!parser.HandleNextDocument(starts)) return 0;
  if (!parser.HandleNextDocument(starts)) return 0;
  // The mark can lie on the previous document's last line: report the separator's line.
  int line = 0;
  for (std::size_t begin = 0; begin < text.size(); ++line) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    const std::string_view row = text.substr(begin, end - begin);
    if (line >= starts.line() && (row.rfind("---", 0) == 0 || row.rfind("...", 0) == 0)) {
      return line + 1;
    }
    begin = end + 1;
  }
  return std::max(starts.line(), 0) + 1;
}

int LineAt(std::string_view text, std::size_t offset) {
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + offset, '\n'));
}

}  // namespace

YAML::Node YamlReader::Load(std::string_view text, std::string_view what) const {
  const std::string not_a = ": not " + std::string(what);
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    throw InputError(source_ + ":" + std::to_string(LineAt(text, nul)) +
                     ": binary data (NUL bytes)" + not_a);
  }
  // Strict UTF-8 (no overlong forms, no surrogates): a binary file would otherwise surface as an
  // odd parse error, and names must be valid text for every output.
  if (const auto bad = FirstInvalidUtf8(text)) {
    throw InputError(source_ + ":" + std::to_string(LineAt(text, *bad)) +
                     ": not UTF-8 text (an invalid byte sequence)" + not_a);
  }
  if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) {
    throw InputError(source_ + ": the file is empty");
  }
  YAML::Node root;
  int second_document = 0;  // its line, 0 when there is none
  try {
    root = YAML::Load(std::string(text));
    second_document = SecondDocumentLine(text);
  } catch (const YAML::DeepRecursion& e) {
    throw InputError(Where(e.mark.line + 1, "") + "nested " + std::to_string(e.depth()) +
                     " levels deep, beyond yaml-cpp's limit");
  } catch (const YAML::ParserException& e) {
    throw InputError(Where(e.mark.line + 1, "") + "YAML syntax error: " + e.msg);
  }
  if (second_document != 0) {
    throw InputError(Where(second_document, "") +
                     "a second YAML document (after '---' or '...'): " + std::string(what) +
                     " holds one");
  }
  return root;
}

void YamlReader::Fail(const YAML::Node& node, const std::string& key,
                      const std::string& message) const {
  int line = -1;
  if (node.IsDefined() && node.Mark().line >= 0) line = node.Mark().line + 1;
  throw InputError(Where(line, key) + message, key);
}

std::string YamlReader::Where(int line, const std::string& key) const {
  std::string where = source_;
  if (line > 0) {
    where += ':';
    where += std::to_string(line);
  }
  where += ": ";
  // Keys can hold text from the file that was refused: keep the message on one line.
  if (!key.empty()) where += OneLine(key) + ": ";
  return where;
}

int YamlReader::LineOf(std::string key) const {
  while (true) {
    if (const auto it = lines_.find(key); it != lines_.end()) return it->second;
    const std::size_t dot = key.rfind('.');
    if (dot == std::string::npos) return -1;
    key.resize(dot);
  }
}

void YamlReader::Record(const std::string& key, const YAML::Node& node) {
  if (node.IsDefined()) lines_.emplace(key, node.Mark().line + 1);
}

std::string YamlReader::Expected(const std::string& key, const std::string& what) const {
  const std::string example = examples_ == nullptr ? std::string() : examples_(key);
  return "expected " + what + (example.empty() ? "" : ", e.g. " + example);
}

YamlReader::EntryList YamlReader::Entries(const YAML::Node& node, const std::string& key,
                                          const std::vector<std::string>& allowed, Keys keys) {
  if (!node.IsMap()) Fail(node, key, Expected(key, "a mapping (key: value pairs)"));
  EntryList entries;
  std::unordered_set<std::string> seen;
  for (const auto& entry : node) {
    if (!entry.first.IsScalar()) Fail(entry.first, key, "expected a plain key");
    const std::string name = entry.first.Scalar();
    if (keys == Keys::kPartNames) {
      if (const std::string problem = PartNameProblem(name); !problem.empty()) {
        Fail(entry.first, key, problem);
      }
    }
    const std::string child = key.empty() ? name : key + "." + name;
    if (!seen.insert(name).second) Fail(entry.first, child, "key appears twice");
    if (keys == Keys::kWords && std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
      std::string expected;
      for (const std::string& a : allowed) {
        if (!expected.empty()) expected += ", ";
        expected += a;
      }
      Fail(entry.first, key,
           "unknown key " + Quoted(name) + " (expected one of: " + expected + ")");
    }
    Record(child, entry.first);
    entries.emplace_back(name, entry.second);
  }
  return entries;
}

std::optional<YAML::Node> YamlReader::Find(const EntryList& entries, const std::string& name) {
  for (const auto& [key, value] : entries) {
    if (key == name) return value;
  }
  return std::nullopt;
}

YAML::Node YamlReader::Require(const YAML::Node& map, const EntryList& entries,
                               const std::string& key, const std::string& name) const {
  if (auto value = Find(entries, name)) return *value;
  Fail(map, key.empty() ? name : key + "." + name, "missing required key '" + name + "'");
}

double YamlReader::Number(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar()) Fail(node, key, "expected a number");
  const std::string& text = node.Scalar();
  const std::string& tag = node.Tag();
  if (tag != "?" && tag != "tag:yaml.org,2002:float" && tag != "tag:yaml.org,2002:int") {
    Fail(node, key,
         "expected a number, got the string " + Quoted(text) +
             (tag == "!" ? " (a quoted value is text: remove the quotes)" : ""));
  }
  double value = 0.0;
  if (!YAML::convert<double>::decode(node, value)) {
    Fail(node, key, "expected a number, got " + Quoted(text));
  }
  if (std::isnan(value)) Fail(node, key, "NaN is not a valid number here");
  if (!std::isfinite(value)) Fail(node, key, "infinite value " + Quoted(text) + " is not allowed");
  return value;
}

bool YamlReader::Boolean(const YAML::Node& node, const std::string& key) const {
  if (node.IsScalar() && node.Tag() == "?") {
    const std::string& text = node.Scalar();
    if (text == "true" || text == "True" || text == "TRUE") return true;
    if (text == "false" || text == "False" || text == "FALSE") return false;
  }
  Fail(node, key,
       "expected true or false" +
           (node.IsScalar() ? ", got " + Quoted(node.Scalar()) : std::string()));
}

double YamlReader::Bounded(const YAML::Node& node, const std::string& key, double limit,
                           const char* what) const {
  const double value = Number(node, key);
  if (std::abs(value) > limit) {
    std::ostringstream text;
    text << what << " " << value << " is beyond the plausible limit of ±" << limit << " mm";
    Fail(node, key, text.str());
  }
  return value;
}

Vec3 YamlReader::Point(const YAML::Node& node, const std::string& key) const {
  if (!node.IsSequence() || node.size() != 3) {
    Fail(node, key, Expected(key, "a point [x, y, z] of three numbers in mm"));
  }
  const double limit = limits::kMaxCoordinateMm;
  return {Bounded(node[0], key, limit, "coordinate"), Bounded(node[1], key, limit, "coordinate"),
          Bounded(node[2], key, limit, "coordinate")};
}

std::string YamlReader::String(const YAML::Node& node, const std::string& key) const {
  if (!node.IsScalar() || node.Scalar().empty()) Fail(node, key, "expected a name");
  return node.Scalar();
}

std::string YamlReader::Name(const YAML::Node& node, const std::string& key) const {
  std::string name = String(node, key);
  if (const std::string problem = PartNameProblem(name); !problem.empty()) {
    Fail(node, key, problem);
  }
  return name;
}

}  // namespace suspopt
