#pragma once
// Projectiles read from a file: any closed body gmsh reads (a STEP solid through OpenCASCADE, or
// a closed STL surface), meshed by gmsh in tetrahedra and, for a hexahedral projectile, split
// into hexahedra (four to a tetrahedron, Mesh.SubdivisionAlgorithm 2). The body is placed as the
// analytic ones are: its centre of mass on the z axis, tilted by the yaw about y through that
// centre, its lowest point on z = gap.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "meshes/gmsh_session.hpp"
#include "meshes/projectile_shapes.hpp"

namespace crater::meshes {

enum class Symmetry { full, half, quarter };

struct FileBodyRequest {
  std::string path;
  double scale = 1;    // file coordinates times scale = mm
  double yaw = 0;      // degrees about y
  double gap = 0;      // lowest point of the placed body
  Symmetry sym = Symmetry::full;
  bool hexes = true;   // false: only the tetrahedra (the particles' inside test)
  int n = 0;           // cells across the body's smallest extent (hexes) ...
  double dx = 0;       // ... or the particle spacing the tetrahedra must resolve
};

struct FileBody {
  HexMesh hex;                                     // placed hexahedra of the model (hexes)
  std::vector<std::array<double, 3>> tet_nodes;    // placed tetrahedra of the model
  std::vector<std::array<std::int32_t, 4>> tets;
  double model_volume = 0;                         // of the model's part of the body, CAD or mesh
  double full_volume = 0;                          // of the whole body
  std::array<double, 3> centroid{};                // of the whole body, placed
  std::optional<Mat3> unit_inertia;                // the whole body's, about its centroid, rho = 1 (CAD)
  double lowest = 0, highest = 0;                  // z extent of the placed body
  std::array<double, 3> extent{};                  // bounding box sizes of the body before yaw
  std::string format;                              // "STEP", "STL", ...
  std::vector<std::string> warnings;
};

// Throws std::runtime_error naming the file when gmsh cannot read it or it holds no closed
// body; std::invalid_argument for a request the file cannot meet (an STL with symmetry).
FileBody file_body(const FileBodyRequest& r);

// Whether p lies in one of the tetrahedra (a bucket grid over them; points on a shared face
// count once), for the particles of a body read from a file.
class TetLocator {
 public:
  TetLocator(const std::vector<std::array<double, 3>>& nodes, const std::vector<std::array<std::int32_t, 4>>& tets);
  bool contains(const std::array<double, 3>& p) const;

 private:
  const std::vector<std::array<double, 3>>& nodes_;
  const std::vector<std::array<std::int32_t, 4>>& tets_;
  std::array<double, 3> lo_{}, cell_{};
  std::array<int, 3> n_{};
  std::vector<std::vector<std::int32_t>> buckets_;
};

}  // namespace crater::meshes
