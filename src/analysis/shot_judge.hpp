#pragma once
// When a shot is over, from its trajectory alone: the projectile has stopped (its speed along
// the line of flight below a fraction of the impact speed for a time window), is moving
// backwards (rebound), or has perforated and cleared the rear face by its own length; a stop or
// a rebound only once the nose has entered the target (below the impact face). Pure:
// fed one sample per step, so it is tested on synthetic trajectories (tests/unit/test_shot.cpp).
#include <string>

namespace crater::analysis {

struct ShotSample {
  double time = 0;
  double nose = 0;      // deepest projectile point along the flight direction, from the impact face
  double tail = 0;      // its rearmost point, from the impact face
  double velocity = 0;  // mass-weighted projectile velocity along the flight direction
};

struct ShotCriteria {
  double impact_speed = 0;      // along the flight direction, at t = 0
  double thickness = 0;         // impact face to rear face along the flight direction
  double length = 0;            // the projectile's extent along the flight direction at t = 0
  double stop_fraction = 0.01;  // "stopped": speed below this fraction of the impact speed...
  double stop_window = 0.005;   // ...for this long (deck time units: 5 us in ms decks)
};

class ShotJudge {
 public:
  explicit ShotJudge(const ShotCriteria& c) : c_(c) {}
  // Empty while the shot goes on; otherwise why it is over: "projectile stopped",
  // "projectile rebounded", "perforated".
  std::string feed(const ShotSample& s);

  double max_depth() const { return max_depth_; }
  bool perforated() const { return perforated_; }  // the tail has passed the rear face
  double residual_velocity() const { return last_velocity_; }
  const ShotCriteria& criteria() const { return c_; }

  // What a restart must carry: max depth, perforated, slow-since time, last velocity.
  void save(double out[4]) const;
  void restore(const double in[4]);

 private:
  ShotCriteria c_;
  double max_depth_ = 0;
  bool perforated_ = false;
  double slow_since_ = -1;  // start of the current spell below the stop speed; -1: none
  double last_velocity_ = 0;
};

}  // namespace crater::analysis
