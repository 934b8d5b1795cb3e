// Depth-of-penetration formulas (src/analysis/penetration_formulas.hpp): Forrestal et al. 1994's
// shot 14 (../shared/data/forrestal1994_shot14_verified_point.csv) against a hand computation,
// the branches of each formula meeting where they change, depth rising with velocity, and
// `crater formula` on the command line.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "analysis/penetration_formulas.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

namespace an = analysis;

// Shot 14: 0.906 kg, 26.9 mm, ogive CRH 2, 277 m/s into f'c 35.2 MPa, 2370 kg/m3; measured
// 173 mm (X/d 6.43).
an::Impact shot14() {
  an::Impact im;
  im.mass_kg = 0.906;
  im.diameter_mm = 26.9;
  im.fc_mpa = 35.2;
  im.density_kg_m3 = 2370;
  im.nose.shape = an::NoseShape::Ogive;
  im.nose.crh = 2;
  return im;
}

// Hand computation (SI), Forrestal et al. 1994 for shot 14:
//   N* = (8*2 - 1)/(24*4) = 15/96 = 0.15625;  S = 82.6 * 35.2^-0.544 = 11.903
//   a = 0.01345 m, 4 pi a^3 = 3.0576e-5 m3
//   V1^2 = (0.906*277^2 - 3.0576e-5*11.903*35.2e6)/(0.906 + 3.0576e-5*0.15625*2370)
//        = (69516 - 12811)/0.91732 = 61816 m2/s2   (V1 = 248.6 m/s > 0: tunnel branch)
//   P = 0.906/(2 pi 0.01345^2 * 2370 * 0.15625) * ln(1 + 0.15625*2370*61816/(11.903*35.2e6)) + 4a
//     = 2.1525 m * ln(1.054635) + 0.0538 m = 0.11450 + 0.05380 = 0.16830 m = 168.3 mm (P/d 6.256)
// Li & Chen 2003, same S:
//   I = M V^2/(S d^3 f'c) = 69516/(11.903 * 1.9465e-5 * 35.2e6) = 8.5237
//   N = M/(N* rho d^3) = 0.906/(0.15625 * 2370 * 1.9465e-5) = 125.69
//   k = 0.707 + sqrt(2 - 0.25) = 2.0299;  k pi/(4N) = 0.012684;  I > k pi/4 = 1.594: tunnel
//   X/d = (2/pi) 125.69 ln(1.067815/1.012684) + 2.0299 = 80.017 * 0.053011 + 2.0299 = 6.2716
// The hand values carry 4-5 figures; the code must agree with them to 0.1 %.
TEST(PenetrationFormulas, ForrestalShot14AgainstHandComputation) {
  const auto r = an::forrestal(shot14(), 277);
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.branch, "tunnel");
  EXPECT_NEAR(r.depth_mm, 168.30, 168.30 * 1e-3);
  EXPECT_NEAR(r.x_over_d, 6.256, 6.256 * 1e-3);
  // Against the test: 173 mm measured; the formula's own error is a few per cent.
  EXPECT_NEAR(r.depth_mm / 173.0, 1.0, 0.04);
}

TEST(PenetrationFormulas, LiChenShot14AgainstHandComputation) {
  const auto im = shot14();
  EXPECT_NEAR(an::impact_function(im, 277), 8.5237, 8.5237 * 1e-3);
  EXPECT_NEAR(*an::geometry_function(im), 125.69, 125.69 * 1e-3);
  const auto r = an::li_chen(im, 277);
  ASSERT_TRUE(r.valid);
  EXPECT_EQ(r.branch, "tunnel");
  EXPECT_NEAR(r.x_over_d, 6.2716, 6.2716 * 1e-3);
  EXPECT_NEAR(r.x_over_d / 6.43, 1.0, 0.04);
  // With Li & Chen's own S = 72 f'c^-0.5 = 12.136: X/d = 6.174 (hand: I = 8.3602, same N, k).
  auto lc = im;
  lc.s_fit = an::SFit::LiChen;
  EXPECT_NEAR(an::li_chen(lc, 277).x_over_d, 6.174, 6.174 * 1e-3);
  // Li & Chen's Table 2 computes shot 14 with S = 12 and k = 2: X/d 6.21 (hand, as above: I = 8.4549,
  // k pi/(4N) = 0.012497, X/d = 80.017 ln(1.067267/1.012497) + 2 = 6.2154).
  auto table = im;
  table.s_value = 12.0;
  EXPECT_NEAR(an::cavity_x_over_d(an::impact_function(table, 277), *an::geometry_function(table), 2.0), 6.2154, 6.2154e-3);
}

