// `crater compare` (src/analysis/compare.hpp, experiment_table.hpp): experiment tables good and
// bad (each bad one named by file, line and column), a synthetic sweep against the Sedlak 2012
// summary row of sphere8 and against a per-shot table, the numbers against hand values, and the
// command's exit codes and files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "analysis/compare.hpp"
#include "analysis/experiment_table.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

namespace an = analysis;
namespace fs = std::filesystem;

// A sweep as `crater sweep` writes it, with an extra column and a run that failed. Stops at
// 800-1200 m/s with depth = 5 + 0.01 v + 1e-5 v^2 (19.4, 22.1, 25.0, 28.1, 31.4 mm), perforations
// from 1300 m/s.
const char* const kSweep =
    "# crater sweep of deck.k over VEL\n"
    "# 9 runs\n"
    "value,depth,residual_velocity,perforated,crater_radius,crater_depth,scab_radius,scab_depth,ejected_mass,"
    "fragments,energy_ratio,wall_time_s,peak_memory_mb,termination,run,extra\n"
    "1000,25.0,0,0,20,5,0,0,0.01,3,1.01,10,200,normal,runs/v1000,x\n"
    "800,19.4,0,0,15,4,0,0,0.01,2,1.00,10,200,normal,runs/v800,x\n"
    "900,22.1,0,0,18,4,0,0,0.01,2,1.00,10,200,normal,runs/v900,x\n"
    "1100,28.1,0,0,20,5,0,0,0.01,3,1.01,10,200,normal,runs/v1100,x\n"
    "1200,31.4,0,0,21,5,10,3,0.02,4,1.01,10,200,normal,runs/v1200,x\n"
    "1300,50,210,1,22,5,30,8,0.05,9,1.02,10,200,normal,runs/v1300,x\n"
    "1400,50,380,1,23,5,31,9,0.05,9,1.02,10,200,normal,runs/v1400,x\n"
    "1500,,,,,,,,,,,,,error: negative volume,runs/v1500,x\n"
    "1600,50,600,1,24,5,32,9,0.05,9,1.02,10,200,normal,runs/v1600,x\n";

const char* const kShots =
    "# per-shot table\n"
    "velocity,depth,perforated,projectile\n"
    "850,21.0,0,sphere8\n"
    "1150,33.0,0,sphere8\n"
    "1250,34.0,0,sphere8\n"
    "1350,,1,sphere8\n"
    "1450,,1,sphere8\n"
    "900,10,0,sphere6\n";

// A copy of ../shared/data/sedlak2012_fragment_impacts.csv.
std::string sedlak() { return test::source_path("tests/data/sedlak2012_fragment_impacts.csv"); }

// The experiment error's message, or "" if the table reads.
std::string table_error(const std::string& text) {
  test::TempDir dir;
  const auto path = dir.write("exp.csv", text);
  try {
    an::read_experiment_table(path);
  } catch (const an::TableError& e) {
    std::string m = e.what();
    const auto at = m.find(path);
    return at == std::string::npos ? m : "exp.csv" + m.substr(at + path.size());
  }
  return "";
}

TEST(ExperimentTable, ReadsShotTables) {
  test::TempDir dir;
  const auto t = an::read_experiment_table(dir.write("shots.csv", kShots));
  EXPECT_EQ(t.kind, an::ExperimentTable::Kind::Shots);
  ASSERT_EQ(t.shots.size(), 6u);
  EXPECT_DOUBLE_EQ(t.shots[0].velocity, 850);
  EXPECT_DOUBLE_EQ(*t.shots[0].depth, 21.0);
  EXPECT_FALSE(t.shots[3].depth);
  EXPECT_TRUE(t.shots[3].perforated);
  EXPECT_EQ(t.shots[0].line, 3);
  EXPECT_EQ(t.projectiles(), (std::vector<std::string>{"sphere8", "sphere6"}));
  EXPECT_EQ(an::select_projectile(t, "sphere8").shots.size(), 5u);
  EXPECT_THROW(an::select_projectile(t, ""), an::TableError);  // two projectiles: pick one
  EXPECT_THROW(an::select_projectile(t, "rcc8"), an::TableError);
  // Columns in any order and case, without a projectile column, CRLF, blank lines.
  const auto u = an::read_experiment_table(dir.write("u.csv", "Perforated , Depth,VELOCITY\r\n\r\n0,12.5,700\r\n1,,990\r\n"));
  ASSERT_EQ(u.shots.size(), 2u);
  EXPECT_DOUBLE_EQ(u.shots[0].velocity, 700);
  EXPECT_DOUBLE_EQ(*u.shots[0].depth, 12.5);
  EXPECT_EQ(an::select_projectile(u, "").shots.size(), 2u);
}

