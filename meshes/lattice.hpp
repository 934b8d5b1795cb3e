#pragma once
// Regular particle lattices: points at the centres of cubic cells, and the seeded random
// offsets of the particle-regularity studies (Husek et al., seed 002). The generator is
// SplitMix64 with its own mapping to [0, 1): the standard library's distributions are not the
// same on every platform, and a seed must give the same lattice everywhere.
#include <array>
#include <cstdint>
#include <vector>

namespace crater::meshes {

class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : s_(seed) {}
  std::uint64_t next();
  double uniform();  // [0, 1), 53 bits
 private:
  std::uint64_t s_;
};

// Moves each point by an offset uniform in [-fraction dx, fraction dx] on each axis, in point
// order from `seed`. fraction < 0.5 keeps every point inside its own cell.
void perturb_lattice(std::vector<std::array<double, 3>>& points, double dx, double fraction, std::uint64_t seed);

// The number of cells of size dx in `length`, when dx divides it (to 1e-9 relative); -1 if not.
long cells_in(double length, double dx);

}  // namespace crater::meshes
