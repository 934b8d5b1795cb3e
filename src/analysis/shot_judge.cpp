#include "analysis/shot_judge.hpp"

#include <algorithm>
#include <cmath>

namespace crater::analysis {

std::string ShotJudge::feed(const ShotSample& s) {
  max_depth_ = std::max(max_depth_, s.nose);
  last_velocity_ = s.velocity;
  if (s.tail > c_.thickness) perforated_ = true;
  if (s.tail > c_.thickness + c_.length) return "perforated";
  // Stops and rebounds count once the nose has entered the target: a body that has not reached
  // the face (or bounces off it from a distance, as particles in contact can) runs to the end.
  if (max_depth_ <= 0) return {};
  if (s.velocity < 0) return "projectile rebounded";
  if (s.velocity < c_.stop_fraction * c_.impact_speed) {
    if (slow_since_ < 0) slow_since_ = s.time;
    if (s.time - slow_since_ >= c_.stop_window) return "projectile stopped";
  } else {
    slow_since_ = -1;
  }
  return {};
}

void ShotJudge::save(double out[4]) const {
  out[0] = max_depth_, out[1] = perforated_ ? 1 : 0, out[2] = slow_since_, out[3] = last_velocity_;
}

void ShotJudge::restore(const double in[4]) {
  max_depth_ = in[0], perforated_ = in[1] != 0, slow_since_ = in[2], last_velocity_ = in[3];
}

}  // namespace crater::analysis
