#include "fem/hex_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace crater::fem {

namespace {
// Reference coordinates of the nodes in LS-DYNA order.
constexpr double kXi[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                              {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};


// det J and the position at reference point (r, s, t).
double jacobian(const HexNodes& x, double r, double s, double t, Vec3& pos) {
  double j[3][3] = {};
  pos = {0, 0, 0};
  for (int a = 0; a < 8; ++a) {
    const double xr = kXi[a][0], xs = kXi[a][1], xt = kXi[a][2];
    const double n = 0.125 * (1 + xr * r) * (1 + xs * s) * (1 + xt * t);
    const double dn[3] = {0.125 * xr * (1 + xs * s) * (1 + xt * t), 0.125 * xs * (1 + xr * r) * (1 + xt * t),
                          0.125 * xt * (1 + xr * r) * (1 + xs * s)};
    for (int i = 0; i < 3; ++i) {
      pos[static_cast<std::size_t>(i)] += n * x[static_cast<std::size_t>(a)][static_cast<std::size_t>(i)];
      for (int k = 0; k < 3; ++k) j[k][i] += dn[k] * x[static_cast<std::size_t>(a)][static_cast<std::size_t>(i)];
    }
  }
  return j[0][0] * (j[1][1] * j[2][2] - j[1][2] * j[2][1]) - j[0][1] * (j[1][0] * j[2][2] - j[1][2] * j[2][0]) +
         j[0][2] * (j[1][0] * j[2][1] - j[1][1] * j[2][0]);
}
}  // namespace

HexMeasures measure_hex(const HexNodes& x) {
  HexMeasures m;
  const double g = 1.0 / std::sqrt(3.0);
  Vec3 pos;
  for (int q = 0; q < 8; ++q) {
    const double d = jacobian(x, kXi[q][0] * g, kXi[q][1] * g, kXi[q][2] * g, pos);
    m.volume += d;  // Gauss weights are 1
    for (std::size_t i = 0; i < 3; ++i) m.centroid[i] += d * pos[i];
  }
  if (m.volume != 0)
    for (auto& c : m.centroid) c /= m.volume;
  return m;
}

HexMoments hex_moments(const HexNodes& x) {
  HexMoments m;
  const double g[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)}, w[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  Vec3 pos;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        const double d = w[i] * w[j] * w[k] * jacobian(x, g[i], g[j], g[k], pos);
        m.volume += d;
        for (std::size_t a = 0; a < 3; ++a) {
          m.first[a] += d * pos[a];
          for (std::size_t b = 0; b < 3; ++b) m.second[a][b] += d * pos[a] * pos[b];
        }
      }
  return m;
}

double min_scaled_jacobian(const HexNodes& x) {
  // The three neighbours of each corner, ordered so that a right-handed cube gives +1.
  constexpr int kAdj[8][3] = {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}};
  double q = 1.0;
  for (std::size_t a = 0; a < 8; ++a) {
    Vec3 e[3];
    double len = 1.0;
    for (std::size_t k = 0; k < 3; ++k) {
      const auto& b = x[static_cast<std::size_t>(kAdj[a][k])];
      e[k] = {b[0] - x[a][0], b[1] - x[a][1], b[2] - x[a][2]};
      len *= std::sqrt(e[k][0] * e[k][0] + e[k][1] * e[k][1] + e[k][2] * e[k][2]);
    }
    const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) - e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                       e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    q = std::min(q, len > 0 ? det / len : -1.0);
  }
  return q;
}

}  // namespace crater::fem
