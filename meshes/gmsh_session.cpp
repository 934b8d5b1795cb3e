#include "meshes/gmsh_session.hpp"

#include <gmsh.h>

#include <atomic>
#include <stdexcept>
#include <unordered_map>

#include "fem/hex_geometry.hpp"

namespace crater::meshes {
namespace {
std::atomic<bool> g_open{false};
}

GmshSession::GmshSession(const std::string& model_name) {
  if (g_open.exchange(true)) throw std::logic_error("a gmsh session is already open");
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("General.Verbosity", 2);
  gmsh::option::setNumber("General.NumThreads", 1);
  gmsh::option::setNumber("Mesh.MaxNumThreads1D", 1);
  gmsh::option::setNumber("Mesh.MaxNumThreads2D", 1);
  gmsh::option::setNumber("Mesh.MaxNumThreads3D", 1);
  gmsh::logger::start();
  gmsh::model::add(model_name);
}

GmshSession::~GmshSession() {
  try {
    gmsh::logger::stop();
    gmsh::finalize();
  } catch (...) {
  }
  g_open = false;
}

std::string gmsh_last_error() {
  std::string e;
  try {
    gmsh::logger::getLastError(e);
  } catch (...) {
  }
  return e;
}

HexMesh hexes_of_model() {
  std::vector<std::size_t> tags;
  std::vector<double> coord, param;
  gmsh::model::mesh::getNodes(tags, coord, param, -1, -1, false, false);
  std::unordered_map<std::size_t, std::size_t> where;
  where.reserve(tags.size());
  for (std::size_t i = 0; i < tags.size(); ++i) where[tags[i]] = i;

  std::vector<std::size_t> elements, nodes;
  gmsh::model::mesh::getElementsByType(5, elements, nodes);
  HexMesh m;
  std::unordered_map<std::size_t, std::int32_t> dense;
  for (std::size_t e = 0; e < elements.size(); ++e) {
    std::array<std::int32_t, 8> h{};
    fem::HexNodes x{};
    for (std::size_t a = 0; a < 8; ++a) {
      const std::size_t tag = nodes[8 * e + a];
      auto [it, fresh] = dense.emplace(tag, static_cast<std::int32_t>(m.nodes.size()));
      if (fresh) {
        const std::size_t i = where.at(tag);
        m.nodes.push_back({coord[3 * i], coord[3 * i + 1], coord[3 * i + 2]});
      }
      h[a] = it->second;
      x[a] = m.nodes[static_cast<std::size_t>(h[a])];
    }
    if (fem::measure_hex(x).volume < 0)
      for (std::size_t a = 0; a < 4; ++a) std::swap(h[a], h[a + 4]);
    m.hexes.push_back(h);
  }
  return m;
}

}  // namespace crater::meshes
