#pragma once
// Structured hexahedral meshes of round bodies, built directly (no gmsh): the O-grid sphere (a
// cube core and six shell blocks that carry it out to the sphere) and the butterfly cylinder
// (a square core and four blocks in the cross-section, extruded along z). Built in index space,
// so the planes x = 0 and y = 0 are grid planes (the core has an even number of cells a side)
// and a half or quarter model is an exact subset of the full mesh.
#include "meshes/gmsh_session.hpp"

namespace crater::meshes {

// How many cells the core takes a side and how many layers the shell, for n cells across the
// diameter (n = core + 2 shell); n even, at least 4. The split keeps the shell's radial cells
// near the mean of the core's and the surface's tangential cells.
struct OgridDivisions {
  int core = 0, shell = 0;
};
OgridDivisions ogrid_divisions(int n);

// The sphere of `radius` centred on the origin.
HexMesh ogrid_sphere(double radius, const OgridDivisions& d);

// The cylinder of `radius` about the z axis over 0 <= z <= length, `layers` cells along z.
HexMesh butterfly_cylinder(double radius, double length, const OgridDivisions& d, int layers);

}  // namespace crater::meshes
