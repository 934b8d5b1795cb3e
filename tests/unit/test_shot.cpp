// Measuring a shot: when it is over (synthetic trajectories: a stop, a rebound, a perforation,
// a slow-down that picks up again), fragments in a hand-made particle cloud, and the crater and
// scab of a hand-made set of removed points.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/craters.hpp"
#include "analysis/fragments.hpp"
#include "analysis/shot_judge.hpp"

namespace crater::analysis {
namespace {

ShotCriteria criteria() {
  ShotCriteria c;
  c.impact_speed = 1000, c.thickness = 50, c.length = 8, c.stop_fraction = 0.01, c.stop_window = 0.005;
  return c;
}

// A projectile decelerating uniformly from 1000 to rest at t = 0.05 ms (depth 25 mm), then at rest.
TEST(ShotJudge, AStopIsCalledAfterTheWindowBelowOnePercent) {
  ShotJudge j(criteria());
  std::string over;
  double t = 0, t_over = -1;
  for (; t < 0.1 && over.empty(); t += 1e-4) {
    const double tc = std::min(t, 0.05);
    const double v = 1000 * (1 - tc / 0.05), depth = 1000 * tc - 1000 * tc * tc / 0.1;
    over = j.feed({t, depth, depth - 8, v});
    if (!over.empty()) t_over = t;
  }
  EXPECT_EQ(over, "projectile stopped");
  // Below 10 m/s from t = 0.0495 (v = 1000 (1 - t/0.05) < 10); the window closes 5 us later.
  EXPECT_NEAR(t_over, 0.0495 + 0.005, 2e-4);
  EXPECT_NEAR(j.max_depth(), 25.0, 1e-9);
  EXPECT_FALSE(j.perforated());
}

TEST(ShotJudge, ASlowSpellThatEndsDoesNotStop) {
  ShotJudge j(criteria());
  EXPECT_EQ(j.feed({0.000, 1, -7, 5}), "");
  EXPECT_EQ(j.feed({0.004, 1, -7, 5}), "");
  EXPECT_EQ(j.feed({0.0045, 1, -7, 500}), "");  // speeds up again (a plug gave way): the spell restarts
  EXPECT_EQ(j.feed({0.0060, 1, -7, 5}), "");
  EXPECT_EQ(j.feed({0.0105, 1, -7, 5}), "");
  EXPECT_EQ(j.feed({0.0111, 1, -7, 5}), "projectile stopped");
}

TEST(ShotJudge, MovingBackwardsIsARebound) {
  ShotJudge j(criteria());
  EXPECT_EQ(j.feed({0, 3, -5, 200}), "");
  EXPECT_EQ(j.feed({0.001, 3.1, -4.9, -0.5}), "projectile rebounded");
  EXPECT_NEAR(j.residual_velocity(), -0.5, 0);
}

TEST(ShotJudge, PerforationIsFlaggedAtTheRearFaceAndEndsOneLengthBeyond) {
  ShotJudge j(criteria());
  std::string over;
  bool flagged_before_end = false;
  for (double t = 0; over.empty() && t < 1; t += 1e-4) {
    const double nose = 900 * t;  // 900 m/s through
    over = j.feed({t, nose, nose - 8, 900});
    if (over.empty() && j.perforated()) flagged_before_end = true;
  }
  EXPECT_EQ(over, "perforated");
  EXPECT_TRUE(flagged_before_end);
  EXPECT_TRUE(j.perforated());
  EXPECT_NEAR(j.max_depth(), 50 + 8 + 8, 0.1);  // the tail 8 mm past the rear face: nose 66 mm
  EXPECT_EQ(j.residual_velocity(), 900);
}

TEST(ShotJudge, NothingEndsBeforeTheNoseEntersTheTarget) {
  ShotJudge j(criteria());
  EXPECT_EQ(j.feed({0, -0.5, -8.5, 10}), "");
  EXPECT_EQ(j.feed({0.01, -0.4, -8.4, -3}), "");  // bounced off from a distance: on to the end time
  EXPECT_EQ(j.feed({0.02, 0.1, -7.9, -3}), "projectile rebounded");
}

TEST(ShotJudge, SaveAndRestoreCarryTheSpell) {
  ShotJudge a(criteria()), b(criteria());
  a.feed({0, 2, -6, 5});
  double v[4];
  a.save(v);
  b.restore(v);
  EXPECT_EQ(b.feed({0.006, 2, -6, 5}), "projectile stopped");
  EXPECT_EQ(b.max_depth(), 2);
}

// Two clouds: a 4 x 4 x 4 block of 1 mm particles (anchored at one corner) and, 3 mm away, a
// 2 x 2 x 1 flake; plus one stray particle far off.
TEST(Fragments, GroupsSeparatedByMoreThanTheLinkAreFragments) {
  std::vector<std::array<double, 3>> x;
  std::vector<double> m, v;
  std::vector<std::uint8_t> anchor;
  auto add = [&](double a, double b, double c, bool anchored) {
    x.push_back({a, b, c}), m.push_back(2.0), v.push_back(1.0), anchor.push_back(anchored ? 1 : 0);
  };
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) add(i, j, k, i == 0 && j == 0 && k == 0);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) add(6 + i, j, 0, false);
  add(20, 20, 20, false);
  const auto r = find_fragments(x, m, v, anchor, 1.5);
  EXPECT_EQ(r.plate_particles, 64u);
  EXPECT_DOUBLE_EQ(r.plate_mass, 128.0);
  ASSERT_EQ(r.fragments.size(), 2u);
  EXPECT_EQ(r.fragments[0].particles, 4u);  // heaviest first
  EXPECT_DOUBLE_EQ(r.fragments[0].mass, 8.0);
  EXPECT_DOUBLE_EQ(r.fragments[0].extent, 1.0);
  EXPECT_NEAR(r.fragments[0].equivalent_diameter, std::cbrt(6 * 4 / std::acos(-1.0)), 1e-12);
  EXPECT_NEAR(r.fragments[0].centre[0], 6.5, 1e-12);
  EXPECT_EQ(r.fragments[1].particles, 1u);
  // Diagonal neighbours (1.41 mm) stay linked at 1.5 mm; at a link of 0.9 mm every particle is alone.
  EXPECT_EQ(find_fragments(x, m, v, anchor, 0.9).fragments.size(), 64u + 4u + 1u - 1u);
  // Without an anchor the heaviest group is the plate.
  const auto free = find_fragments(x, m, v, {}, 1.5);
  EXPECT_EQ(free.plate_particles, 64u);
  EXPECT_EQ(free.fragments.size(), 2u);
}

