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
  // The energy ratio (glstat's definition) stays within 0.5 % over the first contact.
  const auto at = result.find("\"energy_ratio\": ");
  ASSERT_NE(at, std::string::npos);
  const double ratio = std::stod(result.substr(at + 16));
  EXPECT_NEAR(ratio, 1.0, 5e-3);
  // Read again: the cached meshes are used, not made again.
  const auto again = test::run_crater("check " + deck.string());
  EXPECT_EQ(again.exit_code, 0) << again.out;
  EXPECT_EQ(again.out.find("crater: generated"), std::string::npos) << again.out;
}

}  // namespace
}  // namespace crater
