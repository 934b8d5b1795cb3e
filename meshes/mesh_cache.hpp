#pragma once
// Meshes are cached by their parameters. A mesh's file name carries the kind, the parameters
// that differ from their defaults and a hash of the whole parameter set:
//   plate_8c1d2e3f.k                     the default quarter plate
//   plate_dx=0.5_sym=full_1a2b3c4d.k     a full plate with 0.5 mm particles
// so the name alone says how to make the file. A deck that builds the name from its
// *PARAMETERs ("plate_dx=&SPACING.k") cannot compute the hash: a name without it is a cache
// name too when it spells at least one NAME=VALUE, and such a file is current when the
// parameters its header records are the name's. `crater mesh` writes files under these names; a
// deck may *INCLUDE such a name before the file exists, and reading the deck (crater run,
// crater check) generates it beside the including file. A cached file records the generator
// version that wrote it and is made again when the generator has changed since.
#include <optional>
#include <string>

#include "meshes/mesh_kind.hpp"

namespace crater::meshes {

// Bumped whenever a generator's output for the same parameters changes.
inline constexpr int kMeshGeneratorVersion = 1;

// The hash of a parameter set: 8 hex digits of FNV-1a over "kind:canonical".
std::string parameter_hash(const MeshKind& kind, const MeshParams& p);

// Throws std::invalid_argument for a parameter set that has no cache name (an imported file:
// its content, not its name, is what the mesh depends on).
std::string cache_file_name(const MeshKind& kind, const MeshParams& p);

struct CacheName {
  const MeshKind* kind = nullptr;
  MeshParams params;
  std::string hash;  // as written in the name
};
// The kind and parameters a file name spells, or nothing when it is not a cache name (wrong
// shape or unknown kind). Throws std::invalid_argument when it looks like one but a field is
// wrong (unknown parameter, bad value).
std::optional<CacheName> parse_cache_name(const std::string& file_name);

// Generates the mesh into `path` (and the summary beside it, .json for .k), with a header that
// records the command line that makes it again. Returns what was generated.
GeneratedMesh generate_mesh_file(const MeshKind& kind, const MeshParams& p, const std::string& path);

// The command line that makes this mesh: "crater mesh plate --dx 0.5".
std::string mesh_command(const MeshKind& kind, const MeshParams& p);

// The *INCLUDE provider: true when `path` is a cache name (then `error` is empty when the file
// is there and current, having been generated if it was not); false for any other name.
bool provide_cached_mesh(const std::string& path, std::string& error);

}  // namespace crater::meshes
