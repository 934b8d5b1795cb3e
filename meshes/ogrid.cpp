#include "meshes/ogrid.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <stdexcept>
#include <string>

#include "fem/hex_geometry.hpp"

namespace crater::meshes {
namespace {

using V3 = std::array<double, 3>;

// The core's half side as a share of the radius, and how far its faces bulge toward a sphere
// (0: a flat cube; 1: the core's boundary on the sphere through its face centres). A bulging
// core opens the 90-degree corners where three shell blocks meet: the worst scaled Jacobian of
// the default sphere (n 32) goes from 0.58 (flat) to 0.72 (0.66 at 0.7), the cylinder from 0.71 to 0.86.
constexpr double kCore = 0.5;
constexpr double kBulge = 0.5;

double norm(const V3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// The core at reference point u in [-1, 1]^d (d = 2 or 3: the third component 0), scaled by c.
V3 core_point(const V3& u, double c) {
  const double s = std::max({std::fabs(u[0]), std::fabs(u[1]), std::fabs(u[2])}), r = norm(u);
  V3 p{};
  for (std::size_t i = 0; i < 3; ++i) p[i] = c * ((1 - kBulge) * u[i] + (r > 0 ? kBulge * s * u[i] / r : 0.0));
  return p;
}

// The surface point for a point u on the core's boundary: equal angles between the surface
// nodes (tan(pi/4 u) per component), so the surface cells are alike across each block.
V3 surface_point(const V3& u, double radius) {
  V3 w{};
  for (std::size_t i = 0; i < 3; ++i) w[i] = std::tan(std::numbers::pi / 4 * u[i]);
  const double n = norm(w);
  for (auto& c : w) c *= radius / n;
  return w;
}

// Shell layer l of ns between the core boundary and the surface.
V3 shell_point(const V3& u, int l, int ns, double radius) {
  const V3 a = core_point(u, kCore * radius), b = surface_point(u, radius);
  const double t = static_cast<double>(l) / ns;
  return {(1 - t) * a[0] + t * b[0], (1 - t) * a[1] + t * b[1], (1 - t) * a[2] + t * b[2]};
}

// Nodes by their index-space key, numbered in order of first use.
class Builder {
 public:
  template <class F>
  std::int32_t node(const std::array<int, 5>& key, F&& position) {
    auto [it, fresh] = index_.emplace(key, static_cast<std::int32_t>(mesh.nodes.size()));
    if (fresh) mesh.nodes.push_back(position());
    return it->second;
  }
  // Corners in the order (0,0,0) (1,0,0) (1,1,0) (0,1,0) then the same at 1 in the third index:
  // LS-DYNA's order when the index frame is right-handed; mirrored otherwise.
  void hex(std::array<std::int32_t, 8> h) {
    fem::HexNodes x{};
    for (std::size_t a = 0; a < 8; ++a) x[a] = mesh.nodes[static_cast<std::size_t>(h[a])];
    if (fem::measure_hex(x).volume < 0)
      for (std::size_t a = 0; a < 4; ++a) std::swap(h[a], h[a + 4]);
    mesh.hexes.push_back(h);
  }
  HexMesh mesh;

 private:
  std::map<std::array<int, 5>, std::int32_t> index_;
};

constexpr int kCorner[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

}  // namespace

OgridDivisions ogrid_divisions(int n) {
  if (n < 4 || n % 2) throw std::invalid_argument("--n " + std::to_string(n) + ": needs an even number of cells across, at least 4");
  // Core cell 2 kCore R / m, surface cell (pi/2) R / m, shell cell (1 - kCore) R / ns: the shell
  // cell at the geometric mean of the other two gives n = m (1 + 2 (1 - kCore) / sqrt(pi kCore)).
  const double ratio = 1 + 2 * (1 - kCore) / std::sqrt(std::numbers::pi * kCore);
  int m = 2 * static_cast<int>(std::lround(n / ratio / 2));
  m = std::max(2, std::min(m, n - 2));
  return {m, (n - m) / 2};
}

HexMesh ogrid_sphere(double radius, const OgridDivisions& d) {
  const int h = d.core / 2, ns = d.shell;
  Builder b;
  auto u_of = [&](int i, int j, int k) { return V3{double(i) / h, double(j) / h, double(k) / h}; };
  auto core = [&](int i, int j, int k) {
    return b.node({i, j, k, 0, 0}, [&] { return core_point(u_of(i, j, k), kCore * radius); });
  };
  for (int k = -h; k < h; ++k)
    for (int j = -h; j < h; ++j)
      for (int i = -h; i < h; ++i) {
        std::array<std::int32_t, 8> e{};
        for (std::size_t a = 0; a < 8; ++a) e[a] = core(i + kCorner[a][0], j + kCorner[a][1], k + kCorner[a][2]);
        b.hex(e);
      }
  // Six shell blocks: the face whose axis is `ax` at side `sg`, cells (p, q) across it.
  for (int ax = 0; ax < 3; ++ax)
    for (int sg = -1; sg <= 1; sg += 2)
      for (int l = 0; l < ns; ++l)
        for (int q = -h; q < h; ++q)
          for (int p = -h; p < h; ++p) {
            std::array<std::int32_t, 8> e{};
            for (std::size_t a = 0; a < 8; ++a) {
              int ijk[3] = {0, 0, 0};
              ijk[ax] = sg * h;
              ijk[(ax + 1) % 3] = p + kCorner[a][0];
              ijk[(ax + 2) % 3] = q + kCorner[a][1];
              const int layer = l + kCorner[a][2];
              if (layer == 0) e[a] = core(ijk[0], ijk[1], ijk[2]);
              else
                e[a] = b.node({ijk[0], ijk[1], ijk[2], layer, 0},
                              [&] { return shell_point(u_of(ijk[0], ijk[1], ijk[2]), layer, ns, radius); });
            }
            b.hex(e);
          }
  return std::move(b.mesh);
}

HexMesh butterfly_cylinder(double radius, double length, const OgridDivisions& d, int layers) {
  const int h = d.core / 2, ns = d.shell;
  Builder b;
  auto z_of = [&](int k) { return length * k / layers; };
  // A cross-section node (i, j, shell layer l) at axial layer k.
  auto node = [&](int i, int j, int l, int k) {
    return b.node({i, j, l, k, 0}, [&] {
      const V3 u{double(i) / h, double(j) / h, 0.0};
      V3 p = l == 0 ? core_point(u, kCore * radius) : shell_point(u, l, ns, radius);
      p[2] = z_of(k);
      return p;
    });
  };
  for (int k = 0; k < layers; ++k) {
    for (int j = -h; j < h; ++j)
      for (int i = -h; i < h; ++i) {
        std::array<std::int32_t, 8> e{};
        for (std::size_t a = 0; a < 8; ++a) e[a] = node(i + kCorner[a][0], j + kCorner[a][1], 0, k + kCorner[a][2]);
        b.hex(e);
      }
    // Four blocks: the side whose axis is `ax` (0: x, 1: y) at `sg`, cells p along it.
    for (int ax = 0; ax < 2; ++ax)
      for (int sg = -1; sg <= 1; sg += 2)
        for (int l = 0; l < ns; ++l)
          for (int p = -h; p < h; ++p) {
            std::array<std::int32_t, 8> e{};
            for (std::size_t a = 0; a < 8; ++a) {
              int ij[2] = {0, 0};
              ij[ax] = sg * h;
              ij[1 - ax] = p + kCorner[a][0];
              const int layer = l + kCorner[a][1];
              e[a] = node(ij[0], ij[1], layer, k + kCorner[a][2]);
            }
            b.hex(e);
          }
  }
  return std::move(b.mesh);
}

}  // namespace crater::meshes
