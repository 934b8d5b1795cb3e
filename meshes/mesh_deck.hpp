#pragma once
// What a generator produces: the keyword content of one include file (nodes, hexahedra,
// particles, sets, symmetry and constraint cards, part stubs), in deck ids, and the writer that
// puts it on disk in LS-DYNA's fixed columns (*NODE i8,3e16; *ELEMENT_SOLID ten i8 fields on
// one card; *ELEMENT_SPH i8,i8,e16). Generators fill it; nothing here knows a shape.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace crater::meshes {

using Vec3 = std::array<double, 3>;

struct MeshNode {
  std::int64_t id = 0;
  Vec3 x{};
};

struct MeshHex {
  std::int64_t id = 0, part = 0;
  std::array<std::int64_t, 8> nodes{};  // deck node ids, LS-DYNA order
};

struct MeshParticle {
  std::int64_t node = 0, part = 0;  // *ELEMENT_SPH: the particle is node `node`
  double mass = 0;
};

struct MeshNodeSet {
  std::int64_t id = 0;
  std::string title;  // written as *SET_NODE_LIST_TITLE
  std::vector<std::int64_t> nodes;
};

struct MeshSegmentSet {
  std::int64_t id = 0;
  std::string title;
  std::vector<std::array<std::int64_t, 4>> segments;
};

struct MeshSpc {
  std::int64_t set = 0;
  bool dof[3] = {false, false, false};
  std::string comment;
};

// *BOUNDARY_SPH_SYMMETRY_PLANE: a point on the plane (tail) and the normal's head, into the body.
struct MeshSymmetryPlane {
  Vec3 tail{}, head{};
};

struct MeshPart {
  std::int64_t id = 0, section = 0, material = 0, eos = 0, hourglass = 0;
  std::string title;
};

struct MeshDeck {
  std::vector<std::string> header;  // '$' comment lines at the top (without the '$')
  std::vector<MeshPart> parts;
  std::vector<MeshNode> nodes;
  std::vector<MeshHex> hexes;
  std::vector<MeshParticle> particles;
  std::vector<MeshNodeSet> node_sets;
  std::vector<MeshSegmentSet> segment_sets;
  std::vector<MeshSpc> spcs;
  std::vector<MeshSymmetryPlane> symmetry_planes;
};

// Writes `deck` as one keyword file (*KEYWORD ... *END). Throws std::runtime_error naming the
// path when it cannot be written. The file is written beside its name and renamed into place,
// so that a reader never sees half a mesh.
void write_include(const MeshDeck& deck, const std::string& path);

}  // namespace crater::meshes
