// The packet kernels (fem/hex8_packet.hpp) against the one-element reference path: each
// lane of a packet of four distorted hexahedra must give what hex_kinematics and plain sums
// give for that element alone. Without FMA the expressions and their order are the same, so
// the bits are (on a CPU with AVX2 the packet runs the AVX2 clone of its kernels, and the
// reference the baseline SSE2 code: this also checks that the two agree); with FMA (-march=native) contraction may differ between the vector and the
// scalar code, and the bound is a few roundings of the largest term.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fem/hex8_kinematics.hpp"
#include "fem/hex8_packet.hpp"

namespace crater::fem {
namespace {

#ifdef __FMA__
constexpr double kRound = 1e-13;
#else
constexpr double kRound = 0;
#endif

void expect_same(double packet, double reference, double scale, const char* what) {
  EXPECT_LE(std::fabs(packet - reference), kRound * scale) << what << ": " << packet << " vs " << reference;
}

// Four distorted elements (one per lane) with random velocities, stresses and hourglass forces.
HexPacket random_packet(unsigned seed) {
  const double ref[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2), u(-1, 1);
  HexPacket q;
  for (int p = 0; p < kLanes; ++p) {
    for (int a = 0; a < 8; ++a)
      for (int i = 0; i < 3; ++i) {
        q.x[i][a][p] = (1.5 + p) * ref[a][i] + jitter(rng);
        q.v[i][a][p] = u(rng);
      }
    for (int k = 0; k < 6; ++k) q.t[k][p] = u(rng);
    for (int m = 0; m < 4; ++m)
      for (int i = 0; i < 3; ++i) q.hf[m][i][p] = u(rng);
  }
  return q;
}

void lane_nodes(const HexPacket& q, int p, double x[3][8]) {
  for (int i = 0; i < 3; ++i)
    for (int a = 0; a < 8; ++a) x[i][a] = q.x[i][a][p];
}

TEST(Hex8Packet, EachLaneIsTheOneElementKinematics) {
  for (const bool gamma : {false, true}) {
    HexPacket q = random_packet(gamma ? 7 : 3);
    packet_kinematics(q, gamma);
    for (int p = 0; p < kLanes; ++p) {
      double x[3][8];
      lane_nodes(q, p, x);
      HexKinematics k;
      hex_kinematics(x, k, true);
      expect_same(q.volume[p], k.volume, k.volume, "volume");
      expect_same(q.max_face_area[p], k.max_face_area, k.max_face_area, "largest face");
      for (int i = 0; i < 3; ++i)
        for (int a = 0; a < 8; ++a) expect_same(q.b[i][a][p], k.b[i][a], 1 / std::cbrt(k.volume), "gradient");
      if (gamma)
        for (int m = 0; m < 4; ++m)
          for (int a = 0; a < 8; ++a) expect_same(q.shape[m][a][p], k.gamma[m][a], 1, "gamma");
      // Velocity gradient: the plain sum over nodes.
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          double l = 0, scale = 0;
          for (int a = 0; a < 8; ++a) l += q.v[i][a][p] * k.b[j][a], scale += std::fabs(q.v[i][a][p] * k.b[j][a]);
          expect_same(q.l[i][j][p], l, scale, "velocity gradient");
        }
    }
  }
}

// Hourglass velocities and nodal forces of lane p against the plain sums on `shape` [4][8].
void expect_lane_forces(const HexPacket& q, int p, const double shape[4][8]) {
  for (int m = 0; m < 4; ++m)
    for (int i = 0; i < 3; ++i) {
      double h = 0;
      for (int a = 0; a < 8; ++a) h += q.v[i][a][p] * shape[m][a];
      expect_same(q.hv[m][i][p], h, 8, "hourglass velocity");
    }
  const double t[3][3] = {{q.t[0][p], q.t[3][p], q.t[5][p]}, {q.t[3][p], q.t[1][p], q.t[4][p]},
                          {q.t[5][p], q.t[4][p], q.t[2][p]}};
  for (int a = 0; a < 8; ++a)
    for (int i = 0; i < 3; ++i) {
      double f = 0, scale = 0;
      for (int j = 0; j < 3; ++j) f -= q.volume[p] * t[i][j] * q.b[j][a][p], scale += std::fabs(q.volume[p] * q.b[j][a][p]);
      for (int m = 0; m < 4; ++m) f -= q.hf[m][i][p] * shape[m][a], scale += std::fabs(shape[m][a]);
      // The packet groups the stress terms before the volume multiplies them: a rounding apart.
      EXPECT_NEAR(q.f[a][i][p], f, 1e-14 * scale) << "node " << a << " direction " << i;
    }
}

TEST(Hex8Packet, ForcesAreTheStressAndHourglassSumsOnEachLanesShapeVectors) {
  // A projected packet in which lane 1 keeps the base vectors (an IHQ 1 element beside IHQ 4 ones).
  HexPacket q = random_packet(11);
  packet_kinematics(q, true);
  use_base_vectors(q, 1);
  packet_hourglass_velocities(q, true);
  packet_forces(q, true);
  for (int p = 0; p < kLanes; ++p) {
    double shape[4][8];
    for (int m = 0; m < 4; ++m)
      for (int a = 0; a < 8; ++a) shape[m][a] = q.shape[m][a][p];
    expect_lane_forces(q, p, shape);
  }
  // The base vectors in lane 1 give that lane what a packet of the plain form gives it.
  HexPacket plain = random_packet(11);
  packet_kinematics(plain, false);
  packet_hourglass_velocities(plain, false);
  packet_forces(plain, false);
  expect_lane_forces(plain, 1, kHourglassBase);
  for (int a = 0; a < 8; ++a)
    for (int i = 0; i < 3; ++i) EXPECT_EQ(plain.f[a][i][1], q.f[a][i][1]) << "node " << a << " direction " << i;
  // A cleared lane exerts no force.
  clear_lane(q, 2);
  packet_forces(q, true);
  for (int a = 0; a < 8; ++a)
    for (int i = 0; i < 3; ++i) EXPECT_EQ(q.f[a][i][2], 0.0);
}

TEST(Hex8Packet, AFlatElementHasNoGradient) {
  HexPacket q = random_packet(5);
  for (int a = 0; a < 8; ++a) q.x[2][a][0] = 0;  // lane 0 squashed flat: V = 0
  packet_kinematics(q, false);
  EXPECT_EQ(q.volume[0], 0);
  for (int i = 0; i < 3; ++i)
    for (int a = 0; a < 8; ++a) EXPECT_EQ(q.b[i][a][0], 0);
  EXPECT_GT(q.volume[1], 0);
}

}  // namespace
}  // namespace crater::fem
