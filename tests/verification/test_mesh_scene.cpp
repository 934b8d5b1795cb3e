// The generated scene runs: a quarter plate from `crater mesh plate` (SPH core tied to graded
// hexahedra, CSCM concrete) under a quarter rigid hex sphere from `crater mesh projectile`, both
// *INCLUDEd by their cache names from tests/decks/good/plate_sphere.k, so reading the deck
// makes them. 100 cycles at 1000 m/s: no warning, every tie slave bound, the books closed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/test_support.hpp"

namespace crater {
namespace {

TEST(MeshScene, GeneratedQuarterPlateAndRigidSphereRun100CyclesWithoutAWarning) {
  test::TempDir dir;
  // A copy, so that the meshes are made in the temporary folder and not in the source tree.
  const auto deck = dir.path() / "plate_sphere.k";
  std::filesystem::copy_file(test::source_path("tests/decks/good/plate_sphere.k"), deck);
  const auto out = dir.path() / "out";
  const auto r = test::run_crater("run " + deck.string() + " -o " + out.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out.find("warning"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("crater: generated"), std::string::npos) << r.out;  // both meshes made on first use
  const std::string log = test::file_text(out / "crater.log"), result = test::file_text(out / "result.json");
  EXPECT_EQ(log.find("warning"), std::string::npos) << log;
  EXPECT_NE(log.find("460 of 460 slave nodes tied to 120 master faces"), std::string::npos) << log;
  EXPECT_NE(result.find("\"termination\": \"end cycle\""), std::string::npos) << result;
  EXPECT_NE(result.find("\"cycles\": 100,"), std::string::npos) << result;
  // The energy ratio (glstat's definition) stays within 2 % over the first contact. The
  // renormalised form (FORM 1, the thesis's) does not conserve energy exactly: this scene
  // gains 1.2 % in 100 cycles with it, and about 0.3 % with FORM 0 (1.0017 at 0.006 ms, 1.0039
  // at 0.012 ms).
  const auto at = result.find("\"energy_ratio\": ");
  ASSERT_NE(at, std::string::npos);
  const double ratio = std::stod(result.substr(at + 16));
  EXPECT_NEAR(ratio, 1.0, 2e-2);
  // The contact holds the particles: 100 cycles (7.6 mm of travel) take the sphere from 1000 to
  // 653 m/s, a mean resisting pressure of 1.6 GPa on its section, as Forrestal's cavity
  // expansion gives (S f'c + N* rho v^2 with S = 82 f'c^-0.544 = 10.8 and N* = 0.5 for a
  // sphere: 0.45 + 1.15 (v / 1000 m/s)^2 GPa, 1.0 to 1.6 GPa over these speeds). While
  // slaves slipped through the sphere's thin skin elements it kept 99 % of its speed.
  std::istringstream rbd(test::file_text(out / "rbdout.csv"));
  std::string line, last;
  while (std::getline(rbd, line))
    if (!line.empty()) last = line;
  std::vector<std::string> col;
  std::istringstream cells(last);
  for (std::string c; std::getline(cells, c, ',');) col.push_back(c);
  ASSERT_GE(col.size(), 11u) << last;
  EXPECT_LT(std::stod(col[10]), -550.0) << last;  // vz: still moving down
  EXPECT_GT(std::stod(col[10]), -800.0) << last;  // and slowed by the particles it meets
  // Read again: the cached meshes are used, not made again.
  const auto again = test::run_crater("check " + deck.string());
  EXPECT_EQ(again.exit_code, 0) << again.out;
  EXPECT_EQ(again.out.find("crater: generated"), std::string::npos) << again.out;
}

}  // namespace
}  // namespace crater