// Forrestal's model is Li-Chen's with k = 2 (crater depth 4a = 2d), in both branches.
TEST(PenetrationFormulas, ForrestalIsLiChenWithCraterDepthTwoDiameters) {
  const auto im = shot14();
  for (double v : {30.0, 80.0, 118.0, 120.0, 277.0, 600.0, 1000.0}) {
    const double cavity = an::cavity_x_over_d(an::impact_function(im, v), *an::geometry_function(im), 2.0);
    EXPECT_NEAR(an::forrestal(im, v).x_over_d, cavity, 1e-10 * cavity) << v;
  }
}

// NDRC for shot 14: with the ogive factor 0.72 + 0.25 sqrt(1.75) = 1.0507, G = 3.790 and
// x/d = 4.790. Li & Chen's Table 2 lists NDRC X/d = 5.11 for shot 14: that is N* = 1.14 ("very
// sharp"), G = 4.112, x/d = 5.112 (hand, Kennedy's imperial form: W = 1.9974 lb, d = 1.05906 in,
// f'c = 5105.3 psi, V = 908.79 ft/s; G = 180/sqrt(5105.3) * 1.14 * 1.9974 * 1.05906^-2.8 * 0.90879^1.8).
TEST(PenetrationFormulas, NdrcShot14) {
  auto im = shot14();
  EXPECT_NEAR(an::ndrc_nose_factor(im.nose), 1.0507, 1e-4);
  auto r = an::ndrc(im, 277);
  EXPECT_NEAR(r.g, 3.790, 0.002);
  EXPECT_NEAR(r.x_over_d, 4.790, 0.002);
  EXPECT_EQ(r.branch, "x/d>2");
  im.nose.shape = an::NoseShape::Sharp;
  r = an::ndrc(im, 277);
  EXPECT_NEAR(r.x_over_d, 5.112, 0.002);
  // The SI form with 3.8e-5 (materials.md 4.1) is the same to its rounding (0.09 %).
  const double d = 0.0269;
  const double g_si = 3.8e-5 * 1.14 * 0.906 / (d * std::sqrt(35.2e6)) * std::pow(277 / d, 1.8);
  EXPECT_NEAR(r.g / g_si, 1.0, 1e-3);
}

// materials.md 4.3's worked example (CRH 3, 26.9 mm, 0.906 kg, f'c 32.4 MPa, 2300 kg/m3, 300 m/s):
// Forrestal 200 mm, Li-Chen 205 mm (S Forrestal) and 202 mm (S = 72 f'c^-0.5), NDRC 159 mm (G 4.92).
TEST(PenetrationFormulas, MaterialsNoteWorkedExample) {
  an::Impact im = shot14();
  im.nose.crh = 3;
  im.fc_mpa = 32.4;
  im.density_kg_m3 = 2300;
  EXPECT_NEAR(an::forrestal(im, 300).depth_mm, 200, 0.5);
  EXPECT_NEAR(an::li_chen(im, 300).depth_mm, 205, 0.5);
  EXPECT_NEAR(an::ndrc(im, 300).depth_mm, 159, 0.5);
  EXPECT_NEAR(an::ndrc(im, 300).g, 4.92, 0.005);
  im.s_fit = an::SFit::LiChen;
  EXPECT_NEAR(an::li_chen(im, 300).depth_mm, 202, 0.5);
}

