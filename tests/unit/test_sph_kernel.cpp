// The cubic B-spline against what makes it a kernel: unit integral over space, a lattice sum
// near 1, a derivative that is the derivative of W, continuity where the pieces join, and the
// SPH gradient of a linear field, plain (off by the lattice moment) and renormalised (exact).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "sph/kernel.hpp"
#include "sph/neighbours.hpp"

namespace crater::sph {
namespace {

constexpr double kPi = std::numbers::pi;

// W times 4 pi r^2 is a polynomial of degree 5 on each piece, [0, h] and [h, 2h], and 3-point
// Gauss-Legendre is exact to degree 5: the radial integral is exact up to round-off.
double integral_over_space(double h) {
  const double node[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  const double weight[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  double sum = 0.0;
  for (double a : {0.0, h}) {
    const double mid = a + 0.5 * h, half = 0.5 * h;
    for (int k = 0; k < 3; ++k) {
      const double r = mid + half * node[k];
      sum += half * weight[k] * 4.0 * kPi * r * r * kernel(r, h);
    }
  }
  return sum;
}

TEST(SphKernel, IntegratesToOneOverSpace) {
  for (double h : {0.3, 1.0, 1.2, 7.5}) EXPECT_NEAR(integral_over_space(h), 1.0, 1e-14) << "h = " << h;
}

// Offsets n of the unit lattice within the support 2h of the origin (the origin included).
std::vector<std::array<int, 3>> lattice_stencil(double h) {
  std::vector<std::array<int, 3>> inside;
  const int reach = static_cast<int>(std::ceil(kSupport * h)) + 1;
  for (int i = -reach; i <= reach; ++i)
    for (int j = -reach; j <= reach; ++j)
      for (int k = -reach; k <= reach; ++k)
        if (kernel(std::sqrt(double(i * i + j * j + k * k)), h) > 0.0) inside.push_back({i, j, k});
  return inside;
}

TEST(SphKernel, LatticeSumIsNearOneAtCslh12) {
  const double h = 1.2;
  // |n|^2 = 0, 1, 2, 3, 4, 5 lie inside 2h = 2.4 (1 + 6 + 12 + 8 + 6 + 24 points); 6 does not.
  const auto inside = lattice_stencil(h);
  EXPECT_EQ(inside.size(), 57u);
  double sum = 0.0;
  for (const auto& n : inside) sum += kernel(std::sqrt(double(n[0] * n[0] + n[1] * n[1] + n[2] * n[2])), h);
  std::printf("lattice sum of W at h = 1.2 (unit cells): %.10f\n", sum);
  EXPECT_NEAR(sum, 1.0, 1e-3);
}

TEST(SphKernel, DerivativeMatchesCentralDifference) {
  for (double h : {0.5, 1.2}) {
    // The central difference errs by delta^2 W''' / 6 (W''' is bounded, it only jumps at
    // q = 1 and 0) plus round-off eps W / delta: both under 1e-9 of the derivative's scale.
    const double delta = 1e-5 * h, scale = 1.0 / (kPi * h * h * h * h);
    for (double q = 0.01; q < 2.0; q += 0.0137) {
      const double r = q * h;
      const double fd = (kernel(r + delta, h) - kernel(r - delta, h)) / (2.0 * delta);
      EXPECT_NEAR(kernel_derivative(r, h), fd, 1e-9 * scale) << "q = " << q;
      EXPECT_LE(kernel_derivative(r, h), 0.0);
    }
  }
}

TEST(SphKernel, ContinuousWhereThePiecesJoin) {
  const double h = 1.2, below = 1.0 - 1e-12, above = 1.0 + 1e-12;
  // Both pieces are smooth, so across a join they differ by O(1e-12) of the scale.
  EXPECT_NEAR(kernel(below * h, h), kernel(above * h, h), 1e-11);
  EXPECT_NEAR(kernel_derivative(below * h, h), kernel_derivative(above * h, h), 1e-11);
  EXPECT_NEAR(kernel_gradient_factor(below * h, h), kernel_gradient_factor(above * h, h), 1e-11);
  EXPECT_NEAR(kernel(h, h), 0.25 / (kPi * h * h * h), 1e-15);
  // At the edge of the support W goes as (2 - q)^3 and dW/dr as (2 - q)^2.
  EXPECT_NEAR(kernel((2.0 - 1e-6) * h, h), 0.0, 1e-18);
  EXPECT_NEAR(kernel_derivative((2.0 - 1e-6) * h, h), 0.0, 1e-12);
  for (double q : {2.0, 2.0 + 1e-12, 3.0}) {
    EXPECT_EQ(kernel(q * h, h), 0.0);
    EXPECT_EQ(kernel_derivative(q * h, h), 0.0);
    EXPECT_EQ(kernel_gradient_factor(q * h, h), 0.0);
  }
}

TEST(SphKernel, GradientFactorIsDerivativeOverRAndFiniteAtZero) {
  for (double h : {0.4, 1.2, 3.0}) {
    const double h5 = h * h * h * h * h;
    EXPECT_NEAR(kernel_gradient_factor(0.0, h), -3.0 / (kPi * h5), 1e-14 / h5);
    // ... and approaches it linearly, with slope 9/4 / (pi h^6).
    EXPECT_NEAR(kernel_gradient_factor(1e-3 * h, h), (-3.0 + 2.25e-3) / (kPi * h5), 1e-14 / h5);
    for (double q = 0.05; q < 2.0; q += 0.05)
      EXPECT_NEAR(kernel_gradient_factor(q * h, h) * q * h, kernel_derivative(q * h, h), 1e-14 / (h5 / h))
          << "q = " << q;
  }
}

// A block of unit lattice points with V_j = 1, and its neighbour rows at h (skin 0: the
// criterion |x_i - x_j| < 2h is the kernel's own support).
struct LatticeBlock {
  int n;
  double h;
  std::vector<double> x, y, z, hs;
  NeighbourList list;
  LatticeBlock(int n_side, double h_) : n(n_side), h(h_) {
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          x.push_back(i);
          y.push_back(j);
          z.push_back(k);
          hs.push_back(h);
        }
    build_neighbours({x.data(), y.data(), z.data(), hs.data(), nullptr, x.size(), x.size()}, 0.0, list);
  }
  Eigen::Vector3d at(std::size_t i) const { return {x[i], y[i], z[i]}; }
  Eigen::Vector3d grad_w(std::size_t i, std::size_t j) const {
    const Eigen::Vector3d d = at(i) - at(j);
    return kernel_gradient_factor(d.norm(), h) * d;
  }
  // M_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij.
  Eigen::Matrix3d moment(std::size_t i) const {
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    for (auto k = list.offset[i]; k < list.offset[i + 1]; ++k) {
      const auto j = static_cast<std::size_t>(list.index[k]);
      m += (at(j) - at(i)) * grad_w(i, j).transpose();
    }
    return m;
  }
  // sum_j V_j (f_j - f_i) C grad_i W_ij for f = a.x: C = I is the plain SPH gradient,
  // C = M_i^-T the renormalised one.
  Eigen::Vector3d gradient(std::size_t i, const Eigen::Vector3d& a, const Eigen::Matrix3d& c) const {
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (auto k = list.offset[i]; k < list.offset[i + 1]; ++k) {
      const auto j = static_cast<std::size_t>(list.index[k]);
      g += (a.dot(at(j)) - a.dot(at(i))) * (c * grad_w(i, j));
    }
    return g;
  }
  bool interior(std::size_t i) const {  // the whole support inside the block
    const double margin = kSupport * h;
    for (double c : {x[i], y[i], z[i]})
      if (c < margin || c > (n - 1) - margin) return false;
    return true;
  }
};

TEST(SphKernel, PlainGradientOfALinearFieldIsTheLatticeMomentTimesItsSlope) {
  const LatticeBlock block(10, 1.2);
  const Eigen::Vector3d a(0.3, -1.1, 0.7);
  int interior = 0;
  for (std::size_t i = 0; i < block.x.size(); ++i) {
    if (!block.interior(i)) continue;
    ++interior;
    EXPECT_EQ(block.list.count(i), 56u);  // the 57-point stencil less the point itself
    const Eigen::Matrix3d m = block.moment(i);
    // Cubic symmetry makes the moment isotropic: m I.
    EXPECT_NEAR((m - m(0, 0) * Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-14);
    EXPECT_NEAR(m(0, 0), 0.98169, 1e-5);
    const Eigen::Vector3d g = block.gradient(i, a, Eigen::Matrix3d::Identity());
    EXPECT_LT((g - a).norm(), 0.025 * a.norm());
    EXPECT_NEAR((g - m(0, 0) * a).norm(), 0.0, 1e-13);
    if (interior == 1) std::printf("interior lattice moment at h = 1.2: %.10f I\n", m(0, 0));
  }
  EXPECT_EQ(interior, 4 * 4 * 4);  // coordinates 3 .. 6 lie 2.4 or more from the faces at 0 and 9
}

TEST(SphKernel, RenormalisedGradientOfALinearFieldIsExactEverywhere) {
  const LatticeBlock block(10, 1.2);
  const Eigen::Vector3d a(0.3, -1.1, 0.7);
  double worst_plain = 0.0;
  for (std::size_t i = 0; i < block.x.size(); ++i) {
    const Eigen::Matrix3d m = block.moment(i);
    const Eigen::Vector3d g = block.gradient(i, a, m.inverse().transpose());
    EXPECT_LT((g - a).norm(), 1e-12 * a.norm()) << "particle " << i << " at " << block.at(i).transpose();
    worst_plain = std::max(worst_plain, (block.gradient(i, a, Eigen::Matrix3d::Identity()) - a).norm() / a.norm());
  }
  // The correction is doing work: at faces and corners the plain gradient is far off.
  EXPECT_GT(worst_plain, 0.3);
}

}  // namespace
}  // namespace crater::sph
