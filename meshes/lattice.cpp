#include "meshes/lattice.hpp"

#include <cmath>

namespace crater::meshes {

std::uint64_t SplitMix64::next() {
  std::uint64_t z = (s_ += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double SplitMix64::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

void perturb_lattice(std::vector<std::array<double, 3>>& points, double dx, double fraction, std::uint64_t seed) {
  if (fraction <= 0) return;
  SplitMix64 r(seed);
  for (auto& p : points)
    for (auto& c : p) c += (2 * r.uniform() - 1) * fraction * dx;
}

long cells_in(double length, double dx) {
  if (!(dx > 0) || !(length > 0)) return -1;
  const double n = std::round(length / dx);
  if (n < 1 || std::fabs(n * dx - length) > 1e-9 * length) return -1;
  return static_cast<long>(n);
}

}  // namespace crater::meshes
