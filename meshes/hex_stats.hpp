#pragma once
// What a generator reports of its hexahedra and checks before it writes them: volume and mass
// moments (exact for trilinear elements), the smallest scaled Jacobian, and the smallest
// element time step as LS-DYNA computes it for a one-point solid (volume over the largest face
// area, over the wave speed).
#include <array>
#include <cstddef>

#include "meshes/gmsh_session.hpp"

namespace crater::meshes {

struct HexStats {
  double volume = 0;
  std::array<double, 3> first{};                // integral of x over the mesh
  std::array<std::array<double, 3>, 3> second{}; // integral of x_i x_j
  double min_quality = 1;                       // smallest corner scaled Jacobian
  std::size_t worst = 0;                        // the element it belongs to
  std::size_t nonpositive = 0;                  // elements with a corner at or below 0
  double min_length = 0;                        // smallest volume / largest face area
  std::size_t shortest = 0;
  double min_edge = 0, max_edge = 0;
};

HexStats hex_stats(const HexMesh& m);

// The P-wave speed LS-DYNA's solid time step uses: sqrt(E (1 - nu) / ((1 + nu)(1 - 2 nu) rho)).
double p_wave_speed(double e, double nu, double rho);

// The inertia tensor about the centre of mass of a body of density rho from its moments.
std::array<std::array<double, 3>, 3> inertia_about_centre(double rho, double volume, const std::array<double, 3>& first,
                                                          const std::array<std::array<double, 3>, 3>& second);

}  // namespace crater::meshes
