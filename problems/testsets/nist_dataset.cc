#include "problems/testsets/nist_dataset.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string_view>
#include <vector>

#include "core/common/error.h"
#include "core/common/names.h"
#include "core/io/input_file.h"

namespace suspopt {
namespace {

std::vector<std::string_view> Tokens(std::string_view text) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && (text[i] == ' ' || text[i] == '\t')) ++i;
    const std::size_t begin = i;
    while (i < text.size() && text[i] != ' ' && text[i] != '\t') ++i;
    if (i > begin) tokens.push_back(text.substr(begin, i - begin));
  }
  return tokens;
}

// The whole token as a finite number ("15.00E0", "-1.5e-3", "+2"), else nullopt.
std::optional<double> Number(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (error != std::errc() || end != token.data() + token.size() || !std::isfinite(value)) {
    return std::nullopt;
  }
  return value;
}

// The leading count of a header line such as "  2 Predictors (x1 = time; x2 = temperature)".
std::optional<long> LeadingCount(std::string_view line, std::string_view word) {
  const std::vector<std::string_view> tokens = Tokens(line);
  for (std::size_t k = 0; k + 1 < tokens.size(); ++k) {
    if (tokens[k + 1].rfind(word, 0) != 0) continue;
    long value = 0;
    const auto [end, error] =
        std::from_chars(tokens[k].data(), tokens[k].data() + tokens[k].size(), value);
    if (error == std::errc() && end == tokens[k].data() + tokens[k].size()) return value;
  }
  return std::nullopt;
}

}  // namespace

NistDataset ReadNistDataset(const std::string& path) {
  return ParseNistDataset(ReadInputFile(path, "NIST dataset"), path);
}

