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

namespace {

constexpr long kMaxCount = 1000000;

std::vector<std::string_view> Lines(std::string_view text) {
  std::vector<std::string_view> lines;
  for (std::size_t begin = 0; begin < text.size();) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + begin, end - begin);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    begin = end + 1;
  }
  return lines;
}

// Throws InputError "PATH:LINE: what".
struct LineError {
  const std::string& path;
  std::size_t line = 0;  // 0-based
  [[noreturn]] void operator()(const std::string& what) const {
    throw InputError(path + ":" + std::to_string(line + 1) + ": " + what);
  }
};

// What the lines before the data state.
struct NistHeader {
  std::optional<long> predictors, observations, parameter_count;
  std::vector<std::array<double, 4>> parameters;  // start 1, start 2, certified, sd
  std::optional<double> certified_rss;
};

// The values of a parameter line "bK = start1 start2 certified sd" (nullopt: `line` is none).
std::optional<std::array<double, 4>> ParameterLine(std::string_view line, std::size_t listed,
                                                   const LineError& fail) {
  const std::size_t first = line.find_first_not_of(' ');
  if (first == std::string_view::npos || line[first] != 'b' || first + 1 >= line.size() ||
      !std::isdigit(static_cast<unsigned char>(line[first + 1])) ||
      line.find('=') == std::string_view::npos) {
    return std::nullopt;
  }
  const std::string_view label = line.substr(first + 1, line.find('=') - first - 1);
  long index = 0;
  const std::vector<std::string_view> label_tokens = Tokens(label);
  const std::string_view digits = label_tokens.empty() ? label : label_tokens.front();
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
  if (error != std::errc() || end != digits.data() + digits.size()) {
    fail("expected a parameter label b1, b2, ..., got " + Quoted(line.substr(first)));
  }
  if (index != static_cast<long>(listed) + 1) fail("parameters out of order");
  const std::vector<std::string_view> tokens = Tokens(line.substr(line.find('=') + 1));
  if (tokens.size() != 4) fail("expected 'bK = start1 start2 certified sd'");
  std::array<double, 4> values{};
  for (std::size_t k = 0; k < 4; ++k) {
    const auto value = Number(tokens[k]);
    if (!value) fail("expected a finite number, got " + Quoted(tokens[k]));
    values[k] = *value;
  }
  return values;
}

// The single number after a header line's `prefix` (nullopt: none).
std::optional<double> NumberAfter(std::string_view line, std::size_t prefix) {
  const std::vector<std::string_view> tokens = Tokens(line.substr(prefix));
  return tokens.size() == 1 ? Number(tokens[0]) : std::nullopt;
}

void ReadHeaderLine(std::string_view line, const LineError& fail, NistHeader* h) {
  if (!h->predictors) h->predictors = LeadingCount(line, "Predictor");
  if (!h->parameter_count) h->parameter_count = LeadingCount(line, "Parameters");
  if (const auto values = ParameterLine(line, h->parameters.size(), fail)) {
    h->parameters.push_back(*values);
  } else if (line.rfind("Residual Sum of Squares:", 0) == 0) {
    h->certified_rss = NumberAfter(line, 24);
    if (!h->certified_rss) fail("expected the certified residual sum of squares");
  } else if (line.rfind("Number of Observations:", 0) == 0) {
    const std::optional<double> value = NumberAfter(line, 23);
    if (!value || *value < 1 || *value > kMaxCount || *value != std::floor(*value)) {
      fail("expected the number of observations (1 to a million)");
    }
    h->observations = static_cast<long>(*value);
  }
}