// A plate 10 mm thick (impact face z = 0, flight along -z): a 3 g plug 2 mm behind the rear
// face perforates for a 4 g projectile; a 1 g flake there, or the 3 g plug still inside, does not.
TEST(Fragments, APlugBeyondTheRearFacePerforates) {
  FragmentResult r;
  Fragment plug;
  plug.mass = 3, plug.centre = {0, 0, -12};
  r.fragments = {plug};
  const std::array<double, 3> down{0, 0, -1};
  EXPECT_TRUE(plug_through(r, down, 0, 10, 4));
  EXPECT_FALSE(plug_through(r, down, 0, 10, 8));  // less than half the projectile's mass
  r.fragments[0].centre = {0, 0, -9};
  EXPECT_FALSE(plug_through(r, down, 0, 10, 4));
}

TEST(Craters, RadiiAndDepthsOfWhatIsGone) {
  std::vector<TargetPoint> p = {
      {1, 2, 1, true},    // front, inside the 4 mm channel: radius only
      {3, 9, 1, true},    // front crater edge
      {10, 6, 1, true},   // front, deepest outside the channel
      {20, 30, 1, false}, // intact
      {45, 12, 1, true},  // rear scab
      {49, 15, 1, true},  // rear, widest
      {30, 3, 1, true},   // rear half, in the channel: radius only
  };
  const auto c = measure_craters(p, 50, 4);
  EXPECT_EQ(c.crater_radius, 9);
  EXPECT_EQ(c.crater_depth, 10);
  EXPECT_EQ(c.scab_radius, 15);
  EXPECT_EQ(c.scab_depth, 5);  // 50 - 45
  EXPECT_EQ(c.gone_mass, 6);
}

}  // namespace
}  // namespace crater::analysis
