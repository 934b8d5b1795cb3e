#pragma once
// Measures a shot while it runs, for any deck: the projectile is the parts moving at t = 0
// (or those named), the target everything else; the line of flight is the projectile's mean
// initial velocity and the impact face the target's first plane across it. Every step it
// follows the projectile's nose (the deepest point below the original impact face), tail and
// velocity, writes tracers.csv on its interval, and says when the shot is over (shot_judge);
// at the end it measures the crater, the scab and the fragments and gives result.json's
// "shot" object. Depths are along the line of flight; radii from it; masses are the model's
// (a quarter model's are a quarter of the plate's).
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "analysis/craters.hpp"
#include "analysis/fragments.hpp"
#include "analysis/shot_judge.hpp"
#include "io/archive.hpp"
#include "model/model.hpp"
#include "solver/explicit.hpp"

namespace crater::analysis {

struct ShotOptions {
  std::vector<long long> projectile_parts;  // deck part ids; empty: the parts moving at t = 0
  std::optional<std::array<double, 3>> direction;  // line of flight; none: the mean initial velocity
  std::optional<double> impact_face;  // x.direction of the impact face; none: the target's first plane
  double stop_fraction = 0.01, stop_window = 0.005;
  bool end_when_over = true;  // end the run when the shot is over
  double tracer_interval = 0;  // 0: *DATABASE_GLSTAT's interval, else ENDTIM / 1000
};

class ShotTracker {
 public:
  // Call after the solver is built and before a restart is read: the state is the deck's t = 0.
  // Throws std::runtime_error for a named part that does not exist or has no nodes.
  ShotTracker(const model::Model& m, const solver::ExplicitSolver& solver, const solver::State& s, const ShotOptions& o);
  ~ShotTracker();
  ShotTracker(const ShotTracker&) = delete;
  ShotTracker& operator=(const ShotTracker&) = delete;
  bool active() const { return active_; }  // false: nothing moves at t = 0 (no shot to measure)
  std::string why_inactive() const { return why_inactive_; }

  // After every step: the reason the shot is over, or empty.
  std::string on_step(const solver::State& s);
  // Opens tracers.csv in `dir` (resume: continue a restarted run's file).
  void open_tracers(const std::string& dir, bool resume);
  // At the end of the run: crater, scab, fragments.
  void finish(const solver::State& s);
  // result.json's "shot" object (without a leading comma).
  std::string json() const;
  void visit(io::Archive& a);

  double max_depth() const { return judge_ ? judge_->max_depth() : 0; }
  bool perforated() const;
  const CraterResult& craters() const { return craters_; }
  const FragmentResult& fragments() const { return fragments_; }

 private:
  ShotSample sample(const solver::State& s, std::array<double, 3>& nose, std::array<double, 3>& v) const;

  const model::Model& m_;
  const solver::ExplicitSolver& solver_;
  ShotOptions o_;
  bool active_ = false;
  std::string why_inactive_;
  std::vector<std::size_t> projectile_nodes_;
  std::vector<std::uint8_t> is_projectile_part_;  // by model part index
  std::vector<long long> projectile_ids_;
  std::array<double, 3> dir_{}, axis_point_{};
  double front_ = 0;  // x.dir of the impact face
  double thickness_ = 0, length_ = 0, radius_ = 0, impact_speed_ = 0, projectile_mass_ = 0;
  std::unique_ptr<ShotJudge> judge_;
  std::string over_;
  double next_tracer_ = 0, tracer_dt_ = 0;
  std::FILE* tracers_ = nullptr;
  CraterResult craters_;
  FragmentResult fragments_;
  double ejected_mass_ = 0, target_mass_ = 0;
  bool finished_ = false, plug_ = false;
};

}  // namespace crater::analysis
