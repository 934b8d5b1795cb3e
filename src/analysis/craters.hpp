#pragma once
// The front crater and the rear scab, from the target material that is gone: eroded or
// deactivated, fully damaged (damage >= 0.99), or no longer part of the plate (a fragment or
// ejecta). Each point is taken where it was at t = 0: its depth s0 below the impact face along
// the flight direction and its distance r0 from the line of flight. Material in the front half
// of the thickness makes the crater, in the rear half the scab; a radius is the largest r0 of
// what is gone there, a depth the deepest (crater, from the face) or highest (scab, from the
// rear face) point gone outside the projectile's own channel (r0 > its radius), so that the
// tunnel a projectile bores is not counted as a crater.
#include <vector>

namespace crater::analysis {

struct TargetPoint {
  double s0 = 0, r0 = 0, mass = 0;
  bool gone = false;
};

struct CraterResult {
  double crater_radius = 0, crater_depth = 0;
  double scab_radius = 0, scab_depth = 0;
  double gone_mass = 0;
};

CraterResult measure_craters(const std::vector<TargetPoint>& points, double thickness, double projectile_radius);

}  // namespace crater::analysis
