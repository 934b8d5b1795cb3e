#pragma once
// The fields the SPH operators read for every point of a neighbour loop: the real particles
// (gathered from the node store and the particle state each pass) followed by the symmetry
// ghosts. Structure of arrays, one vector per named field.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace crater::sph {

struct Points {
  std::size_t n = 0;      // real particles and ghosts
  std::size_t n_real = 0;
  std::vector<double> x, y, z, vx, vy, vz;
  std::vector<double> h, rho, mass, c;
  std::vector<double> stress;  // 6 per point, Voigt (xx, yy, zz, xy, yz, zx)
  std::vector<double> minv;    // 9 per point: the inverse of the renormalisation moment M (renormalised forms only)
  std::vector<std::uint8_t> active;  // takes part in the sums
  std::vector<std::int32_t> part;    // for CONT = 1, which keeps parts apart

  bool renormalized = false;   // whether minv is kept

  void resize(std::size_t count) {
    n = count;
    for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &h, &rho, &mass, &c}) v->resize(count);
    stress.resize(6 * count);
    if (renormalized) minv.resize(9 * count);
    active.resize(count);
    part.resize(count);
  }
};

// Read-only pointers to the fields, for the pair loops to unpack in one line:
//   const auto [X, Y, Z, VX, VY, VZ, H, MS, C, R, A, P] = view(pts);
struct PointView {
  const double *x, *y, *z, *vx, *vy, *vz, *h, *mass, *c, *rho;
  const std::uint8_t* active;
  const std::int32_t* part;
};

inline PointView view(const Points& p) {
  return {p.x.data(),  p.y.data(), p.z.data(),   p.vx.data(),     p.vy.data(),  p.vz.data(),
          p.h.data(),  p.mass.data(), p.c.data(), p.rho.data(), p.active.data(), p.part.data()};
}

}  // namespace crater::sph
