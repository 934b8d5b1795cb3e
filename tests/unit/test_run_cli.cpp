// crater run as a user meets it: exit codes, the output folder, result.json.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/test_support.hpp"

namespace crater {
namespace {

TEST(RunCli, ExampleDeckWritesItsOutputs) {
  test::TempDir dir;
  auto r = test::run_crater("run '" + test::source_path("decks/examples/bar_wave.k") + "' -o '" + dir.path().string() +
                            "' --quiet --set ENDT=0.005");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  for (const char* f : {"glstat.csv", "nodout.csv", "result.json", "crater.log"})
    EXPECT_TRUE(std::filesystem::exists(dir.path() / f)) << f;
  const std::string json = test::file_text(dir.path() / "result.json");
  EXPECT_NE(json.find("\"termination\": \"end time\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"ENDT\": 0.005"), std::string::npos) << json;  // the parameters in force, after --set
  const std::string log = test::file_text(dir.path() / "crater.log");
  EXPECT_NE(log.find("wall time by phase"), std::string::npos) << log;
  // nodout: two history nodes per output time; the first row is t = 0 at rest.
  const std::string nodout = test::file_text(dir.path() / "nodout.csv");
  EXPECT_EQ(nodout.substr(0, nodout.find('\n')), "time,node,x,y,z,dx,dy,dz,vx,vy,vz,ax,ay,az");
}

TEST(RunCli, TheReadersDecksRun) {
  test::TempDir dir;
  auto r = test::run_crater("run '" + test::source_path("tests/decks/good/split/main.k") + "' -o '" + dir.path().string() +
                            "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string json = test::file_text(dir.path() / "result.json");
  const auto at = json.find("\"energy_ratio\": ");
  ASSERT_NE(at, std::string::npos);
  const double ratio = std::stod(json.substr(at + 16));
  EXPECT_NEAR(ratio, 1.0, 0.01) << json;  // two free cubes in motion: energy is conserved
}

TEST(RunCli, UsageAndDeckErrors) {
  EXPECT_EQ(test::run_crater("run").exit_code, 2);
  EXPECT_EQ(test::run_crater("run '" + test::source_path("decks/examples/bar_wave.k") + "' --threads 0").exit_code, 2);
  auto r = test::run_crater("run '" + test::source_path("tests/decks/bad/07_negative_density.k") + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("the deck was not run"), std::string::npos) << r.out;
}

// What only setting up finds (here an SPC on a rigid body's node) is a deck error, exit 1, with
// the same closing line as the reader's errors; not an internal error.
TEST(RunCli, ProblemsFoundInSetUpAreDeckErrors) {
  test::TempDir dir;
  std::string text = test::cube_deck("*BOUNDARY_SPC_NODE\n         1         0         1         1         1\n");
  text.replace(text.find("*MAT_ELASTIC"), std::string("*MAT_ELASTIC").size(), "*MAT_RIGID");
  const std::string deck = dir.write("rigid.k", text);
  const auto r = test::run_crater("run '" + deck + "' -o '" + (dir.path() / "out").string() + "'");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("rigid.k: error: node 1 of rigid part 1 has a *BOUNDARY_SPC or *NODE constraint"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("the deck was not run"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace crater