// The branches meet: each side of the branch point to 1e-9 in the argument.
TEST(PenetrationFormulas, BranchesMeet) {
  // NDRC at G = 1 (x/d = 2): value and slope (both 1 per unit G).
  const double e = 1e-9;
  EXPECT_NEAR(an::ndrc_x_over_d(1 - e), 2.0, 1e-8);
  EXPECT_NEAR(an::ndrc_x_over_d(1 + e), 2.0, 1e-8);
  EXPECT_NEAR((an::ndrc_x_over_d(1 - 1e-6) - an::ndrc_x_over_d(1 - 2e-6)) / 1e-6, 1.0, 1e-5);
  // Forrestal at V1 = 0, where the projectile just reaches the crater's depth 2d:
  // V = sqrt(4 pi a^3 S f'c / M) = 118.91 m/s for shot 14's projectile and target.
  const auto im = shot14();
  const double a = 0.01345;
  const double vc = std::sqrt(4 * std::numbers::pi * a * a * a * im.s() * 35.2e6 / 0.906);
  EXPECT_NEAR(vc, 118.91, 0.01);
  const auto below = an::forrestal(im, vc * (1 - e)), above = an::forrestal(im, vc * (1 + e));
  EXPECT_EQ(below.branch, "crater");
  EXPECT_EQ(above.branch, "tunnel");
  EXPECT_NEAR(below.x_over_d, 2.0, 1e-6);
  EXPECT_NEAR(above.x_over_d, 2.0, 1e-6);
  // Li-Chen at I = k pi/4 (X/d = k) for several N.
  for (double n : {5.0, 125.69, 1e4})
    for (double k : {0.707, 1.207, 2.0299}) {
      const double ic = k * std::numbers::pi / 4;
      EXPECT_NEAR(an::cavity_x_over_d(ic * (1 - e), n, k), k, 1e-8 * k) << n << " " << k;
      EXPECT_NEAR(an::cavity_x_over_d(ic * (1 + e), n, k), k, 1e-8 * k) << n << " " << k;
    }
  // NDRC perforation (x/d = 1.35) and scabbing (x/d = 0.65) limits: the published coefficients
  // meet to their rounding only: e/d 2.997945 (quadratic) against 2.994 (linear), a jump of
  // 0.0039 d (0.13 %); hs/d 3.00365 against 3.004, 0.00035 d (0.01 %).
  const double pe = an::kNdrcPerforationBranch, sc = an::kNdrcScabbingBranch;
  EXPECT_NEAR(an::ndrc_perforation_over_d(pe), 2.997945, 1e-6);
  EXPECT_NEAR(an::ndrc_perforation_over_d(pe + e), 2.994, 1e-6);
  EXPECT_NEAR(an::ndrc_scabbing_over_d(sc), 3.003650, 1e-6);
  EXPECT_NEAR(an::ndrc_scabbing_over_d(sc + e), 3.004, 1e-6);
}

TEST(PenetrationFormulas, DepthRisesWithVelocity) {
  for (auto shape : {an::NoseShape::Ogive, an::NoseShape::Flat, an::NoseShape::Hemispherical}) {
    auto im = shot14();
    im.nose.shape = shape;
    double last_n = -1, last_f = -1, last_l = -1;
    for (double v = 5; v <= 1500; v += 5) {
      const double n = an::ndrc(im, v).depth_mm, f = an::forrestal(im, v).depth_mm, l = an::li_chen(im, v).depth_mm;
      EXPECT_GT(n, last_n) << v;
      EXPECT_GT(f, last_f) << v;
      EXPECT_GT(l, last_l) << v;
      last_n = n, last_f = f, last_l = l;
    }
  }
}

