#include "apps/option_checks.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "apps/travel_option.h"
#include "core/common/error.h"
#include "core/common/names.h"
#include "core/io/output_file.h"

namespace suspopt::cli {
namespace {

namespace fs = std::filesystem;

bool SameFile(const std::string& a, const std::string& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) {
    const bool same = fs::equivalent(a, b, ec);
    if (!ec) return same;
  }
  const fs::path pa = fs::weakly_canonical(fs::absolute(a, ec), ec);
  const fs::path pb = fs::weakly_canonical(fs::absolute(b, ec), ec);
  return pa == pb;
}

}  // namespace

bool ParseDecimal(std::string_view text, double* value) {
  const auto [end, status] = std::from_chars(text.data(), text.data() + text.size(), *value);
  return !text.empty() && status == std::errc() && end == text.data() + text.size() &&
         std::isfinite(*value);
}

CLI::Validator FiniteNumber(double min, double max, bool min_inclusive) {
  std::ostringstream description;
  description << "NUMBER in " << (min_inclusive ? "[" : "(") << min << ", " << max << "]";
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        double value = 0.0;
        if (!ParseDecimal(text, &value)) {
          return "expected a finite number, got " + Quoted(text);
        }
        if (value > max || value < min || (!min_inclusive && value == min)) {
          std::ostringstream out;
          out << "the value " << value << " is outside " << (min_inclusive ? "[" : "(") << min
              << ", " << max << "]";
          return out.str();
        }
        return {};
      },
      description.str());
}

CLI::Validator TravelValue() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        try {
          ParseTravelOption(text);
        } catch (const UsageError& e) {
          return e.what();
        }
        return {};
      },
      "FROM:TO:STEP");
}

void CheckOutputPaths(const std::vector<std::string>& inputs,
                      const std::vector<std::string>& outputs, OutputKind kind) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const std::string& out = outputs[i];
    if (out.empty()) throw UsageError("an output path is empty");
    if (OneLine(out) != out) {
      throw UsageError("output path " + Quoted(out) + " contains a control character");
    }
    if (kind == OutputKind::kFiles) CheckOutputPath(out);
    for (const std::string& in : inputs) {
      if (SameFile(in, out)) {
        throw UsageError("output " + Quoted(out) + " is the input file " + Quoted(in) +
                         ": choose another path");
      }
    }
    for (std::size_t k = 0; k < i; ++k) {
      if (SameFile(outputs[k], out)) {
        throw UsageError("outputs " + Quoted(outputs[k]) + " and " + Quoted(out) +
                         " are the same file: choose different paths");
      }
    }
  }
}

std::string OptionOf(const SpecError& error) {
  const std::string& field = error.field();
  if (field == "design.targets") return "--target";
  std::string option = "--" + field.substr(field.rfind('.') + 1);
  std::replace(option.begin(), option.end(), '_', '-');
  return option;
}

CLI::Option* AddListOption(CLI::App* cmd, const std::string& name, std::vector<std::string>* items,
                           const std::string& help, std::vector<std::string> known) {
  std::string defaults;
  for (const std::string& item : *items) defaults += (defaults.empty() ? "" : ",") + item;
  const auto parse = [items, name, known](const std::vector<std::string>& given) {
    items->clear();
    for (const std::string& list : given) {
      for (std::size_t begin = 0;;) {
        const std::size_t comma = list.find(',', begin);
        const std::string item = list.substr(begin, comma - begin);
        if (item.empty()) {
          throw CLI::ValidationError(name, "an empty item in " + Quoted(list) +
                                               " (two commas in a row, or one at an end)");
        }
        if (!known.empty() && std::find(known.begin(), known.end(), item) == known.end()) {
          std::string list_of_known;
          for (const std::string& k : known)
            list_of_known += (list_of_known.empty() ? "" : ", ") + k;
          throw CLI::ValidationError(name, Quoted(item) + " is not one of " + list_of_known);
        }
        if (std::find(items->begin(), items->end(), item) != items->end()) {
          throw CLI::ValidationError(name, Quoted(item) + " given twice");
        }
        items->push_back(item);
        if (comma == std::string::npos) break;
        begin = comma + 1;
      }
    }
  };
  CLI::Option* option = cmd->add_option_function<std::vector<std::string>>(name, parse, help);
  if (!defaults.empty()) option->default_str(defaults);
  return option;
}

std::string PlotStem(const std::string& path) {
  for (const std::string e : {".svg", ".png"}) {
    if (path.size() > e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0) {
      return path.substr(0, path.size() - e.size());
    }
  }
  return path;
}

std::vector<std::string> GivenOptions(const CLI::App& cmd, const std::vector<std::string>& names) {
  std::vector<std::string> given;
  for (const std::string& name : names) {
    if (cmd.count(name) > 0) given.push_back(name);
  }
  return given;
}

}  // namespace suspopt::cli
