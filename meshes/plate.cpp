// `crater mesh plate`: the reference target, a plate whose square core around the impact axis is
// SPH (a regular particle lattice through the whole thickness) and whose far field is hexahedra,
// meshed by gmsh as transfinite blocks (recombined, extruded through the thickness) that are
// about `hex` mm at the core boundary and coarsen outward by at most `ratio` per element. Full,
// half (symmetry plane y = 0) or quarter (planes x = 0 and y = 0) models. Plate: |x| <= Lx/2,
// |y| <= Ly/2, -T <= z <= 0; the projectile comes down the z axis onto the face z = 0.
//
// The include holds the nodes, hexahedra, particles, *PART stubs, the tie's slave node set (the
// particles of the core's outer layer) and master segment set (the hexahedra's faces on the
// core boundary), one hex node set per symmetry plane with its *BOUNDARY_SPC_SET, the
// *BOUNDARY_SPH_SYMMETRY_PLANE cards, and optionally a support node set; the deck brings the
// sections, materials and the *CONTACT_TIED_NODES_TO_SURFACE card. Before it writes, the
// generator binds every tie slave with crater's own tie search (contact/tie_binding.hpp) and
// refuses a mesh in which one does not bind.
#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "contact/tie_binding.hpp"
#include "meshes/gmsh_session.hpp"
#include "meshes/hex_stats.hpp"
#include "meshes/lattice.hpp"
#include "meshes/mesh_kind.hpp"
#include "meshes/plate_layout.hpp"
#include "deck/number_text.hpp"

namespace crater::meshes {
namespace {

// The far field through gmsh: a transfinite quadrangle block between each pair of breaks (the
// core block left out), extruded through the thickness in `nz` layers of hexahedra.
HexMesh mesh_far_field(const PlateLayout& L) {
  GmshSession session("plate");
  namespace geo = gmsh::model::geo;
  const auto& xb = L.x.breaks;
  const auto& yb = L.y.breaks;
  const std::size_t nx = xb.size(), ny = yb.size();
  std::vector<int> point(nx * ny);
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) point[j * nx + i] = geo::addPoint(xb[i], yb[j], -L.thickness);
  // Lines run from the core side outward, so one progression coefficient grows every outer line.
  auto line = [&](int a, int b, const Interval& iv) {
    const bool flip = iv.outward_negative;
    const int tag = flip ? geo::addLine(b, a) : geo::addLine(a, b);
    geo::mesh::setTransfiniteCurve(tag, iv.divisions + 1, "Progression", iv.ratio);
    return flip ? -tag : tag;  // signed as it runs from a to b
  };
  std::vector<int> hline((nx - 1) * ny), vline(nx * (ny - 1));
  for (std::size_t j = 0; j < ny; ++j)
    for (std::size_t i = 0; i + 1 < nx; ++i) hline[j * (nx - 1) + i] = line(point[j * nx + i], point[j * nx + i + 1], L.x.intervals[i]);
  for (std::size_t j = 0; j + 1 < ny; ++j)
    for (std::size_t i = 0; i < nx; ++i) vline[j * nx + i] = line(point[j * nx + i], point[(j + 1) * nx + i], L.y.intervals[j]);
  gmsh::vectorpair surfaces;
  for (std::size_t j = 0; j + 1 < ny; ++j)
    for (std::size_t i = 0; i + 1 < nx; ++i) {
      if (L.x.intervals[i].core && L.y.intervals[j].core) continue;
      const int loop = geo::addCurveLoop(
          {hline[j * (nx - 1) + i], vline[j * nx + i + 1], -hline[(j + 1) * (nx - 1) + i], -vline[j * nx + i]});
      const int s = geo::addPlaneSurface({loop});
      geo::mesh::setTransfiniteSurface(s);
      geo::mesh::setRecombine(2, s);
      surfaces.push_back({2, s});
    }
  gmsh::vectorpair out;
  geo::extrude(surfaces, 0, 0, L.thickness, out, {L.z_divisions}, {}, true);
  geo::synchronize();
  gmsh::model::mesh::generate(3);
  HexMesh m = hexes_of_model();
  if (m.hexes.empty()) throw std::runtime_error("gmsh made no hexahedra: " + gmsh_last_error());
  return m;
}

struct Particles {
  std::vector<Vec3> x;
  std::vector<std::uint8_t> tie;  // in the core's outer layer next to the hexahedra
};

Particles core_lattice(const PlateLayout& L, double dx, double perturb, std::uint64_t seed) {
  Particles p;
  const long ni = L.core_cells[0], nj = L.core_cells[1], nk = L.core_cells[2];
  p.x.reserve(static_cast<std::size_t>(ni * nj * nk));
  for (long k = 0; k < nk; ++k)
    for (long j = 0; j < nj; ++j)
      for (long i = 0; i < ni; ++i) {
        p.x.push_back({L.core_lo[0] + (static_cast<double>(i) + 0.5) * dx, L.core_lo[1] + (static_cast<double>(j) + 0.5) * dx,
                       -L.thickness + (static_cast<double>(k) + 0.5) * dx});
        const bool tie = i == ni - 1 || j == nj - 1 || (i == 0 && !L.x.symmetric) || (j == 0 && !L.y.symmetric);
        p.tie.push_back(tie ? 1 : 0);
      }
  perturb_lattice(p.x, dx, perturb, seed);
  return p;
}

// Faces of a hexahedron, LS-DYNA order, each numbered so that its normal points out of it.
constexpr int kFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {0, 4, 7, 3}};

