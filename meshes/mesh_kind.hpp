#pragma once
// A mesh generator ("plate", "projectile") registers itself from its own file with one
// CRATER_MESH_KIND(...) line: its parameters (name, type, default, help) and the function that
// builds the mesh. The same parameter set serves `crater mesh KIND --name value ...` and the
// cache names a deck can *INCLUDE (mesh_cache.hpp), so a mesh is fully named by its parameters.
#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "meshes/mesh_deck.hpp"
#include "meshes/summary_json.hpp"

namespace crater::meshes {

enum class ParamType { real, integer, choice, reals3, path };

struct ParamSpec {
  std::string name;  // lower case, no '_' or '=' (they separate fields in cache names)
  ParamType type = ParamType::real;
  std::string fallback;  // default, in canonical text; "auto": the generator derives it
  std::string help;
  std::vector<std::string> choices;  // ParamType::choice
};

// Parameter values as canonical text: numbers reformatted (%.10g) so that "1", "1.0" and
// "1e0" name the same mesh.
class MeshParams {
 public:
  explicit MeshParams(const std::vector<ParamSpec>& specs);
  // Throws std::invalid_argument naming the parameter (unknown name, not a number, not a choice).
  void set(const std::string& name, const std::string& value);
  bool is_default(const std::string& name) const;
  bool is_auto(const std::string& name) const { return text(name) == "auto"; }

  double real(const std::string& name) const;
  std::int64_t integer(const std::string& name) const;
  std::array<double, 3> reals3(const std::string& name) const;
  const std::string& text(const std::string& name) const;

  // "name=value;..." over every parameter in spec order (defaults included): what the hash reads.
  std::string canonical() const;
  const std::vector<ParamSpec>& specs() const { return *specs_; }

 private:
  const ParamSpec& spec(const std::string& name) const;
  const std::vector<ParamSpec>* specs_;
  std::map<std::string, std::string> values_;
};

struct GeneratedMesh {
  MeshDeck deck;
  SummaryJson summary;  // counts, volumes, masses, time steps, checks: the JSON beside the deck
  std::vector<std::string> warnings;
};

struct MeshKind {
  std::string name;
  std::string summary;
  std::vector<ParamSpec> params;
  // Throws std::invalid_argument for parameters that contradict each other (a core larger than
  // the plate, a spacing that does not divide it, ...), std::runtime_error for a failed mesh.
  std::function<GeneratedMesh(const MeshParams&)> generate;
};

struct RegisterMeshKind {
  explicit RegisterMeshKind(MeshKind k);
};
const std::vector<MeshKind>& mesh_kinds();
const MeshKind* find_mesh_kind(const std::string& name);

}  // namespace crater::meshes

#define CRATER_MESH_CONCAT_(a, b) a##b
#define CRATER_MESH_CONCAT(a, b) CRATER_MESH_CONCAT_(a, b)
#define CRATER_MESH_KIND(...) \
  static const ::crater::meshes::RegisterMeshKind CRATER_MESH_CONCAT(crater_mesh_kind_, __LINE__){::crater::meshes::MeshKind{__VA_ARGS__}};
