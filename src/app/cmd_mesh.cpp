// `crater mesh KIND [--NAME VALUE]... [--out DIR | -o FILE] [--name-only]`: builds a mesh from
// its parameters (meshes/: plates with an SPH core, projectiles) and writes it as an include
// deck with a JSON summary beside it. Without -o the file takes its cache name
// (meshes/mesh_cache.hpp), the name a deck can *INCLUDE to have the mesh made on first use.
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "app/command.hpp"
#include "meshes/mesh_cache.hpp"

namespace crater::app {
namespace {

constexpr const char* kUsage =
    "mesh KIND [--NAME VALUE]... [--out DIR | -o FILE] [--name-only]\n"
    "  KIND: plate or projectile; `crater mesh KIND --help` lists its parameters and defaults.\n"
    "  Writes DIR/<cache name>.k (DIR default .) or FILE, and the summary beside it (.json);\n"
    "  --name-only prints the cache name and writes nothing";

int usage(const std::string& why) {
  std::fprintf(stderr, "crater mesh: %s\nusage: crater %s\n", why.c_str(), kUsage);
  return kExitUsage;
}

void print_help(const meshes::MeshKind& k) {
  std::printf("crater mesh %s: %s\n\nparameters (--NAME VALUE):\n", k.name.c_str(), k.summary.c_str());
  for (const auto& p : k.params) {
    std::string def = p.fallback;
    if (p.type == meshes::ParamType::choice) {
      std::string all;
      for (const auto& c : p.choices) all += (all.empty() ? "" : "|") + c;
      def += "; " + all;
    }
    std::printf("  --%-10s %s (default %s)\n", p.name.c_str(), p.help.c_str(), def.c_str());
  }
}

int run(const std::vector<std::string>& args) {
  if (args.empty()) return usage("which mesh? (plate or projectile)");
  const meshes::MeshKind* kind = meshes::find_mesh_kind(args[0]);
  if (!kind) return usage("unknown mesh kind '" + args[0] + "'");
  meshes::MeshParams params(kind->params);
  std::string out_dir = ".", out_file;
  bool name_only = false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      print_help(*kind);
      return kExitOk;
    }
    if (a == "--name-only") {
      name_only = true;
      continue;
    }
    std::string name = a, value;
    const bool has_eq = a.find('=') != std::string::npos;
    if (has_eq) name = a.substr(0, a.find('=')), value = a.substr(a.find('=') + 1);
    if (name.rfind("--", 0) != 0 && name != "-o") return usage("unexpected argument '" + a + "'");
    if (!has_eq) {
      if (i + 1 >= args.size()) return usage(name + " needs a value");
      value = args[++i];
    }
    if (name == "--out") out_dir = value;
    else if (name == "-o") out_file = value;
    else {
      try {
        params.set(name.substr(2), value);
      } catch (const std::invalid_argument& e) {
        return usage(e.what());
      }
    }
  }
  std::string path = out_file;
  try {
    if (path.empty() || name_only) {
      const std::string name = meshes::cache_file_name(*kind, params);
      if (name_only) {
        std::printf("%s\n", name.c_str());
        return kExitOk;
      }
      path = (std::filesystem::path(out_dir) / name).string();
    }
  } catch (const std::invalid_argument& e) {
    return usage(e.what());
  }
  try {
    const auto g = meshes::generate_mesh_file(*kind, params, path);
    for (const auto& w : g.warnings) std::fprintf(stderr, "crater mesh: warning: %s\n", w.c_str());
    std::printf("%s\n%s\n", path.c_str(), g.summary.dump().c_str());
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "crater mesh %s: %s\n", kind->name.c_str(), e.what());
    return kExitUsage;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "crater mesh %s: %s\n", kind->name.c_str(), e.what());
    return kExitDeckError;
  }
  return kExitOk;
}

}  // namespace

CRATER_COMMAND("mesh", "build a plate with an SPH core or a projectile (gmsh) as an include deck", kUsage, run, true)

}  // namespace crater::app
