// The thesis's reference decks (decks/thesis/: the four, the RCC's quarter model of the
// convergence study and the side studies' decks under studies/) are read and run 50 cycles at
// their coarsest spacing (2 mm, the deck's default), each from a copy in a temporary folder so
// that its meshes are made there on first use from the deck's own *PARAMETERs. And the demo
// (`scripts/crater` with no arguments: the 8 mm sphere at 1000 m/s on a small plate) runs to
// its end.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "support/test_support.hpp"

namespace crater {
namespace {

double json_number(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\": ");
  if (at == std::string::npos) return std::nan("");
  return std::stod(json.substr(at + key.size() + 4));
}

class ThesisDeck : public ::testing::TestWithParam<const char*> {};

TEST_P(ThesisDeck, ChecksAndRuns50CyclesAtTheCoarsestSpacing) {
  test::TempDir dir;
  const std::string name = std::string(GetParam()) + ".k";
  const auto deck = dir.path() / std::filesystem::path(name).filename();
  std::filesystem::copy_file(test::source_path("decks/thesis/" + name), deck);
  const auto check = test::run_crater("check " + deck.string());
  ASSERT_EQ(check.exit_code, 0) << check.out;
  EXPECT_NE(check.out.find("crater: generated"), std::string::npos) << check.out;  // the meshes, from the parameters
  EXPECT_EQ(check.out.find("warning"), std::string::npos) << check.out;
  const auto out = dir.path() / "out";
  const auto r = test::run_crater("run " + deck.string() + " --set ENDCYC=50 -o " + out.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_EQ(r.out.find("crater: generated"), std::string::npos) << r.out;  // made once, then read
  const std::string result = test::file_text(out / "result.json"), log = test::file_text(out / "crater.log");
  EXPECT_EQ(log.find("warning"), std::string::npos) << log;
  EXPECT_NE(result.find("\"termination\": \"end cycle\""), std::string::npos) << result;
  EXPECT_NEAR(json_number(result, "energy_ratio"), 1.0, 1e-3) << result;
  EXPECT_NE(log.find("slave nodes tied to"), std::string::npos) << log;
}

INSTANTIATE_TEST_SUITE_P(Decks, ThesisDeck,
                         ::testing::Values("sphere6_quarter", "sphere8_quarter", "rcc8_full", "rcc8_quarter",
                                           "fsp_quarter", "studies/sphere8_cscm_explicit"));

// The demo's run: the 2.09 g sphere at 1000 m/s stops in the 50 mm plate. The empirical
// formulas give 26 (NDRC), 28 (Li-Chen) and 32 mm (Forrestal) there; the experiment's deepest
// stop was 32.5 mm (at higher speed). The band below is wide because the demo's plate is small
// and its particles coarse: it catches a contact that lets the sphere through (it then
// perforates) or one that stops it at the face.
TEST(ThesisDemo, SphereAt1000StopsInsideThePlate) {
  test::TempDir dir;
  const auto deck = dir.path() / "sphere8_quarter.k";
  std::filesystem::copy_file(test::source_path("decks/thesis/sphere8_quarter.k"), deck);
  const auto out = dir.path() / "out";
  const auto r = test::run_crater("run " + deck.string() +
                                  " --set SIZE=160x160x50 --set CORE=56 --set SPACING=2 --set LCTM=0 --threads 2 -o " +
                                  out.string() + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string result = test::file_text(out / "result.json");
  EXPECT_NE(result.find("\"perforated\": false"), std::string::npos) << result;
  const double depth = json_number(result, "max_depth");
  EXPECT_GT(depth, 10.0) << result;
  EXPECT_LT(depth, 40.0) << result;
  EXPECT_NEAR(json_number(result, "energy_ratio"), 1.0, 2e-2) << result;
}

}  // namespace
}  // namespace crater