GeneratedMesh generate_plate(const MeshParams& p) {
  const PlateLayout L = plate_layout(p);
  const double dx = p.real("dx"), rho = p.real("rho"), perturb = p.real("perturb");
  const std::int64_t base = p.integer("idbase");
  const std::int64_t hex_part = p.integer("hexpart"), sph_part = p.integer("sphpart");

  HexMesh hm;
  try {
    hm = mesh_far_field(L);
  } catch (const std::string& e) {  // gmsh throws its message as text
    throw std::runtime_error("gmsh: " + e);
  } catch (const char* e) {
    throw std::runtime_error(std::string("gmsh: ") + e);
  }
  const HexStats hs = hex_stats(hm);
  if (hs.nonpositive > 0)
    throw std::runtime_error(std::to_string(hs.nonpositive) + " hexahedra have a corner with a non-positive Jacobian");
  const Particles pt = core_lattice(L, dx, perturb, static_cast<std::uint64_t>(p.integer("seed")));

  GeneratedMesh g;
  MeshDeck& d = g.deck;
  const std::size_t nh = hm.nodes.size();
  auto hex_node_id = [&](std::size_t i) { return base + 1 + static_cast<std::int64_t>(i); };
  auto particle_id = [&](std::size_t i) { return base + 1 + static_cast<std::int64_t>(nh + i); };
  d.header = {"plate " + deck::g_text(L.full[0]) + " x " + deck::g_text(L.full[1]) + " x " + deck::g_text(L.thickness) + " mm, " + p.text("sym") +
                  " model; SPH core " + deck::g_text(L.core_side[0]) + " x " + deck::g_text(L.core_side[1]) + " mm modelled, particles " + deck::g_text(dx) +
                  " mm",
              "sets: " + std::to_string(base + 1) + " tie slaves (SPH, outer layer), segment set " + std::to_string(base + 1) +
                  " tie master (hex faces on the core boundary), " + std::to_string(base + 2) + " x = 0 and " +
                  std::to_string(base + 3) + " y = 0 hex nodes, " + std::to_string(base + 4) + " support",
              "tie: *CONTACT_TIED_NODES_TO_SURFACE_CONSTRAINED_OFFSET SSID " + std::to_string(base + 1) + " MSID " +
                  std::to_string(base + 1) + " SSTYP 4 MSTYP 0, SST " + deck::g_text(-L.tie_search) + " (search distance " +
                  deck::g_text(L.tie_search) + " mm)"};
  d.parts.push_back({hex_part, hex_part, p.integer("mid"), p.integer("eos"), p.integer("hexhg"), "plate far field (hexahedra)"});
  d.parts.push_back({sph_part, sph_part, p.integer("mid"), p.integer("eos"), p.integer("sphhg"), "plate core (SPH)"});
  for (std::size_t i = 0; i < nh; ++i) d.nodes.push_back({hex_node_id(i), hm.nodes[i]});
  for (std::size_t i = 0; i < pt.x.size(); ++i) d.nodes.push_back({particle_id(i), pt.x[i]});
  for (std::size_t e = 0; e < hm.hexes.size(); ++e) {
    MeshHex h{base + 1 + static_cast<std::int64_t>(e), hex_part, {}};
    for (std::size_t a = 0; a < 8; ++a) h.nodes[a] = hex_node_id(static_cast<std::size_t>(hm.hexes[e][a]));
    d.hexes.push_back(h);
  }
  const double cell_mass = rho * dx * dx * dx;
  for (std::size_t i = 0; i < pt.x.size(); ++i) d.particles.push_back({particle_id(i), sph_part, cell_mass});

  // The tie: slaves and the hex faces that lie on the core boundary.
  const double eps = 1e-9 * std::max(L.full[0], L.full[1]);
  auto on_core_side = [&](const Vec3& x) {
    const bool in_x = std::fabs(x[0]) <= L.core_half[0] + eps, in_y = std::fabs(x[1]) <= L.core_half[1] + eps;
    return (std::fabs(std::fabs(x[0]) - L.core_half[0]) <= eps && in_y) || (std::fabs(std::fabs(x[1]) - L.core_half[1]) <= eps && in_x);
  };
  MeshNodeSet slaves{base + 1, "plate tie slaves: SPH outer layer", {}};
  for (std::size_t i = 0; i < pt.x.size(); ++i)
    if (pt.tie[i]) slaves.nodes.push_back(particle_id(i));
  MeshSegmentSet master{base + 1, "plate tie master: hex faces on the core boundary", {}};
  std::vector<std::int32_t> segment_nodes;
  for (const auto& h : hm.hexes)
    for (const auto& f : kFaces) {
      bool all = true;
      for (int a : f) all = all && on_core_side(hm.nodes[static_cast<std::size_t>(h[static_cast<std::size_t>(a)])]);
      // A face on the boundary has its four corners there and its centre too (an edge on the
      // boundary line with the face leaving it would not).
      Vec3 c{};
      for (int a : f)
        for (std::size_t k = 0; k < 3; ++k) c[k] += 0.25 * hm.nodes[static_cast<std::size_t>(h[static_cast<std::size_t>(a)])][k];
      if (!all || !on_core_side(c)) continue;
      std::array<std::int64_t, 4> q{};
      for (std::size_t a = 0; a < 4; ++a) {
        const auto n = h[static_cast<std::size_t>(f[a])];
        q[a] = hex_node_id(static_cast<std::size_t>(n));
        segment_nodes.push_back(n);
      }
      master.segments.push_back(q);
    }

  // Bind every slave as the solver will (TieTolerance: a negative SST is the search distance).
  std::vector<double> ax, ay, az;
  for (const auto& x : hm.nodes) ax.push_back(x[0]), ay.push_back(x[1]), az.push_back(x[2]);
  std::vector<double> sx, sy, sz;
  for (std::size_t i = 0; i < pt.x.size(); ++i)
    if (pt.tie[i]) sx.push_back(pt.x[i][0]), sy.push_back(pt.x[i][1]), sz.push_back(pt.x[i][2]);
  const contact::SegmentSet segs{ax.data(), ay.data(), az.data(), nh, segment_nodes.data(), master.segments.size()};
  const contact::SlavePoints sl{sx.data(), sy.data(), sz.data(), nullptr, sx.size()};
  const auto bindings = contact::bind_slaves(segs, sl, contact::TieTolerance{-L.tie_search, 0, 1, 1});
  std::size_t bound = 0;
  double largest_offset = 0;
  for (std::size_t i = 0; i < bindings.size(); ++i) {
    if (!bindings[i].bound())
      throw std::runtime_error("tie slave " + std::to_string(slaves.nodes[i]) + " at (" + deck::g_text(sx[i]) + ", " + deck::g_text(sy[i]) + ", " +
                               deck::g_text(sz[i]) + ") binds to no hex face within " + deck::g_text(L.tie_search) + " mm");
    ++bound;
    largest_offset = std::max(largest_offset, bindings[i].distance);
  }
  d.node_sets.push_back(slaves);
  d.segment_sets.push_back(master);

  // Symmetry planes: hex nodes held normal to the plane; ghost particles for the SPH.
  std::map<std::string, std::size_t> on_plane;
  auto plane_set = [&](int axis, std::int64_t id, const char* name) {
    MeshNodeSet s{id, std::string("plate symmetry plane ") + name + " = 0: hex nodes", {}};
    for (std::size_t i = 0; i < nh; ++i)
      if (std::fabs(hm.nodes[i][static_cast<std::size_t>(axis)]) <= eps) s.nodes.push_back(hex_node_id(i));
    on_plane[name] = s.nodes.size();
    MeshSpc c{id, {axis == 0, axis == 1, false}, std::string("symmetry plane ") + name + " = 0"};
    d.node_sets.push_back(std::move(s));
    d.spcs.push_back(c);
    MeshSymmetryPlane sp{};
    sp.head[static_cast<std::size_t>(axis)] = 1;  // normal into the body, from a point on the plane
    d.symmetry_planes.push_back(sp);
  };
  if (L.x.symmetric) plane_set(0, base + 2, "x");
  if (L.y.symmetric) plane_set(1, base + 3, "y");

  const std::string support = p.text("support");
  std::size_t support_nodes = 0;
  if (support != "none") {
    MeshNodeSet s{base + 4, "plate support: " + support, {}};
    for (std::size_t i = 0; i < nh; ++i) {
      const auto& x = hm.nodes[i];
      const bool outer = std::fabs(std::fabs(x[0]) - L.full[0] / 2) <= eps || std::fabs(std::fabs(x[1]) - L.full[1] / 2) <= eps;
      const bool back = std::fabs(x[2] + L.thickness) <= eps;
      if (outer && (support == "clamped" || back)) s.nodes.push_back(hex_node_id(i));
    }
    support_nodes = s.nodes.size();
    d.node_sets.push_back(std::move(s));
    if (support == "clamped") d.spcs.push_back({base + 4, {true, true, true}, "clamped: the outer side faces held"});
    else d.spcs.push_back({base + 4, {false, false, true}, "simply supported: the back face's outer edges held in z"});
  }

  // The summary.
  const double model_volume = L.model_extent[0] * L.model_extent[1] * L.thickness;
  const double particle_volume = static_cast<double>(pt.x.size()) * dx * dx * dx;
  const double c = p_wave_speed(p.real("modulus"), p.real("poisson"), rho);
  auto& S = g.summary;
  S.text("kind", "plate").text("symmetry", p.text("sym"));
  S.object("counts")
      .count("hex_nodes", static_cast<std::int64_t>(nh))
      .count("hexahedra", static_cast<std::int64_t>(hm.hexes.size()))
      .count("particles", static_cast<std::int64_t>(pt.x.size()))
      .count("tie_slaves", static_cast<std::int64_t>(slaves.nodes.size()))
      .count("tie_segments", static_cast<std::int64_t>(master.segments.size()))
      .count("symmetry_x_nodes", static_cast<std::int64_t>(on_plane.count("x") ? on_plane["x"] : 0))
      .count("symmetry_y_nodes", static_cast<std::int64_t>(on_plane.count("y") ? on_plane["y"] : 0))
      .count("support_nodes", static_cast<std::int64_t>(support_nodes));
  S.object("geometry")
      .num("model_x", L.model_extent[0]).num("model_y", L.model_extent[1]).num("thickness", L.thickness)
      .num("core_x", L.core_side[0]).num("core_y", L.core_side[1])
      .count("core_cells_x", L.core_cells[0]).count("core_cells_y", L.core_cells[1]).count("core_cells_z", L.core_cells[2]);
  S.object("volumes")
      .num("model", model_volume).num("hexahedra", hs.volume).num("particles", particle_volume)
      .num("relative_error", (hs.volume + particle_volume - model_volume) / model_volume);
  S.object("masses").num("particles", cell_mass * static_cast<double>(pt.x.size())).num("particle", cell_mass)
      .num("hexahedra", rho * hs.volume).num("total", rho * (hs.volume + particle_volume));
  S.object("hexahedra")
      .num("size_at_core", L.x.intervals.size() > 1 ? L.hex_at_core : 0).num("largest_edge", hs.max_edge)
      .num("smallest_edge", hs.min_edge).count("layers", L.z_divisions).num("min_scaled_jacobian", hs.min_quality)
      .flag("jacobians_positive", hs.nonpositive == 0);
  S.object("time_step")
      .num("wave_speed", c)
      .num("hex", hs.min_length / c)
      .count("hex_element", base + 1 + static_cast<std::int64_t>(hs.shortest))
      .num("sph", p.real("cslh") * dx / c)
      .text("note", "without TSSFAC; hex: volume over largest face area over c; SPH: CSLH dx over c");
  S.object("tie")
      .count("bound", static_cast<std::int64_t>(bound)).count("slaves", static_cast<std::int64_t>(slaves.nodes.size()))
      .num("search_distance", L.tie_search).num("largest_offset", largest_offset);
  S.object("perturbation").num("fraction", perturb).count("seed", p.integer("seed"));
  return g;
}

