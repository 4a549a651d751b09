#include "core/io/axle_sweep_table.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <utility>
#include <vector>

#include "core/common/error.h"
#include "core/common/input_limits.h"
#include "core/io/csv_table.h"

namespace suspopt {
namespace {

constexpr std::array<const char*, 3> kColumns{"travel_mm_left", "travel_mm_right", "rack_mm"};

}  // namespace

AxlePath ReadAxleSweepTable(const std::string& path, bool steers) {
  return AxleSweepOf(ReadCsvTable(path), steers);
}

std::optional<std::size_t> FirstRackRow(const CsvTable& table) {
  const std::vector<double>* rack = table.Find(kColumns[2]);
  if (rack == nullptr) return std::nullopt;
  const auto at = std::find_if(rack->begin(), rack->end(), [](double v) { return v != 0.0; });
  if (at == rack->end()) return std::nullopt;
  return static_cast<std::size_t>(at - rack->begin());
}

std::string NoRackMessage(const CsvTable& table, std::size_t row) {
  return table.path + ":" + std::to_string(table.lines[row]) + ": " + kColumns[2] +
         ": the axle has no rack";
}

AxlePath AxleSweepOf(const CsvTable& table, bool steers) {
  const std::string& path = table.path;
  if (table.rows() > limits::kMaxSweepPositions) {
    throw InputError(path + ": sweep: " + std::to_string(table.rows()) + " rows, more than the " +
                         std::to_string(limits::kMaxSweepPositions) + " positions a sweep may have",
                     "sweep");
  }
  if (!steers) {
    if (const std::optional<std::size_t> row = FirstRackRow(table)) {
      throw InputError(NoRackMessage(table, *row), kColumns[2]);
    }
  }
  std::array<const std::vector<double>*, 3> columns{};
  bool any = false;
  for (std::size_t k = 0; k < kColumns.size(); ++k) {
    columns[k] = table.Find(kColumns[k]);
    any = any || columns[k] != nullptr;
  }
  if (!any) {
    throw InputError(path + ": sweep: none of the columns travel_mm_left, travel_mm_right, rack_mm",
                     "sweep");
  }
  std::vector<AxleInput> positions(table.rows());
  for (std::size_t row = 0; row < table.rows(); ++row) {
    std::array<double, 3> values{};
    for (std::size_t k = 0; k < kColumns.size(); ++k) {
      if (columns[k] == nullptr) continue;
      const double v = (*columns[k])[row];
      if (!std::isfinite(v) || std::abs(v) > limits::kMaxCoordinateMm) {
        std::ostringstream text;
        text << path << ":" << table.lines[row] << ": " << kColumns[k] << ": " << v
             << " is not a finite input within ±" << limits::kMaxCoordinateMm << " mm";
        throw InputError(text.str(), kColumns[k]);
      }
      values[k] = v;
    }
    positions[row] = AxleInput{values[0], values[1], values[2]};
  }
  try {
    return AxlePath::Of("table", std::move(positions));
  } catch (const InputError& e) {
    throw InputError(path + ": sweep: " + e.what(), e.key());
  }
}

std::string AxleSweepTableText(const std::vector<AxleInput>& positions) {
  std::ostringstream out;
  out.precision(17);
  out << kColumns[0] << ',' << kColumns[1] << ',' << kColumns[2] << '\n';
  for (const AxleInput& p : positions) {
    out << p.travel_left_mm << ',' << p.travel_right_mm << ',' << p.rack_mm << '\n';
  }
  return out.str();
}

}  // namespace suspopt
