#include "sweep/place_band_cap_nodes.h"

#include <algorithm>
#include <cmath>

namespace symhex::detail {

std::vector<Vec2> place_band_cap_nodes(const std::vector<Vec2>& line, bool fine_at_start,
                                       const std::vector<double>& fractions) {
  std::vector<double> acc{0.0};
  for (std::size_t i = 1; i < line.size(); ++i) acc.push_back(acc.back() + norm(line[i] - line[i - 1]));
  const double total = acc.back();
  std::vector<Vec2> out;
  if (line.size() < 2 || !(total > 0) || fractions.size() < 3) return out;
  for (std::size_t k = 1; k + 1 < fractions.size(); ++k) {
    const double f = fine_at_start ? fractions[k] : 1.0 - fractions[fractions.size() - 1 - k];
    const double s = std::clamp(f, 0.0, 1.0) * total;
    std::size_t i = std::upper_bound(acc.begin(), acc.end(), s) - acc.begin();
    i = std::clamp<std::size_t>(i, 1, line.size() - 1);
    const double len = acc[i] - acc[i - 1];
    const double t = len > 0 ? (s - acc[i - 1]) / len : 0.0;
    out.push_back(line[i - 1] + (line[i] - line[i - 1]) * t);
  }
  return out;
}

}  // namespace symhex::detail
