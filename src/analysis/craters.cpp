#include "analysis/craters.hpp"

#include <algorithm>

namespace crater::analysis {

CraterResult measure_craters(const std::vector<TargetPoint>& points, double thickness, double projectile_radius) {
  CraterResult c;
  for (const auto& p : points) {
    if (!p.gone) continue;
    c.gone_mass += p.mass;
    const bool outside_channel = p.r0 > projectile_radius;
    if (p.s0 <= thickness / 2) {
      c.crater_radius = std::max(c.crater_radius, p.r0);
      if (outside_channel) c.crater_depth = std::max(c.crater_depth, p.s0);
    } else {
      c.scab_radius = std::max(c.scab_radius, p.r0);
      if (outside_channel) c.scab_depth = std::max(c.scab_depth, thickness - p.s0);
    }
  }
  return c;
}

}  // namespace crater::analysis