TEST(ExperimentTable, ReadsTheSedlakSummary) {
  const auto t = an::read_experiment_table(sedlak());
  EXPECT_EQ(t.kind, an::ExperimentTable::Kind::Summary);
  ASSERT_EQ(t.summaries.size(), 4u);
  const auto s = an::select_projectile(t, "sphere8");
  ASSERT_EQ(s.summaries.size(), 1u);
  EXPECT_DOUBLE_EQ(*s.summaries[0].perforation_velocity, 1310);
  EXPECT_DOUBLE_EQ(*s.summaries[0].max_depth, 32.5);
  const auto fsp = an::select_projectile(t, "fsp");
  EXPECT_FALSE(fsp.summaries[0].perforation_velocity);  // blank in the table
  EXPECT_THROW(an::select_projectile(t, ""), an::TableError);
}

TEST(ExperimentTable, BadTablesNameFileLineAndColumn) {
  const std::pair<std::string, std::string> cases[] = {
      {"velocity,perforated\n900,0\n", "exp.csv:1:1: error: no column 'depth'"},
      {"velocity,depth,perforated\n900,abc,0\n", "exp.csv:2:2: error: column 'depth': 'abc' is not a number"},
      {"velocity,depth,perforated\n900,12,2\n", "exp.csv:2:3: error: column 'perforated': '2' is not 0 or 1"},
      {"velocity,depth,perforated\n900,12,\n", "exp.csv:2:3: error: column 'perforated': '' is not 0 or 1"},
      {"velocity,depth,depth,perforated\n", "exp.csv:1:3: error: column 'depth' is named twice"},
      {"# nothing\n\n", "exp.csv:2:1: error: no header"},
      {"", "exp.csv:1:1: error: no header"},
      {"velocity,depth,perforated\n", "exp.csv:1:1: error: the table has a header and no rows"},
      {"# c\nvelocity,depth,perforated\n900,,0\n", "exp.csv:3:2: error: column 'depth': a shot that stopped"},
      {"velocity,depth,perforated\n900,12,0,7\n", "exp.csv:2:4: error: more fields"},
      {"velocity,depth,perforated\n-5,12,0\n", "exp.csv:2:1: error: column 'velocity': must be > 0"},
      {"speed,depth\n1,2\n", "exp.csv:1:1: error: neither a per-shot table"},
      {"projectile,perforation_velocity_m_s\nsphere8,1310\n", "exp.csv:1:1: error: no column 'max_depth_without_perforation_mm'"},
      {"projectile,perforation_velocity_m_s,max_depth_without_perforation_mm\nsphere8,fast,30\n",
       "exp.csv:2:2: error: column 'perforation_velocity_m_s': 'fast' is not a number"},
  };
  for (const auto& [text, expected] : cases) {
    const auto m = table_error(text);
    EXPECT_EQ(m.rfind(expected, 0), 0u) << "table:\n" << text << "\nmessage: " << m;
  }
}

TEST(SweepTable, ReadsByColumnNameAndRefusesMissingColumns) {
  test::TempDir dir;
  const auto s = an::read_sweep_table(dir.write("sweep.csv", kSweep));
  ASSERT_EQ(s.runs.size(), 8u);
  ASSERT_EQ(s.failed.size(), 1u);
  EXPECT_DOUBLE_EQ(s.failed[0].velocity, 1500);
  EXPECT_EQ(s.failed[0].termination, "error: negative volume");
  EXPECT_DOUBLE_EQ(s.runs.front().velocity, 800);  // sorted
  EXPECT_EQ(s.runs.front().run, "runs/v800");
  EXPECT_EQ(s.comments.front(), "crater sweep of deck.k over VEL");
  const auto path = dir.write("bad.csv", "# c\nvalue,depth\n800,10\n");
  try {
    an::read_sweep_table(path);
    ADD_FAILURE() << "read a sweep without 'perforated'";
  } catch (const an::TableError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":2:1: error: no column 'perforated'", 0), 0u) << e.what();
  }
  const auto bad2 = dir.write("bad2.csv", "value,depth,perforated\n800,ten,0\n");
  EXPECT_THROW(an::read_sweep_table(bad2), an::TableError);
}

