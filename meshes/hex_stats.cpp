#include "meshes/hex_stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fem/hex8_kinematics.hpp"
#include "fem/hex_geometry.hpp"

namespace crater::meshes {

HexStats hex_stats(const HexMesh& m) {
  HexStats s;
  s.min_length = std::numeric_limits<double>::infinity();
  s.min_edge = std::numeric_limits<double>::infinity();
  constexpr int kEdges[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
  for (std::size_t e = 0; e < m.hexes.size(); ++e) {
    fem::HexNodes x{};
    double xt[3][8];
    for (std::size_t a = 0; a < 8; ++a) {
      x[a] = m.nodes[static_cast<std::size_t>(m.hexes[e][a])];
      for (std::size_t i = 0; i < 3; ++i) xt[i][a] = x[a][i];
    }
    const auto mo = fem::hex_moments(x);
    s.volume += mo.volume;
    for (std::size_t i = 0; i < 3; ++i) {
      s.first[i] += mo.first[i];
      for (std::size_t j = 0; j < 3; ++j) s.second[i][j] += mo.second[i][j];
    }
    const double q = fem::min_scaled_jacobian(x);
    if (q < s.min_quality || e == 0) s.min_quality = q, s.worst = e;
    if (q <= 0) ++s.nonpositive;
    fem::HexKinematics k{};
    fem::hex_kinematics(xt, k, false);
    const double len = fem::one_point_length(k);
    if (len < s.min_length) s.min_length = len, s.shortest = e;
    for (const auto& ed : kEdges) {
      const auto& p = x[static_cast<std::size_t>(ed[0])];
      const auto& r = x[static_cast<std::size_t>(ed[1])];
      const double l = std::sqrt((p[0] - r[0]) * (p[0] - r[0]) + (p[1] - r[1]) * (p[1] - r[1]) + (p[2] - r[2]) * (p[2] - r[2]));
      s.min_edge = std::min(s.min_edge, l), s.max_edge = std::max(s.max_edge, l);
    }
  }
  if (m.hexes.empty()) s.min_length = s.min_edge = 0;
  return s;
}

double p_wave_speed(double e, double nu, double rho) { return std::sqrt(e * (1 - nu) / ((1 + nu) * (1 - 2 * nu) * rho)); }

std::array<std::array<double, 3>, 3> inertia_about_centre(double rho, double volume, const std::array<double, 3>& first,
                                                          const std::array<std::array<double, 3>, 3>& second) {
  std::array<double, 3> c{};
  for (std::size_t i = 0; i < 3; ++i) c[i] = volume > 0 ? first[i] / volume : 0.0;
  // Second moments about the centre, then I = rho (tr(S) 1 - S).
  std::array<std::array<double, 3>, 3> sc{}, out{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) sc[i][j] = second[i][j] - volume * c[i] * c[j];
  const double tr = sc[0][0] + sc[1][1] + sc[2][2];
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) out[i][j] = rho * ((i == j ? tr : 0.0) - sc[i][j]);
  return out;
}

}  // namespace crater::meshes
