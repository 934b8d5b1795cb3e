#pragma once
// The plate's block layout, before any meshing: where the blocks break along x and y, how many
// hexahedra each block edge gets and with what progression, and the particle lattice of the
// core. Pure arithmetic on the parameters, so the counts can be checked without gmsh; every
// contradiction in the parameters is found here.
#include <array>
#include <vector>

#include "meshes/mesh_kind.hpp"

namespace crater::meshes {

struct Interval {
  double lo = 0, hi = 0;
  bool core = false;              // the core's span (uniform divisions)
  bool outward_negative = false;  // an outer interval on the negative side: it grows toward lo
  int divisions = 1;
  double ratio = 1;               // size ratio of neighbouring elements, growing away from the core
};

struct PlateAxis {
  std::vector<double> breaks;       // ascending
  std::vector<Interval> intervals;  // between consecutive breaks
  bool symmetric = false;           // the model stops at 0 (a symmetry plane)
};

struct PlateLayout {
  PlateAxis x, y;
  std::array<double, 2> full{};          // Lx, Ly of the whole plate
  double thickness = 0;
  int z_divisions = 1;                   // hex layers through the thickness
  double hex_at_core = 0;                // the first outer element, at the core boundary
  std::array<double, 2> core_half{};     // half the core's side (x, y)
  std::array<double, 2> core_side{};     // the core's extent in the model
  std::array<double, 2> core_lo{};       // its low corner in the model
  std::array<long, 3> core_cells{};      // particle cells along x, y, z
  std::array<double, 2> model_extent{};  // the model's extent in x, y
  double tie_search = 0;                 // search distance that binds the outer particle layer
};

// Throws std::invalid_argument naming the parameter: a core as large as the plate, a spacing
// that does not divide the core or the thickness, ...
PlateLayout plate_layout(const MeshParams& p);

// The outward grading of an interval of `length` starting at element size h, growing by at
// most `ratio`: the fewest elements that reach, and the exact ratio that makes the first one h.
void outward_grading(double length, double h, double ratio, int& divisions, double& exact_ratio);

}  // namespace crater::meshes