// Hand values against the Sedlak 2012 row of sphere8 (perforation 1310 m/s, deepest stop 32.5 mm):
// bracket [1200, 1300], midpoint 1250: -60 m/s, -4.58 %; deepest stop 31.4 mm at 1200 m/s:
// -1.1 mm, -3.38 %.
TEST(Compare, SedlakSphere8) {
  test::TempDir dir;
  const auto sweep = an::read_sweep_table(dir.write("sweep.csv", kSweep));
  const auto ex = an::select_projectile(an::read_experiment_table(sedlak()), "sphere8");
  const auto c = an::compare(sweep, ex, an::DepthFit::Linear);
  EXPECT_DOUBLE_EQ(*c.highest_stop, 1200);
  EXPECT_DOUBLE_EQ(*c.lowest_perforation, 1300);
  EXPECT_DOUBLE_EQ(*c.experiment_limit, 1310);
  ASSERT_EQ(c.rows.size(), 2u);
  EXPECT_EQ(c.rows[0].quantity, "ballistic_limit");
  EXPECT_DOUBLE_EQ(*c.rows[0].simulated, 1250);
  EXPECT_DOUBLE_EQ(*c.rows[0].difference(), -60);
  EXPECT_NEAR(*c.rows[0].relative(), -60.0 / 1310, 1e-12);
  EXPECT_NE(c.rows[0].note.find("above the bracket"), std::string::npos) << c.rows[0].note;
  EXPECT_EQ(c.rows[1].quantity, "deepest_stop");
  EXPECT_DOUBLE_EQ(*c.rows[1].simulated, 31.4);
  EXPECT_DOUBLE_EQ(*c.rows[1].velocity, 1200);
  EXPECT_NEAR(*c.rows[1].difference(), -1.1, 1e-12);
  EXPECT_NEAR(*c.rows[1].relative(), -1.1 / 32.5, 1e-12);
  ASSERT_EQ(c.notes.size(), 1u);  // the failed run
  EXPECT_NE(c.notes[0].find("1500"), std::string::npos);
}

// Per-shot: at 850 m/s linear between 800 and 900 gives (19.4 + 22.1)/2 = 20.75 mm (measured 21:
// -0.25 mm); at 1150, (28.1 + 31.4)/2 = 29.75 (measured 33: -3.25); 1250 is beyond the swept
// stops. The quadratic fit through the exact quadratic returns it: 20.725 at 850, 29.725 at 1150,
// 33.125 at 1250 (extrapolated). Limit: the lowest perforating shot, 1350.
TEST(Compare, ShotsLinearAndQuadratic) {
  test::TempDir dir;
  const auto sweep = an::read_sweep_table(dir.write("sweep.csv", kSweep));
  const auto ex = an::select_projectile(an::read_experiment_table(dir.write("shots.csv", kShots)), "sphere8");
  auto c = an::compare(sweep, ex, an::DepthFit::Linear);
  EXPECT_DOUBLE_EQ(*c.experiment_limit, 1350);
  ASSERT_EQ(c.rows.size(), 4u);
  EXPECT_NEAR(*c.rows[1].simulated, 20.75, 1e-12);
  EXPECT_NEAR(*c.rows[1].difference(), -0.25, 1e-12);
  EXPECT_NEAR(*c.rows[1].relative(), -0.25 / 21, 1e-12);
  EXPECT_NEAR(*c.rows[2].simulated, 29.75, 1e-12);
  EXPECT_FALSE(c.rows[3].simulated);
  EXPECT_NE(c.rows[3].note.find("outside the swept stops [800, 1200]"), std::string::npos) << c.rows[3].note;
  c = an::compare(sweep, ex, an::DepthFit::Quadratic);
  ASSERT_TRUE(c.quadratic);
  EXPECT_NEAR(c.quadratic->a, 5, 1e-6);
  EXPECT_NEAR(c.quadratic->b, 0.01, 1e-9);
  EXPECT_NEAR(c.quadratic->c, 1e-5, 1e-12);
  EXPECT_NEAR(*c.rows[1].simulated, 20.725, 1e-8);
  EXPECT_NEAR(*c.rows[2].simulated, 29.725, 1e-8);
  EXPECT_NEAR(*c.rows[3].simulated, 33.125, 1e-8);
  EXPECT_NE(c.rows[3].note.find("extrapolated"), std::string::npos);
  const std::string csv = an::comparison_csv(c);
  EXPECT_EQ(csv.rfind("quantity,velocity_m_s,simulated,experiment,unit,difference,relative_difference,note\n", 0), 0u);
  EXPECT_NE(csv.find("ballistic_limit,,1250,1350,m/s,-100,"), std::string::npos) << csv;
}