const std::vector<ParamSpec> kPlateParams = {
    {"sym", ParamType::choice, "quarter", "model: quarter (planes x = 0, y = 0), half (plane y = 0) or full", {"quarter", "half", "full"}},
    {"size", ParamType::reals3, "500x500x50", "the full plate, Lx x Ly x T (mm)", {}},
    {"core", ParamType::real, "auto", "side of the square SPH core in the full plate (auto: 108 for quarter, so 54 x 54 modelled; 100 otherwise)", {}},
    {"dx", ParamType::real, "1", "particle spacing (must divide the core and the thickness)", {}},
    {"hex", ParamType::real, "3", "hexahedron size at the core boundary", {}},
    {"ratio", ParamType::real, "1.015", "largest size ratio of neighbouring hexahedra going outward (1: uniform)", {}},
    {"rho", ParamType::real, "2.3e-6", "density for the particle masses (deck units; kg/mm3 in the reference decks)", {}},
    {"modulus", ParamType::real, "29.4", "Young's modulus for the reported time step", {}},
    {"poisson", ParamType::real, "0.15", "Poisson's ratio for the reported time step", {}},
    {"cslh", ParamType::real, "1.2", "CSLH of the SPH section, for the reported time step", {}},
    {"perturb", ParamType::real, "0", "random particle offsets, a fraction (< 0.5) of dx", {}},
    {"seed", ParamType::integer, "1", "seed of the offsets", {}},
    {"support", ParamType::choice, "none", "support node set: none, clamped (outer side faces) or simple (back outer edges, z)", {"none", "clamped", "simple"}},
    {"idbase", ParamType::integer, "0", "ids start after this (nodes, elements, sets)", {}},
    {"hexpart", ParamType::integer, "1", "part (and section) id of the hexahedra", {}},
    {"sphpart", ParamType::integer, "2", "part (and section) id of the particles", {}},
    {"mid", ParamType::integer, "1", "material id of both parts", {}},
    {"eos", ParamType::integer, "0", "EOS id of both parts", {}},
    {"hexhg", ParamType::integer, "0", "hourglass id of the hex part", {}},
    {"sphhg", ParamType::integer, "0", "hourglass id of the SPH part (its artificial viscosity)", {}},
};

}  // namespace

CRATER_MESH_KIND("plate", "a plate with a square SPH core through its thickness and hexahedra outside it", kPlateParams, generate_plate)

}  // namespace crater::meshes
