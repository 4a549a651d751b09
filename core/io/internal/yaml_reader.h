// A strict reader of one YAML document, for the files suspopt reads in YAML (its mechanism file,
// docs/mechanism-file.md, and the files it imports, docs/import.md): every refusal is one line,
// "SOURCE:LINE: KEY: what was expected".
#pragma once

#include <yaml-cpp/yaml.h>

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/common/error.h"
#include "core/kinematics/geometry.h"

namespace suspopt {

// Not thread safe (it records the line of every key it visits); one reader per document.
class YamlReader {
 public:
  // An example of what `key` holds, for a message about a value of the wrong shape (one line;
  // empty when there is none).
  using ShapeExamples = std::string (*)(const std::string& key);

  explicit YamlReader(std::string source, ShapeExamples examples = nullptr)
      : source_(std::move(source)), examples_(examples) {}

  // Parses `text`, which must be one YAML document of valid UTF-8 without NUL bytes and not
  // blank. `what` names the expected file in messages ("a YAML mechanism file"). Throws
  // InputError "SOURCE:LINE: ..." for each of those, a YAML syntax error, nesting beyond
  // yaml-cpp's depth limit and a second document.
  YAML::Node Load(std::string_view text, std::string_view what) const;

  // Throws InputError "SOURCE:LINE: KEY: message", LINE that of `node` when it has one; the
  // error's key() is `key`.
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key,
                         const std::string& message) const;

  // "SOURCE:LINE: KEY: " (LINE left out when ≤ 0, KEY when empty; KEY on one line).
  std::string Where(int line, const std::string& key) const;

  // Line of `key` or of its nearest recorded parent ("a.b.c", then "a.b", "a"); -1 when unknown.
  int LineOf(std::string key) const;

  void Record(const std::string& key, const YAML::Node& node);

  // What the keys of a mapping are: fixed words (`allowed`), names of parts (validated by
  // PartNameProblem, core/common/names.h), or anything (checked later by the caller).
  enum class Keys { kWords, kPartNames, kAny };

  using EntryList = std::vector<std::pair<std::string, YAML::Node>>;

  // The entries of a mapping, in file order, each recorded under `key.entry`. Fails on anything
  // but a mapping, on duplicate keys (in linear time: a hash set), on keys outside `allowed`
  // (kWords) and on invalid names (kPartNames).
  EntryList Entries(const YAML::Node& node, const std::string& key,
                    const std::vector<std::string>& allowed, Keys keys = Keys::kWords);

  static std::optional<YAML::Node> Find(const EntryList& entries, const std::string& name);

  // The value of `name` among `entries` (the entries of `map` at `key`); fails when missing.
  YAML::Node Require(const YAML::Node& map, const EntryList& entries, const std::string& key,
                     const std::string& name) const;

  // A plain (unquoted) or !!float / !!int tagged scalar that reads as a finite number: "260" in
  // quotes is a string, not a number.
  double Number(const YAML::Node& node, const std::string& key) const;

  // A plain scalar true or false (True, TRUE, False, FALSE: YAML 1.2's core schema); YAML 1.1's
  // y, n, yes, no, on and off, which yaml-cpp also reads as booleans, are refused as typos.
  bool Boolean(const YAML::Node& node, const std::string& key) const;

  // A number with limit ≥ |value|; `what` names it in the message ("coordinate"), in mm.
  double Bounded(const YAML::Node& node, const std::string& key, double limit,
                 const char* what) const;

  // A point [x, y, z] of three numbers in mm, each within limits::kMaxCoordinateMm.
  Vec3 Point(const YAML::Node& node, const std::string& key) const;

  // "expected WHAT", with the example of `key` when there is one.
  std::string Expected(const std::string& key, const std::string& what) const;

  // A non-empty scalar.
  std::string String(const YAML::Node& node, const std::string& key) const;

  // A part name (link, joint, carrier point): see core/common/names.h.
  std::string Name(const YAML::Node& node, const std::string& key) const;

  const std::string& source() const { return source_; }

 private:
  std::string source_;
  ShapeExamples examples_ = nullptr;
  std::map<std::string, int> lines_;
};

}  // namespace suspopt