TEST(CompareCli, PrintsWritesAndExitCodes) {
  test::TempDir dir;
  const auto sweep = dir.write("sweep.csv", kSweep);
  const auto shots = dir.write("shots.csv", kShots);
  // Without matplotlib the figure is not drawn and the CSV stands.
  setenv("CRATER_PYTHON", "/bin/false", 1);
  const auto png = (dir.path() / "fig" / "cmp.png").string();
  fs::create_directories(dir.path() / "fig");
  auto r = test::run_crater("compare '" + sweep + "' --experiment '" + sedlak() + "' --projectile sphere8 --plot '" + png +
                            "' --formula forrestal,lichen,ndrc --mass 0.00209 --diameter 8 --nose hemispherical --fc 42 "
                            "--density 2300");
  unsetenv("CRATER_PYTHON");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("ballistic_limit"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("plot not written"), std::string::npos) << r.out;
  const auto csv = test::file_text(dir.path() / "fig" / "compare.csv");
  EXPECT_NE(csv.find("deepest_stop,1200,31.4,32.5,mm,"), std::string::npos) << csv;
  EXPECT_TRUE(fs::exists(dir.path() / "fig" / "compare_formulas.csv"));
  EXPECT_TRUE(fs::exists(dir.path() / "fig" / "compare_experiment.csv"));
  // Without --plot, compare.csv goes beside the sweep.
  r = test::run_crater("compare '" + sweep + "' --experiment '" + shots + "' --projectile sphere8 --fit quadratic");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("quadratic"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(dir.path() / "compare.csv"));
  // A bad table: exit 1 with file:line:column.
  const auto bad = dir.write("bad.csv", "velocity,depth,perforated\n900,12,yes\n");
  r = test::run_crater("compare '" + sweep + "' --experiment '" + bad + "'");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("bad.csv:2:3: error: column 'perforated'"), std::string::npos) << r.out;
  // Several projectiles and none picked; an unknown one: exit 1, naming those there are.
  r = test::run_crater("compare '" + sweep + "' --experiment '" + sedlak() + "' --projectile rcc9");
  EXPECT_EQ(r.exit_code, 1) << r.out;
  EXPECT_NE(r.out.find("sphere6, sphere8, rcc8, fsp"), std::string::npos) << r.out;
  // Wrong command lines: exit 2, naming what is wrong.
  const std::pair<std::string, std::string> usage[] = {
      {"compare", "which sweep"},
      {"compare '" + sweep + "'", "--experiment"},
      {"compare '" + sweep + "' --experiment '" + shots + "' --fit cubic", "--fit"},
      {"compare '" + sweep + "' --experiment '" + shots + "' --bogus", "--bogus"},
      {"compare '" + sweep + "' --experiment '" + shots + "' --formula forrestal --mass 1", "--diameter"},
      {"compare '" + sweep + "' --experiment '" + shots + "' --formula nrdc", "nrdc"},
  };
  for (const auto& [args, named] : usage) {
    r = test::run_crater(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(named), std::string::npos) << args << "\n" << r.out;
  }
}

// The figure, where /usr/bin/python3 has matplotlib.
TEST(CompareCli, DrawsTheFigure) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0) GTEST_SKIP() << "no matplotlib";
  test::TempDir dir;
  const auto sweep = dir.write("sweep.csv", kSweep);
  const auto shots = dir.write("shots.csv", kShots);
  const auto png = (dir.path() / "cmp.png").string();
  const auto r = test::run_crater("compare '" + sweep + "' --experiment '" + shots + "' --projectile sphere8 --plot '" +
                                  png + "' --formula all --mass 0.00209 --diameter 8 --nose hemispherical --fc 42 --density 2300");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("wrote " + png), std::string::npos) << r.out;
  EXPECT_GT(fs::file_size(png), 10000u);
}

}  // namespace
}  // namespace crater
