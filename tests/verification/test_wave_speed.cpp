// Elastic waves in a steel bar of 200 x 2 x 2 hexahedra (1 mm), driven at x = 0 by a
// prescribed velocity that ramps quickly to V and stays there. The half-amplitude point of the
// front (vx = V/2), timed at the axis nodes x = 50 and x = 150 from nodout.csv, must travel
//   - at the bar speed c0 = sqrt(E / rho) when the lateral faces are free (a long wave in a
//     thin bar: uniaxial stress), and
//   - at the dilatational speed cp = sqrt((lambda + 2 mu) / rho) when every node is held in y
//     and z (uniaxial strain).
// Timing between two stations 100 mm apart cancels the start-up (ramp, the first elements)
// and the half-step offset of the velocities nodout writes.
//
// Tolerance 1.5 %: the discrete bar is dispersive. Uniaxial strain is a 1-D lumped-mass chain
// whose long waves travel at cp to O((k h)^2), and the ramp spans ~10 elements, so the
// half-amplitude point is within a few 0.1 % of cp. With free faces the 2 mm cross section
// adds Pochhammer (lateral inertia) dispersion, c(k) ~ c0 (1 - nu^2 k^2 r^2 / 4), and the front
// spreads as it goes; over 100 mm the half-amplitude point is still within ~1 % of c0.
#include <gtest/gtest.h>

#include <cmath>

#include "verification/verification_support.hpp"

namespace crater {
namespace {

using verif::num;

constexpr double kVel = 10.0;            // mm/ms (m/s): strain V/c ~ 2e-3, elastic
constexpr double kRamp = 0.002;          // ms: the rise spans c * t ~ 10-12 elements
constexpr long kNear = 855, kFar = 955;  // axis nodes at x = 50 and x = 150

struct Arrivals {
  double near = NAN, far = NAN;
  double speed() const { return 100.0 / (far - near); }
};

double arrival(const verif::Csv& c, long node) { return verif::arrival(c, node, kVel / 2); }

Arrivals run_bar(bool lateral_constraint, double end_time) {
  verif::Block bar(200, 2, 2, 1.0, 1.0, 1.0);
  std::string d = "*KEYWORD\n" + bar.deck_text() + verif::part_and_material();
  verif::Controls c;
  c.endtim = end_time;  // defaults otherwise: IHQ 4, QH 0.1, Q1 1.5, Q2 0.06, TSSFAC 0.9
  d += c.text();
  std::vector<long> end_face;
  for (int k = 0; k <= 2; ++k)
    for (int j = 0; j <= 2; ++j) end_face.push_back(bar.id(0, j, k));
  d += verif::node_set(1, end_face);
  d += "*DEFINE_CURVE\n1\n0.0,0.0\n" + num(kRamp) + "," + num(kVel) + "\n1000.0," + num(kVel) + "\n";
  d += "*BOUNDARY_PRESCRIBED_MOTION_SET\n1,1,0,1,1.0\n";
  if (lateral_constraint) {
    d += "*SET_NODE_LIST_GENERATE\n2\n1," + std::to_string(bar.nodes()) + "\n";
    d += "*BOUNDARY_SPC_SET\n2,0,0,1,1\n";
  }
  // An interval below the time step: a row every cycle.
  d += "*DATABASE_NODOUT\n1.0e-6\n*DATABASE_HISTORY_NODE\n" + std::to_string(kNear) + "," + std::to_string(kFar) + "\n";
  d += "*END\n";
  test::TempDir dir;
  const auto deck = dir.write("bar.k", d);
  const auto out = dir.path() / "out";
  auto r = test::run_crater("run '" + deck + "' -o '" + out.string() + "' --quiet --threads 1");
  EXPECT_EQ(r.exit_code, 0) << r.out;
  const auto csv = verif::read_csv(out / "nodout.csv");
  return {arrival(csv, kNear), arrival(csv, kFar)};
}

TEST(WaveSpeed, FreeBarFrontTravelsAtTheBarSpeed) {
  const double c0 = std::sqrt(verif::kE / verif::kRho);
  // The front reaches x = 150 at ~0.029 ms; the reflection from x = 200 comes back after 0.048.
  const auto a = run_bar(false, 0.036);
  ASSERT_FALSE(std::isnan(a.near) || std::isnan(a.far)) << "the front did not reach both stations";
  const double err = a.speed() / c0 - 1;
  std::printf("[ wave, free faces ] c = %.2f mm/ms, sqrt(E/rho) = %.2f: error %+.3f %%\n", a.speed(), c0, 100 * err);
  EXPECT_LT(std::fabs(err), 0.015);
}

TEST(WaveSpeed, LaterallyConstrainedBarFrontTravelsAtTheDilatationalSpeed) {
  const double cp = std::sqrt(verif::plane_wave_modulus() / verif::kRho);
  const auto a = run_bar(true, 0.031);
  ASSERT_FALSE(std::isnan(a.near) || std::isnan(a.far)) << "the front did not reach both stations";
  const double err = a.speed() / cp - 1;
  std::printf("[ wave, uniaxial strain ] c = %.2f mm/ms, sqrt((lambda+2mu)/rho) = %.2f: error %+.3f %%\n", a.speed(),
              cp, 100 * err);
  EXPECT_LT(std::fabs(err), 0.015);
  // And it is not the bar speed: the two cases are 16 % apart, far beyond the tolerance.
  EXPECT_GT(a.speed(), 1.1 * std::sqrt(verif::kE / verif::kRho));
}

}  // namespace
}  // namespace crater