TEST(PenetrationFormulas, NoseFactors) {
  an::Nose n;
  n.shape = an::NoseShape::Flat;
  EXPECT_DOUBLE_EQ(an::ndrc_nose_factor(n), 0.72);
  EXPECT_DOUBLE_EQ(*an::cavity_nose_factor(n), 1.0);
  n.shape = an::NoseShape::Hemispherical;
  EXPECT_DOUBLE_EQ(an::ndrc_nose_factor(n), 1.0);
  EXPECT_DOUBLE_EQ(*an::cavity_nose_factor(n), 0.5);
  // An ogive of CRH 0.5 is a hemisphere: the ogive formula gives 1/2 too.
  n.shape = an::NoseShape::Ogive;
  n.crh = 0.5;
  EXPECT_DOUBLE_EQ(*an::cavity_nose_factor(n), 0.5);
  EXPECT_DOUBLE_EQ(*an::nose_length_over_d(n), 0.5);
  n.crh = 20;
  EXPECT_DOUBLE_EQ(an::ndrc_nose_factor(n), 1.17);  // capped
  n.shape = an::NoseShape::Blunt;
  EXPECT_DOUBLE_EQ(an::ndrc_nose_factor(n), 0.84);
  EXPECT_FALSE(an::cavity_nose_factor(n));
  EXPECT_TRUE(an::li_chen(shot14(), 277).why.empty());
  auto im = shot14();
  im.nose = n;
  EXPECT_FALSE(an::li_chen(im, 277).valid);
  EXPECT_FALSE(an::forrestal(im, 277).valid);
}

const std::string kShot14 = "--mass 0.906 --diameter 26.9 --nose ogive --crh 2 --fc 35.2 --density 2370";

TEST(FormulaCli, PrintsTheTable) {
  const auto r = test::run_crater("formula all " + kShot14 + " --velocity 277");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("168.3"), std::string::npos) << r.out;  // Forrestal mm
  EXPECT_NE(r.out.find("6.272"), std::string::npos) << r.out;  // Li-Chen X/d
  EXPECT_NE(r.out.find("4.79"), std::string::npos) << r.out;   // NDRC x/d
  EXPECT_NE(r.out.find("tunnel"), std::string::npos) << r.out;
}

TEST(FormulaCli, RangeThicknessAndCsv) {
  test::TempDir dir;
  const auto csv = (dir.path() / "curve.csv").string();
  const auto r = test::run_crater("formula ndrc,lichen " + kShot14 + " --velocity 100:300:100 --thickness 300 --csv '" +
                                  csv + "'");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("crater"), std::string::npos) << r.out;  // Li-Chen at 100 m/s stops in the crater
  std::ifstream f(csv);
  std::string line, all;
  int n = 0;
  while (std::getline(f, line)) ++n, all += line + "\n";
  EXPECT_EQ(n, 5) << all;  // comment, header, 3 rows
  EXPECT_NE(all.find("velocity_m_s,ndrc_depth_mm"), std::string::npos) << all;
  EXPECT_NE(all.find("ndrc_perforation_mm"), std::string::npos) << all;
  EXPECT_NE(all.find("lichen_branch"), std::string::npos) << all;
}

TEST(FormulaCli, RefusesBadOptions) {
  const std::pair<std::string, std::string> cases[] = {
      {"formula all --mass -1 --diameter 26.9 --fc 35 --density 2370 --velocity 277", "--mass"},
      {"formula all --mass 1 --diameter 26.9 --fc 35 --density 2370", "--velocity"},
      {"formula all --mass 1 --diameter abc --fc 35 --density 2370 --velocity 1", "--diameter"},
      {"formula all --mass 1 --diameter 26 --fc 35 --density 2370 --velocity 1 --nose pointy", "--nose"},
      {"formula all --mass 1 --diameter 26 --fc 35 --density 2370 --velocity 300:100:10", "--velocity"},
      {"formula all --mass 1 --diameter 26 --fc 35 --density 2370 --velocity 1 --nose flat --crh 2", "--crh"},
      {"formula all --mass 1 --diameter 26 --density 2370 --velocity 1", "--fc"},
      {"formula all --mass 1 --diameter 26 --fc 35 --density 2370 --velocity 1 --bogus", "--bogus"},
      {"formula lichen --mass 1 --diameter 26 --fc 35 --density 2370 --velocity 1 --thickness 50", "--thickness"},
      {"formula nrdc --mass 1 --diameter 26 --fc 35 --density 2370 --velocity 1", "nrdc"},
  };
  for (const auto& [args, named] : cases) {
    const auto r = test::run_crater(args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out;
    EXPECT_NE(r.out.find(named), std::string::npos) << args << "\n" << r.out;
  }
}

}  // namespace
}  // namespace crater