// A data row "y x1 ... xN" of the predictors the header stated.
std::vector<double> DataRow(const std::vector<std::string_view>& tokens, const NistHeader& h,
                            std::size_t rows_read, const LineError& fail) {
  if (!h.predictors) fail("data before the header's 'N Predictor' line");
  const auto columns = static_cast<std::size_t>(*h.predictors + 1);
  if (tokens.size() != columns) {
    fail("expected a data row of " + std::to_string(columns) + " numbers (y and " +
         std::to_string(*h.predictors) + " predictor" + (*h.predictors > 1 ? "s" : "") +
         "), found " + std::to_string(tokens.size()) + " fields");
  }
  std::vector<double> row;
  for (const std::string_view token : tokens) {
    const auto value = Number(token);
    if (!value) fail("expected a finite number, got " + Quoted(token));
    row.push_back(*value);
  }
  if (h.observations && static_cast<long>(rows_read) >= *h.observations) {
    fail("more data rows than the " + std::to_string(*h.observations) +
         " observations the header states");
  }
  return row;
}

// Refuses a header that misses a line or disagrees with the data.
void CheckHeader(const NistHeader& h, std::size_t rows, const std::string& path) {
  if (!h.predictors || *h.predictors < 1 || *h.predictors > 9) {
    throw InputError(path + ": no header line 'N Predictor(s)' with 1 ≤ N ≤ 9");
  }
  if (h.parameters.empty()) throw InputError(path + ": no parameter lines 'bK = ...'");
  if (h.parameter_count && *h.parameter_count != static_cast<long>(h.parameters.size())) {
    throw InputError(path + ": the header states " + std::to_string(*h.parameter_count) +
                     " parameters, the file lists " + std::to_string(h.parameters.size()));
  }
  if (!h.certified_rss) throw InputError(path + ": no 'Residual Sum of Squares' line");
  if (!h.observations) throw InputError(path + ": no 'Number of Observations' line");
  if (static_cast<long>(rows) != *h.observations) {
    throw InputError(path + ": " + std::to_string(rows) + " data rows after 'Data:', " +
                     "the header states " + std::to_string(*h.observations) + " observations");
  }
}

// Fills `d` from a checked header and its rows.
void Assemble(const NistHeader& h, const std::vector<std::vector<double>>& rows, NistDataset* d) {
  d->certified_rss = *h.certified_rss;
  const auto p = static_cast<Eigen::Index>(h.parameters.size());
  for (auto& start : d->starts) start.resize(p);
  d->certified.resize(p);
  d->certified_sd.resize(p);
  for (Eigen::Index i = 0; i < p; ++i) {
    const auto& v = h.parameters[static_cast<std::size_t>(i)];
    d->starts[0](i) = v[0];
    d->starts[1](i) = v[1];
    d->certified(i) = v[2];
    d->certified_sd(i) = v[3];
  }
  const auto n = static_cast<Eigen::Index>(rows.size());
  const auto columns = static_cast<Eigen::Index>(*h.predictors);
  d->x.resize(n, columns);
  d->y.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& row = rows[static_cast<std::size_t>(i)];
    d->y(i) = row[0];
    for (Eigen::Index k = 0; k < columns; ++k) d->x(i, k) = row[static_cast<std::size_t>(k) + 1];
  }
}

}  // namespace

NistDataset ParseNistDataset(std::string_view text, const std::string& path) {
  NistDataset d;
  const std::size_t slash = path.find_last_of('/');
  d.name = path.substr(slash == std::string::npos ? 0 : slash + 1);
  if (d.name.size() > 4 && d.name.compare(d.name.size() - 4, 4, ".dat") == 0)
    d.name.resize(d.name.size() - 4);
  const std::vector<std::string_view> lines = Lines(text);
  // The data follow the last line that starts with "Data:" (the first is in the description).
  std::size_t data_line = lines.size();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].rfind("Data:", 0) == 0) data_line = i;
  }
  NistHeader header;
  std::vector<std::vector<double>> rows;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const LineError fail{path, i};
    if (i <= data_line) {
      ReadHeaderLine(lines[i], fail, &header);
      continue;
    }
    const std::vector<std::string_view> tokens = Tokens(lines[i]);
    if (!tokens.empty()) rows.push_back(DataRow(tokens, header, rows.size(), fail));
  }
  CheckHeader(header, rows.size(), path);
  Assemble(header, rows, &d);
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
