#include "problems/nist_dataset.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/error.h"

namespace suspopt {
namespace {

std::vector<double> NumbersIn(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> numbers;
  double value;
  while (in >> value) numbers.push_back(value);
  return numbers;
}

}  // namespace

NistDataset ReadNistDataset(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open the NIST dataset");
  NistDataset d;
  const std::size_t slash = path.find_last_of('/');
  d.name = path.substr(slash == std::string::npos ? 0 : slash + 1);
  if (d.name.size() > 4 && d.name.compare(d.name.size() - 4, 4, ".dat") == 0)
    d.name.resize(d.name.size() - 4);

  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  // The data follow the last line that starts with "Data:" (the first is in the description).
  std::size_t data_line = lines.size();
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].rfind("Data:", 0) == 0) data_line = i;
  }
  std::vector<std::array<double, 4>> parameters;
  std::vector<std::vector<double>> rows;
  bool have_rss = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    const auto fail = [&](const std::string& what) -> void {
      throw InputError(path + ":" + std::to_string(i + 1) + ": " + what);
    };
    if (i > data_line) {
      if (line.find_first_not_of(" \t") == std::string::npos) continue;
      const std::vector<double> values = NumbersIn(line);
      if (values.size() < 2 || (!rows.empty() && values.size() != rows.front().size())) {
        fail("expected a data row 'y x...' with the same number of columns as the first");
      }
      rows.push_back(values);
      continue;
    }
    const std::size_t first = line.find_first_not_of(' ');
    if (first != std::string::npos && line[first] == 'b' && first + 1 < line.size() &&
        std::isdigit(static_cast<unsigned char>(line[first + 1])) &&
        line.find('=') != std::string::npos) {
      const std::vector<double> values = NumbersIn(line.substr(line.find('=') + 1));
      if (values.size() != 4) fail("expected 'bK = start1 start2 certified sd'");
      const int index = std::stoi(line.substr(first + 1));
      if (index != static_cast<int>(parameters.size()) + 1) fail("parameters out of order");
      parameters.push_back({values[0], values[1], values[2], values[3]});
    } else if (line.rfind("Residual Sum of Squares:", 0) == 0) {
      const std::vector<double> values = NumbersIn(line.substr(24));
      if (values.size() != 1) fail("expected the certified residual sum of squares");
      d.certified_rss = values[0];
      have_rss = true;
    }
  }
  if (parameters.empty()) throw InputError(path + ": no parameter lines 'bK = ...'");
  if (!have_rss) throw InputError(path + ": no 'Residual Sum of Squares' line");
  if (rows.empty()) throw InputError(path + ": no data after 'Data:'");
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
  const auto predictors = static_cast<Eigen::Index>(rows.front().size()) - 1;
  d.x.resize(n, predictors);
  d.y.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& row = rows[static_cast<std::size_t>(i)];
    d.y(i) = row[0];
    for (Eigen::Index k = 0; k < predictors; ++k) d.x(i, k) = row[static_cast<std::size_t>(k) + 1];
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