NistDataset ParseNistDataset(std::string_view text, const std::string& path) {
  NistDataset d;
  const std::size_t slash = path.find_last_of('/');
  d.name = path.substr(slash == std::string::npos ? 0 : slash + 1);
  if (d.name.size() > 4 && d.name.compare(d.name.size() - 4, 4, ".dat") == 0)
    d.name.resize(d.name.size() - 4);

  std::vector<std::string_view> lines;
  for (std::size_t begin = 0; begin < text.size();) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + begin, end - begin);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    begin = end + 1;
  }
  // The data follow the last line that starts with "Data:" (the first is in the description).
  std::size_t data_line = lines.size();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].rfind("Data:", 0) == 0) data_line = i;
  }
  constexpr long kMaxCount = 1000000;
  std::optional<long> predictors, observations, parameter_count;
  std::vector<std::array<double, 4>> parameters;
  std::vector<std::vector<double>> rows;
  bool have_rss = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string_view line = lines[i];
    const auto fail = [&](const std::string& what) {
      throw InputError(path + ":" + std::to_string(i + 1) + ": " + what);
    };
    if (i > data_line) {
      const std::vector<std::string_view> tokens = Tokens(line);
      if (tokens.empty()) continue;
      if (!predictors) fail("data before the header's 'N Predictor' line");
      const auto columns = static_cast<std::size_t>(*predictors + 1);
      if (tokens.size() != columns) {
        fail("expected a data row of " + std::to_string(columns) + " numbers (y and " +
             std::to_string(*predictors) + " predictor" + (*predictors > 1 ? "s" : "") +
             "), found " + std::to_string(tokens.size()) + " fields");
      }
      std::vector<double> row;
      for (const std::string_view token : tokens) {
        const auto value = Number(token);
        if (!value) fail("expected a finite number, got " + Quoted(token));
        row.push_back(*value);
      }
      if (observations && static_cast<long>(rows.size()) >= *observations) {
        fail("more data rows than the " + std::to_string(*observations) +
             " observations the header states");
      }
      rows.push_back(std::move(row));
      continue;
    }
    if (!predictors) predictors = LeadingCount(line, "Predictor");
    if (!parameter_count) parameter_count = LeadingCount(line, "Parameters");
    const std::size_t first = line.find_first_not_of(' ');
    if (first != std::string_view::npos && line[first] == 'b' && first + 1 < line.size() &&
        std::isdigit(static_cast<unsigned char>(line[first + 1])) &&
        line.find('=') != std::string_view::npos) {
      const std::string_view label = line.substr(first + 1, line.find('=') - first - 1);
      long index = 0;
      const std::vector<std::string_view> label_tokens = Tokens(label);
      const std::string_view digits = label_tokens.empty() ? label : label_tokens.front();
      const auto [end, error] =
          std::from_chars(digits.data(), digits.data() + digits.size(), index);
      if (error != std::errc() || end != digits.data() + digits.size()) {
        fail("expected a parameter label b1, b2, ..., got " + Quoted(line.substr(first)));
      }
      if (index != static_cast<long>(parameters.size()) + 1) fail("parameters out of order");
      const std::vector<std::string_view> tokens = Tokens(line.substr(line.find('=') + 1));
      if (tokens.size() != 4) fail("expected 'bK = start1 start2 certified sd'");
      std::array<double, 4> values{};
      for (std::size_t k = 0; k < 4; ++k) {
        const auto value = Number(tokens[k]);
        if (!value) fail("expected a finite number, got " + Quoted(tokens[k]));
        values[k] = *value;
      }
      parameters.push_back(values);
    } else if (line.rfind("Residual Sum of Squares:", 0) == 0) {
      const std::vector<std::string_view> tokens = Tokens(line.substr(24));
      const auto value = tokens.size() == 1 ? Number(tokens[0]) : std::nullopt;
      if (!value) fail("expected the certified residual sum of squares");
      d.certified_rss = *value;
      have_rss = true;
    } else if (line.rfind("Number of Observations:", 0) == 0) {
      const std::vector<std::string_view> tokens = Tokens(line.substr(23));
      const auto value = tokens.size() == 1 ? Number(tokens[0]) : std::nullopt;
      if (!value || *value < 1 || *value > kMaxCount || *value != std::floor(*value)) {
        fail("expected the number of observations (1 to a million)");
      }
      observations = static_cast<long>(*value);
    }
  }
  if (!predictors || *predictors < 1 || *predictors > 9) {
    throw InputError(path + ": no header line 'N Predictor(s)' with 1 ≤ N ≤ 9");
  }
  if (parameters.empty()) throw InputError(path + ": no parameter lines 'bK = ...'");
  if (parameter_count && *parameter_count != static_cast<long>(parameters.size())) {
    throw InputError(path + ": the header states " + std::to_string(*parameter_count) +
                     " parameters, the file lists " + std::to_string(parameters.size()));
  }
  if (!have_rss) throw InputError(path + ": no 'Residual Sum of Squares' line");
  if (!observations) throw InputError(path + ": no 'Number of Observations' line");
  if (static_cast<long>(rows.size()) != *observations) {
    throw InputError(path + ": " + std::to_string(rows.size()) + " data rows after 'Data:', " +
                     "the header states " + std::to_string(*observations) + " observations");
  }
  const auto p = static_cast<Eigen::Index>(parameters.size());
  for (auto& start : d.starts) start.resize(p);
  d.certified.resize(p);
  d.certified_sd.resize(p);
  for (Eigen::Index i = 0; i < p; ++i) {
    const auto& v = parameters[static_cast<std::size_t>(i)];
    d.starts[0](i) = v[0];
    d.starts[1](i) = v[1];
    d.certified(i) = v[2];
    d.certified_sd(i) = v[3];
  }
  const auto n = static_cast<Eigen::Index>(rows.size());
  const auto columns = static_cast<Eigen::Index>(*predictors);
  d.x.resize(n, columns);
  d.y.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& row = rows[static_cast<std::size_t>(i)];
    d.y(i) = row[0];
    for (Eigen::Index k = 0; k < columns; ++k) d.x(i, k) = row[static_cast<std::size_t>(k) + 1];
  }
  return d;
}

double LogRelativeError(const Eigen::VectorXd& estimate, const Eigen::VectorXd& certified) {
  if (estimate.size() != certified.size() || !estimate.allFinite()) return 0.0;
  double lre = 11.0;
  for (Eigen::Index i = 0; i < certified.size(); ++i) {
    const double relative = std::abs(estimate(i) - certified(i)) / std::abs(certified(i));
    const double digits = relative == 0.0 ? 11.0 : -std::log10(relative);
    lre = std::min(lre, std::clamp(digits, 0.0, 11.0));
  }
  return lre;
}

}  // namespace suspopt
