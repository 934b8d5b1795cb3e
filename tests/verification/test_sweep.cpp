// crater sweep on a tiny deck (tests/decks/good/sweep_block.k: a rigid 4 mm sphere into a soft
// SPH block): a grid, a bisection of the ballistic limit, and a resume that runs only what is
// missing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/test_support.hpp"

namespace crater {
namespace {

namespace fs = std::filesystem;

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

fs::path copy_deck(const test::TempDir& dir) {
  const auto deck = dir.path() / "sweep_block.k";
  fs::copy_file(test::source_path("tests/decks/good/sweep_block.k"), deck);
  return deck;
}

TEST(SweepRuns, AGridCollectsItsRunsAndResumesOnlyWhatIsMissing) {
  test::TempDir dir;
  const auto deck = copy_deck(dir);
  const auto out = dir.path() / "grid";
  const std::string cmd = "sweep " + deck.string() + " --param VEL=50:110:30 --jobs 2 -o " + out.string();
  // The 80 m/s run is stopped as it starts (its folder holds crater.stop): it leaves a restart.
  fs::create_directories(out / "VEL_80");
  std::ofstream(out / "VEL_80" / "crater.stop") << "";
  auto r = test::run_crater(cmd);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(test::file_text(out / "sweep.csv").find("\n80,nan,nan,0,nan,nan,nan,nan,nan,0,nan,nan,nan,stopped,"), std::string::npos)
      << test::file_text(out / "sweep.csv");
  EXPECT_TRUE(fs::exists(out / "VEL_80" / "restart.h5"));
  // Again: the stopped run continues from its restart; the others are kept.
  r = test::run_crater(cmd);
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(count(r.out, "continuing VEL = 80"), 1u) << r.out;
  EXPECT_EQ(count(r.out, "running VEL"), 0u) << r.out;
  const std::string csv = test::file_text(out / "sweep.csv");
  EXPECT_NE(csv.find("value,depth,residual_velocity,perforated,crater_radius,crater_depth,scab_radius,scab_depth,"
                     "ejected_mass,fragments,energy_ratio,wall_time_s,peak_memory_mb,termination,run"),
            std::string::npos)
      << csv;
  EXPECT_NE(csv.find("\n50,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n80,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",1,"), std::string::npos) << csv;  // a perforation
  EXPECT_NE(csv.find(",perforated,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",end time,"), std::string::npos) << csv;  // 50 m/s: still in the block
  // Again: nothing to run. Then with one run's result gone: only that one runs again.
  r = test::run_crater(cmd);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(count(r.out, "running VEL"), 0u) << r.out;
  fs::remove(out / "VEL_80" / "result.json");
  r = test::run_crater(cmd);
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(count(r.out, "running VEL = 80"), 1u) << r.out;
  EXPECT_EQ(count(r.out, "running VEL"), 1u) << r.out;
  EXPECT_EQ(test::file_text(out / "sweep.csv").find(",nan,"), std::string::npos);
}

TEST(SweepRuns, BisectionBracketsTheBallisticLimit) {
  test::TempDir dir;
  const auto deck = copy_deck(dir);
  const auto out = dir.path() / "limit";
  const auto r = test::run_crater("sweep " + deck.string() + " --param VEL --ballistic-limit 50:110 --resolution 20 --jobs 2 -o " +
                                  out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  // 50 stops and 110 perforates; thirds of [50, 110] on the 20 m/s grid are 80 and 100 (80 has
  // its tail through the rear face at the end time: perforated); then 60 in [50, 80] stops.
  // The deck's limit lies between 65 and 80 m/s (tests/decks/good/sweep_block.k).
  EXPECT_NE(r.out.find("ballistic limit between 60 (stopped) and 80 (perforated)"), std::string::npos) << r.out;
  EXPECT_EQ(count(r.out, "running VEL"), 5u) << r.out;
  EXPECT_NE(test::file_text(out / "sweep.csv").find("# ballistic limit between 60 (stopped) and 80 (perforated)"), std::string::npos);
  EXPECT_NE(r.out.find("Lambert-Jonas fit"), std::string::npos) << r.out;
}

// One shot measured by crater run: the sphere (part 3, the only part moving at t = 0) goes
// through the 3 mm block at 110 m/s: result.json's shot and tracers.csv agree, the run ended
// itself once the tail cleared the rear face by the sphere's length.
TEST(SweepRuns, ATinyRunIsMeasured) {
  test::TempDir dir;
  const auto deck = copy_deck(dir);
  const auto out = dir.path() / "one";
  const auto r = test::run_crater("run " + deck.string() + " --quiet --set VEL=110 -o " + out.string());
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string res = test::file_text(out / "result.json");
  EXPECT_NE(res.find("\"termination\": \"perforated\""), std::string::npos) << res;
  EXPECT_NE(res.find("\"projectile_parts\": [3]"), std::string::npos) << res;
  EXPECT_NE(res.find("\"direction\": [0, 0, -1]"), std::string::npos) << res;
  EXPECT_NE(res.find("\"impact_speed\": 110,"), std::string::npos) << res;
  EXPECT_NE(res.find("\"target_thickness\": 2,"), std::string::npos) << res;  // particle centres -2.5 .. -0.5
  EXPECT_NE(res.find("\"projectile_length\": 4,"), std::string::npos) << res;
  EXPECT_NE(res.find("\"perforated\": true"), std::string::npos) << res;
  // tracers.csv: depth grows, the last row is where the shot ended: tail 2 + 4 mm below the face.
  std::ifstream in(out / "tracers.csv");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time,nose_x,nose_y,nose_z,depth,tail,velocity,vx,vy,vz");
  double last_depth = -1, depth = 0, tail = 0, v = 0;
  std::size_t rows = 0;
  while (std::getline(in, line)) {
    double c[10];
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &c[0], &c[1], &c[2], &c[3], &c[4], &c[5], &c[6],
                          &c[7], &c[8], &c[9]),
              10)
        << line;
    depth = c[4], tail = c[5], v = c[6];
    EXPECT_GE(depth, last_depth - 1e-12) << line;
    last_depth = depth;
    ++rows;
  }
  EXPECT_GT(rows, 10u);
  EXPECT_GT(tail, 2.0 + 4.0);
  EXPECT_GT(v, 0);
  EXPECT_LT(v, 110);
  // The line of flight and the impact face given: any length of direction, the face at
  // x.d = 1.5 (z = -1.5) leaves 1 mm to the rear face.
  const auto given = dir.path() / "given";
  const auto g = test::run_crater("run " + deck.string() + " --quiet --set VEL=110 --direction 0,0,-2 --impact-face 1.5 -o " +
                                  given.string());
  ASSERT_EQ(g.exit_code, 0) << g.out;
  const std::string gres = test::file_text(given / "result.json");
  EXPECT_NE(gres.find("\"direction\": [0, 0, -1]"), std::string::npos) << gres;
  EXPECT_NE(gres.find("\"target_thickness\": 1,"), std::string::npos) << gres;
  EXPECT_EQ(test::run_crater("run " + deck.string() + " --direction 0,0").exit_code, 2);
  EXPECT_EQ(test::run_crater("run " + deck.string() + " --impact-face top").exit_code, 2);
  EXPECT_EQ(test::run_crater("run " + deck.string() + " --projectile 9 -o " + (dir.path() / "p9").string()).exit_code, 2);
}

TEST(SweepRuns, BadCommandLinesAndDecks) {
  test::TempDir dir;
  const auto deck = copy_deck(dir);
  EXPECT_EQ(test::run_crater("sweep " + deck.string()).exit_code, 2);
  EXPECT_EQ(test::run_crater("sweep " + deck.string() + " --param VEL=2:1:1").exit_code, 2);
  EXPECT_EQ(test::run_crater("sweep " + deck.string() + " --param VEL --ballistic-limit 50:110").exit_code, 2);
  const auto r = test::run_crater("sweep " + deck.string() + " --param SPEED=1:2:1 -o " + (dir.path() / "x").string());
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("SPEED"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace crater
