#pragma once
// gmsh holds one global model: a GmshSession opens it (quiet, one thread, so that the mesh is
// the same on every machine) and closes it on every path out, exceptions included. One session
// at a time: a second one throws.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace crater::meshes {

class GmshSession {
 public:
  explicit GmshSession(const std::string& model_name);
  ~GmshSession();
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;
};

// The hexahedra of the meshed model (gmsh's 8-node hexahedra, which number their nodes as
// LS-DYNA does), with the nodes they use, renumbered densely in order of first use. A
// hexahedron whose corners come out left-handed is mirrored (its faces 1-4 and 5-8 swapped).
struct HexMesh {
  std::vector<std::array<double, 3>> nodes;
  std::vector<std::array<std::int32_t, 8>> hexes;
};
HexMesh hexes_of_model();

// gmsh's last error message (gmsh::logger), for the exceptions that wrap its failures.
std::string gmsh_last_error();

}  // namespace crater::meshes
