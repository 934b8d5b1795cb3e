#pragma once
// Geometry of the trilinear hexahedron (LS-DYNA node order: 1-4 one face, 5-8 the opposite
// face). The Jacobian determinant of a trilinear map is at most quadratic in each reference
// coordinate, so 2x2x2 Gauss quadrature gives the volume and the first moments exactly.
#include <array>

namespace crater::fem {

using Vec3 = std::array<double, 3>;
using HexNodes = std::array<Vec3, 8>;

struct HexMeasures {
  double volume = 0;
  Vec3 centroid{};
};

HexMeasures measure_hex(const HexNodes& x);

// Volume, first moments and second moments: 3x3x3 Gauss points, exact for the trilinear map
// (x x^T det J is at most quartic in each reference coordinate).
struct HexMoments {
  double volume = 0;
  Vec3 first{};                 // integral of x
  std::array<Vec3, 3> second{}; // integral of x_i x_j
};
HexMoments hex_moments(const HexNodes& x);

// The scaled Jacobian at each corner (det of the three edge vectors leaving it over the product
// of their lengths): 1 for a cube, <= 0 for an inverted or degenerate corner. The smallest of the
// eight is the usual hexahedron quality measure (Verdict's "scaled Jacobian").
double min_scaled_jacobian(const HexNodes& x);

}  // namespace crater::fem
