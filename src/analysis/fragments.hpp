#pragma once
// Fragments: connected groups of particles. Two particles are connected when closer than the
// link distance (1.5 x the particle spacing by default: a lattice's face and edge neighbours
// (1, 1.41 spacings) stay together, a crack one spacing wide separates); a group that holds
// an anchored particle (tied to the hexahedra) is the plate, or, with no anchor at all, the
// heaviest group is. Every other group is a fragment. Deterministic: groups are found in
// particle order through a cell grid and union-find.
#include <array>
#include <cstdint>
#include <vector>

namespace crater::analysis {

struct Fragment {
  std::size_t particles = 0;
  double mass = 0, volume = 0;
  double extent = 0;               // largest side of its bounding box
  double equivalent_diameter = 0;  // (6 V / pi)^(1/3)
  std::array<double, 3> centre{};
};

struct FragmentResult {
  std::vector<Fragment> fragments;  // heaviest first
  double plate_mass = 0;
  std::size_t plate_particles = 0;
};

// x: positions; mass and volume per particle; anchored: 1 where a particle holds the plate.
FragmentResult find_fragments(const std::vector<std::array<double, 3>>& x, const std::vector<double>& mass,
                              const std::vector<double>& volume, const std::vector<std::uint8_t>& anchored, double link);

// A plug: a fragment at least half the projectile's mass whose centre is beyond the rear face
// (its depth along the unit flight direction `dir`, from the impact face at x.dir = front, is
// more than the thickness). The shot then counts as perforated even if the projectile is not.
bool plug_through(const FragmentResult& r, const std::array<double, 3>& dir, double front, double thickness,
                  double projectile_mass);

}  // namespace crater::analysis
