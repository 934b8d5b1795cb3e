// crater sweep's pieces: the value grid, a run's row from result.json, the bracket's next
// points, and the Lambert-Jonas fit recovering the curve it was made from.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "analysis/sweep.hpp"
#include "support/test_support.hpp"

namespace crater::analysis {
namespace {

TEST(Sweep, ParamGrid) {
  const auto p = parse_sweep_param("VEL=800:1600:100");
  EXPECT_EQ(p.name, "VEL");
  const auto v = p.values();
  ASSERT_EQ(v.size(), 9u);
  EXPECT_EQ(v.front(), 800);
  EXPECT_EQ(v.back(), 1600);
  EXPECT_EQ(parse_sweep_param("VEL=0.1:0.3:0.1").values().size(), 3u);  // round-off keeps the end
  EXPECT_EQ(parse_sweep_param("VEL=1000").values(), std::vector<double>{1000});
  for (const char* bad : {"VEL", "=1:2:1", "VEL=1:x:1", "VEL=2:1:1", "VEL=1:2:0", "VEL=1:2", "VEL=0:1e9:1"})
    EXPECT_THROW(parse_sweep_param(bad), std::invalid_argument) << bad;
  EXPECT_EQ(run_folder_name("VEL", 1250), "VEL_1250");
}

TEST(Sweep, BisectionPointsSplitTheBracketOnTheResolutionsGrid) {
  EXPECT_EQ(bisection_points(800, 1600, 10, 1), std::vector<double>{1200});
  EXPECT_EQ(bisection_points(800, 1600, 10, 3), (std::vector<double>{1000, 1200, 1400}));
  EXPECT_EQ(bisection_points(1200, 1225, 10, 1), std::vector<double>{1210});  // 1212.5 on the 10 grid
  EXPECT_TRUE(bisection_points(1200, 1210, 10, 2).empty());                    // narrow enough
}

TEST(Sweep, LambertJonasRecoversItsOwnCurve) {
  const LambertJonas truth{0.9, 2.5, 1000, 0};
  std::vector<double> v, vr;
  for (double x : {1050.0, 1100.0, 1200.0, 1400.0, 1600.0}) v.push_back(x), vr.push_back(truth(x));
  const auto fit = fit_lambert_jonas(v, vr, 950);
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->v_bl, 1000, 2);
  EXPECT_NEAR(fit->p, 2.5, 0.05);
  EXPECT_NEAR(fit->a, 0.9, 0.01);
  EXPECT_LT(fit->rms, 1.0);
  EXPECT_FALSE(fit_lambert_jonas({1100}, {300}, 1000));
}

TEST(Sweep, ARunsRowComesFromItsResultJson) {
  test::TempDir dir;
  dir.write("result.json",
            "{\n  \"deck\": \"d.k\",\n  \"termination\": \"perforated\",\n  \"normal\": true,\n  \"wall_time_s\": 1.5,\n"
            "  \"peak_memory_mb\": 60.0,\n  \"energy_ratio\": 1.001,\n  \"shot\": {\n    \"measured\": true,\n"
            "    \"max_depth\": 52.5,\n    \"perforated\": true,\n    \"residual_velocity\": 310.5,\n"
            "    \"crater_radius\": 40,\n    \"crater_depth\": 12,\n    \"scab_radius\": 80,\n    \"scab_depth\": 20,\n"
            "    \"ejected_mass\": 0.01,\n    \"fragments\": {\"count\": 7, \"mass\": 0.001}\n  }\n}\n");
  const auto r = read_run(dir.path().string(), 1300);
  EXPECT_TRUE(r.finished);
  EXPECT_EQ(r.termination, "perforated");
  EXPECT_DOUBLE_EQ(r.depth, 52.5);
  EXPECT_TRUE(r.perforated);
  EXPECT_DOUBLE_EQ(r.residual_velocity, 310.5);
  EXPECT_DOUBLE_EQ(r.scab_radius, 80);
  EXPECT_EQ(r.fragments, 7);
  EXPECT_DOUBLE_EQ(r.energy_ratio, 1.001);
  // A run stopped on request is not finished: the sweep continues it.
  dir.write("result.json", "{\n  \"termination\": \"stopped\",\n  \"normal\": true\n}\n");
  EXPECT_FALSE(read_run(dir.path().string(), 1300).finished);
  EXPECT_FALSE(read_run((dir.path() / "nothing").string(), 1300).finished);
}

}  // namespace
}  // namespace crater::analysis
