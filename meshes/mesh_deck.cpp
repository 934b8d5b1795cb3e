#include "meshes/mesh_deck.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <unistd.h>

#include "deck/number_text.hpp"

namespace crater::meshes {
namespace {

std::string i8(std::int64_t v) {
  char b[32];
  std::snprintf(b, sizeof b, "%8lld", static_cast<long long>(v));
  return b;
}
std::string i10(std::int64_t v) {
  char b[32];
  std::snprintf(b, sizeof b, "%10lld", static_cast<long long>(v));
  return b;
}
std::string f10(double v) {
  const std::string t = deck::card_number(v);
  return std::string(10 - t.size(), ' ') + t;
}

// Eight 10-column ids a card, as *SET_NODE_LIST and LS-PrePost write them.
void id_cards(std::ostream& o, const std::vector<std::int64_t>& ids) {
  for (std::size_t i = 0; i < ids.size(); ++i) o << i10(ids[i]) << ((i % 8 == 7 || i + 1 == ids.size()) ? "\n" : "");
}

void write(std::ostream& o, const MeshDeck& d) {
  o << "*KEYWORD\n";
  for (const auto& h : d.header) o << "$ " << h << "\n";
  for (const auto& p : d.parts) {
    o << "*PART\n" << p.title << "\n$#     pid     secid       mid     eosid      hgid\n"
      << i10(p.id) << i10(p.section) << i10(p.material) << i10(p.eos) << i10(p.hourglass) << "\n";
  }
  if (!d.nodes.empty()) {
    o << "*NODE\n$#   nid               x               y               z\n";
    for (const auto& n : d.nodes) o << i8(n.id) << deck::e16(n.x[0]) << deck::e16(n.x[1]) << deck::e16(n.x[2]) << "\n";
  }
  if (!d.hexes.empty()) {
    o << "*ELEMENT_SOLID\n$#   eid     pid      n1      n2      n3      n4      n5      n6      n7      n8\n";
    for (const auto& e : d.hexes) {
      o << i8(e.id) << i8(e.part);
      for (auto n : e.nodes) o << i8(n);
      o << "\n";
    }
  }
  if (!d.particles.empty()) {
    o << "*ELEMENT_SPH\n$#   nid     pid            mass\n";
    for (const auto& p : d.particles) o << i8(p.node) << i8(p.part) << deck::e16(p.mass) << "\n";
  }
  for (const auto& s : d.node_sets) {
    o << "*SET_NODE_LIST_TITLE\n" << s.title << "\n$#     sid\n" << i10(s.id) << "\n";
    id_cards(o, s.nodes);
  }
  for (const auto& s : d.segment_sets) {
    o << "*SET_SEGMENT_TITLE\n" << s.title << "\n$#     sid\n" << i10(s.id) << "\n$#      n1        n2        n3        n4\n";
    for (const auto& q : s.segments) o << i10(q[0]) << i10(q[1]) << i10(q[2]) << i10(q[3]) << "\n";
  }
  for (const auto& c : d.spcs) {
    if (!c.comment.empty()) o << "$ " << c.comment << "\n";
    o << "*BOUNDARY_SPC_SET\n$#    nsid       cid      dofx      dofy      dofz\n"
      << i10(c.set) << i10(0) << i10(c.dof[0]) << i10(c.dof[1]) << i10(c.dof[2]) << "\n";
  }
  if (!d.symmetry_planes.empty()) {
    o << "*BOUNDARY_SPH_SYMMETRY_PLANE\n$#     vtx       vty       vtz       vhx       vhy       vhz\n";
    for (const auto& p : d.symmetry_planes) {
      for (double v : p.tail) o << f10(v);
      for (double v : p.head) o << f10(v);
      o << "\n";
    }
  }
  o << "*END\n";
}

}  // namespace

void write_include(const MeshDeck& deck, const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  std::error_code ec;
  if (target.has_parent_path()) fs::create_directories(target.parent_path(), ec);
  // A name of its own per process: two runs of a sweep may make the same cached mesh at once.
  const fs::path tmp = target.string() + ".part" + std::to_string(getpid());
  {
    std::ofstream o(tmp, std::ios::binary);
    if (!o) throw std::runtime_error("cannot write '" + tmp.string() + "'");
    write(o, deck);
    if (!o.flush()) throw std::runtime_error("cannot write '" + tmp.string() + "' (disk full?)");
  }
  fs::rename(tmp, target, ec);
  if (ec) throw std::runtime_error("cannot move '" + tmp.string() + "' to '" + path + "': " + ec.message());
}

}  // namespace crater::meshes
