#include "core/kinematics/ackermann.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>

#include "core/kinematics/geometry.h"

namespace suspopt {

double AckermannPercent(double steer_a_deg, double steer_b_deg, double track_mm,
                        double wheelbase_mm) {
  const double a = std::abs(steer_a_deg) * kRadPerDeg, b = std::abs(steer_b_deg) * kRadPerDeg;
  const double inner = std::max(a, b), outer = std::min(a, b);
  if (!(steer_a_deg * steer_b_deg > 0.0) || inner < 0.01 * kRadPerDeg) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double ideal = std::atan(1.0 / (1.0 / std::tan(inner) + track_mm / wheelbase_mm));
  return 100.0 * (inner - outer) / (inner - ideal);
}

void AddAckermannColumn(const Mechanism& mechanism, const ChannelTable& all, ChannelTable& rows) {
  if (!mechanism.vehicle() || !mechanism.vehicle()->track || rows.rack.empty()) {
    throw std::logic_error("ackermann_pct needs vehicle.track and a steering rack");
  }
  const std::vector<double>& steer_all = all.column("steer_deg");
  const std::vector<double>& steer = rows.column("steer_deg");
  // steer at (travel, rack) in `all`, looked up by the inputs rounded to 1e-9 mm (the grids' values
  // are multiples of their steps, so a position and its mirror round alike): a grid of n rows
  // costs n log n, not n².
  const auto key = [](double travel, double rack) {
    return std::pair<long long, long long>(std::llround(travel * 1e9), std::llround(rack * 1e9));
  };
  std::map<std::pair<long long, long long>, double> steer_at;
  for (std::size_t j = 0; j < all.size(); ++j) {
    steer_at.emplace(key(all.travel[j], all.rack[j]), steer_all[j]);
  }
  const auto find = [&](double travel, double rack) -> std::optional<double> {
    const auto it = steer_at.find(key(travel, rack));
    if (it == steer_at.end()) return std::nullopt;
    return it->second;
  };
  std::vector<double> column;
  column.reserve(rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto straight = find(rows.travel[i], 0.0);
    const auto mirrored = find(rows.travel[i], -rows.rack[i]);
    column.push_back(straight && mirrored
                         ? AckermannPercent(steer[i] - *straight, -(*mirrored - *straight),
                                            *mechanism.vehicle()->track,
                                            mechanism.vehicle()->wheelbase)
                         : std::numeric_limits<double>::quiet_NaN());
  }
  rows.channels.push_back(Channel{
      "ackermann_pct", "%",
      "100 (δ_i − δ_o)/(δ_i − δ_o,ideal): δ_i, δ_o the inner and outer road-wheel angles of the "
      "symmetric axle from straight ahead at the row's travel (the other wheel at rack s steers "
      "−steer(−s)), cot δ_o,ideal = cot δ_i + track/wheelbase; nan near straight ahead",
      Channel::Kind::kFirstOrder});
  rows.columns.push_back(std::move(column));
}

}  // namespace suspopt
