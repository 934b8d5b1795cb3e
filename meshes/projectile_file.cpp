#include "meshes/projectile_file.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>

#include "meshes/hex_stats.hpp"

namespace crater::meshes {
namespace {

using V3 = std::array<double, 3>;

std::string lower_extension(const std::string& path) {
  std::string e = std::filesystem::path(path).extension().string();
  for (auto& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

[[noreturn]] void unreadable(const std::string& path, const std::string& why) {
  throw std::runtime_error("cannot read '" + path + "' as a projectile: " + why);
}

// Exact moments of the polyhedron a closed triangulated surface bounds: the signed tetrahedra
// from the origin to each triangle (integral of x_i x_j over a tetrahedron with a vertex at the
// origin: V/20 (sum_k a_ki a_kj + S_i S_j), S the sum of its vertices).
struct PolyMoments {
  double v = 0;
  V3 first{};
  Mat3 second{};
};
PolyMoments polyhedron_moments(const std::vector<V3>& x, const std::vector<std::size_t>& tri) {
  PolyMoments m;
  for (std::size_t t = 0; t + 2 < tri.size(); t += 3) {
    const V3 &a = x[tri[t]], &b = x[tri[t + 1]], &c = x[tri[t + 2]];
    const double v = (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])) / 6;
    m.v += v;
    for (std::size_t i = 0; i < 3; ++i) {
      const double si = a[i] + b[i] + c[i];
      m.first[i] += v * si / 4;
      for (std::size_t j = 0; j < 3; ++j)
        m.second[i][j] += v / 20 * (a[i] * a[j] + b[i] * b[j] + c[i] * c[j] + si * (a[j] + b[j] + c[j]));
    }
  }
  if (m.v < 0) {  // the triangles face inward
    m.v = -m.v;
    for (std::size_t i = 0; i < 3; ++i) {
      m.first[i] = -m.first[i];
      for (auto& s : m.second[i]) s = -s;
    }
  }
  return m;
}

// The tetrahedra of the meshed model.
void tets_of_model(std::vector<V3>& nodes, std::vector<std::array<std::int32_t, 4>>& tets) {
  std::vector<std::size_t> tags, el, nd;
  std::vector<double> coord, param;
  gmsh::model::mesh::getNodes(tags, coord, param, -1, -1, false, false);
  std::size_t top = 0;
  for (auto t : tags) top = std::max(top, t);
  std::vector<std::int32_t> dense(top + 1, -1);
  std::vector<std::size_t> where(top + 1, 0);
  for (std::size_t i = 0; i < tags.size(); ++i) where[tags[i]] = i;
  gmsh::model::mesh::getElementsByType(4, el, nd);
  for (std::size_t e = 0; e < el.size(); ++e) {
    std::array<std::int32_t, 4> t{};
    for (std::size_t a = 0; a < 4; ++a) {
      const std::size_t tag = nd[4 * e + a];
      if (dense[tag] < 0) {
        const std::size_t i = where[tag];
        dense[tag] = static_cast<std::int32_t>(nodes.size());
        nodes.push_back({coord[3 * i], coord[3 * i + 1], coord[3 * i + 2]});
      }
      t[a] = dense[tag];
    }
    tets.push_back(t);
  }
}

double tet_volume(const V3& a, const V3& b, const V3& c, const V3& d) {
  const V3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]}, w{d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0])) / 6;
}

}  // namespace

namespace {
FileBody read_and_mesh(const FileBodyRequest& r) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(r.path, ec)) unreadable(r.path, "no such file");
  const std::string ext = lower_extension(r.path);
  const bool stl = ext == ".stl";
  const bool cad = ext == ".step" || ext == ".stp" || ext == ".brep" || ext == ".iges" || ext == ".igs";
  if (!stl && !cad) unreadable(r.path, "not a STEP (.step, .stp), IGES, BREP or STL (.stl) file");
  if (stl && r.sym != Symmetry::full)
    throw std::invalid_argument("--sym " + std::string(r.sym == Symmetry::half ? "half" : "quarter") +
                                ": an STL surface cannot be cut on the symmetry planes; use --sym full or a STEP solid");

  FileBody out;
  out.format = stl ? "STL" : ext == ".brep" ? "BREP" : (ext == ".iges" || ext == ".igs") ? "IGES" : "STEP";
  GmshSession session("projectile");
  const double yaw_rad = r.yaw * std::numbers::pi / 180;
  double smallest = 0;
  V3 shift{};  // STL: file coordinates times scale minus this, then the yaw
  if (cad) {
    namespace occ = gmsh::model::occ;
    gmsh::vectorpair shapes;
    try {
      occ::importShapes(r.path, shapes, true);
    } catch (...) {
      unreadable(r.path, "gmsh could not import it (" + gmsh_last_error() + ")");
    }
    gmsh::vectorpair solids;
    for (const auto& s : shapes)
      if (s.first == 3) solids.push_back(s);
    if (solids.empty()) unreadable(r.path, "it holds no solid (a closed volume is needed)");
    if (solids.size() > 1) {
      gmsh::vectorpair fused;
      std::vector<gmsh::vectorpair> map;
      occ::fuse({solids[0]}, gmsh::vectorpair(solids.begin() + 1, solids.end()), fused, map);
      solids = fused;
      if (solids.size() != 1) unreadable(r.path, "its solids do not fuse into one body");
    }
    const int tag = solids[0].second;
    if (r.scale != 1) occ::dilate(solids, 0, 0, 0, r.scale, r.scale, r.scale);
    occ::synchronize();
    double x0 = 0, y0 = 0, z0 = 0, x1 = 0, y1 = 0, z1 = 0, v = 0;
    occ::getBoundingBox(3, tag, x0, y0, z0, x1, y1, z1);
    out.extent = {x1 - x0, y1 - y0, z1 - z0};
    occ::getMass(3, tag, v);
    if (!(v > 0)) unreadable(r.path, "its solid has no volume");
    V3 c{};
    occ::getCenterOfMass(3, tag, c[0], c[1], c[2]);
    occ::translate(solids, -c[0], -c[1], -c[2]);
    if (r.yaw != 0) occ::rotate(solids, 0, 0, 0, 0, 1, 0, yaw_rad);
    occ::synchronize();
    out.full_volume = v;
    std::vector<double> mi;
    occ::getMatrixOfInertia(3, tag, mi);
    if (mi.size() == 9) {
      Mat3 in{};
      for (std::size_t i = 0; i < 9; ++i) in[i / 3][i % 3] = mi[i];
      out.unit_inertia = in;
    }
    out.model_volume = v;
    if (r.sym != Symmetry::full) {
      // Keep y >= 0 (and x >= 0): a box beyond the body on the other sides.
      const double big = 4 * std::max({out.extent[0], out.extent[1], out.extent[2]}) + 1;
      const int box = occ::addBox(r.sym == Symmetry::quarter ? 0 : -big, 0, -big, r.sym == Symmetry::quarter ? big : 2 * big, big, 2 * big);
      gmsh::vectorpair kept;
      std::vector<gmsh::vectorpair> map;
      occ::intersect(solids, {{3, box}}, kept, map);
      occ::synchronize();
      if (kept.size() != 1 || kept[0].first != 3) unreadable(r.path, "cutting it on the symmetry planes left no single solid");
      occ::getMass(3, kept[0].second, out.model_volume);
      const double f = r.sym == Symmetry::quarter ? 4 : 2;
      if (std::fabs(out.model_volume * f / v - 1) > 1e-3)
        out.warnings.push_back("the body is not symmetric about the model's planes: its " + std::string(r.sym == Symmetry::quarter ? "quarter" : "half") +
                               " holds " + std::to_string(out.model_volume / v) + " of its volume");
    }
  } else {
    try {
      gmsh::merge(r.path);
    } catch (...) {
      unreadable(r.path, "gmsh could not read it (" + gmsh_last_error() + ")");
    }
    std::vector<std::size_t> tags, tri_el, tri_nd;
    std::vector<double> coord, param;
    gmsh::model::mesh::getNodes(tags, coord, param, -1, -1, false, false);
    gmsh::model::mesh::getElementsByType(2, tri_el, tri_nd);
    if (tri_el.empty()) unreadable(r.path, "it holds no triangles");
    std::size_t top = 0;
    for (auto t : tags) top = std::max(top, t);
    std::vector<std::size_t> where(top + 1, 0);
    std::vector<V3> x(tags.size());
    V3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (std::size_t i = 0; i < tags.size(); ++i) {
      where[tags[i]] = i;
      for (std::size_t k = 0; k < 3; ++k) {
        x[i][k] = coord[3 * i + k] * r.scale;
        lo[k] = std::min(lo[k], x[i][k]), hi[k] = std::max(hi[k], x[i][k]);
      }
    }
    for (auto& t : tri_nd) t = where[t];
    out.extent = {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};
    const PolyMoments m = polyhedron_moments(x, tri_nd);
    if (!(m.v > 0)) unreadable(r.path, "its surface encloses no volume (is it closed?)");
    for (std::size_t i = 0; i < 3; ++i) shift[i] = m.first[i] / m.v;
    Mat3 in{};
    for (std::size_t i = 0; i < 3; ++i)
      for (std::size_t j = 0; j < 3; ++j) in[i][j] = -(m.second[i][j] - m.v * shift[i] * shift[j]);
    const double tr = -(in[0][0] + in[1][1] + in[2][2]);
    for (std::size_t i = 0; i < 3; ++i) in[i][i] += tr;
    out.unit_inertia = rotate_about_y(in, r.yaw);
    out.full_volume = out.model_volume = m.v;
    try {
      // A volume inside the surface as gmsh's STL example does: the triangles classified into
      // patches that can be reparametrised, so that the surface is remeshed at the volume's size.
      gmsh::model::mesh::classifySurfaces(40 * std::numbers::pi / 180, true, true, std::numbers::pi);
      gmsh::model::mesh::createGeometry();
      gmsh::vectorpair surfaces;
      gmsh::model::getEntities(surfaces, 2);
      std::vector<int> st;
      for (const auto& s : surfaces) st.push_back(s.second);
      const int loop = gmsh::model::geo::addSurfaceLoop(st);
      gmsh::model::geo::addVolume({loop});
      gmsh::model::geo::synchronize();
    } catch (...) {
      unreadable(r.path, "gmsh could not make a volume of its surface (" + gmsh_last_error() + ")");
    }
  }
  smallest = std::min({out.extent[0], out.extent[1], out.extent[2]});
  if (!(smallest > 0)) unreadable(r.path, "the body is flat");

  // Tetrahedra of about h, split into hexahedra of about h / 2: n hexahedra across the body's
  // largest extent. The particles' inside test needs tetrahedra finer than the spacing only
  // where the surface curves (the chord's sagitta, h^2 / 8 R, is what misplaces a particle).
  const double largest = std::max({out.extent[0], out.extent[1], out.extent[2]});
  const double h = r.hexes ? 2 * largest / r.n : std::min(2 * r.dx, smallest / 8);
  const double hs = stl ? h / r.scale : h;
  gmsh::option::setNumber("Mesh.MeshSizeMax", hs);
  gmsh::option::setNumber("Mesh.MeshSizeMin", hs / 4);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 12);
  gmsh::option::setNumber("Mesh.Algorithm3D", 1);
  gmsh::option::setNumber("Mesh.Optimize", 1);
  // The split's new nodes on a curved face go onto the face (a closer volume), which can turn a
  // thin hexahedron inside out: then the split is made again with them on the straight edges.
  // An STL's faces are flat: straight from the start.
  if (r.hexes) gmsh::option::setNumber("Mesh.SubdivisionAlgorithm", 2);
  gmsh::option::setNumber("Mesh.SecondOrderLinear", stl ? 1 : 0);
  auto mesh = [&] {
    try {
      gmsh::model::mesh::generate(3);
    } catch (...) {
      throw std::runtime_error("gmsh could not mesh '" + r.path + "': " + gmsh_last_error());
    }
  };
  mesh();
  std::vector<V3>* nodes = nullptr;
  if (r.hexes) {
    out.hex = hexes_of_model();
    if (!stl && hex_stats(out.hex).nonpositive > 0) {
      gmsh::option::setNumber("Mesh.SecondOrderLinear", 1);
      gmsh::model::mesh::clear();
      mesh();
      out.hex = hexes_of_model();
      out.warnings.push_back("hexahedra split with their new nodes on the faces turned inside out; split again with them on straight edges");
    }
    nodes = &out.hex.nodes;
    if (out.hex.hexes.empty()) throw std::runtime_error("gmsh made no hexahedra of '" + r.path + "': " + gmsh_last_error());
  } else {
    tets_of_model(out.tet_nodes, out.tets);
    nodes = &out.tet_nodes;
    if (out.tets.empty()) throw std::runtime_error("gmsh made no tetrahedra of '" + r.path + "': " + gmsh_last_error());
  }
  // Place: an STL's nodes are still in file units about the file's origin.
  if (stl)
    for (auto& p : *nodes) p = rotate_point_about_y({p[0] * r.scale - shift[0], p[1] * r.scale - shift[1], p[2] * r.scale - shift[2]}, r.yaw);
  double zmin = 0, zmax = 0;
  for (std::size_t i = 0; i < nodes->size(); ++i) {
    zmin = i ? std::min(zmin, (*nodes)[i][2]) : (*nodes)[i][2];
    zmax = i ? std::max(zmax, (*nodes)[i][2]) : (*nodes)[i][2];
  }
  for (auto& p : *nodes) p[2] += r.gap - zmin;
  out.lowest = r.gap, out.highest = zmax - zmin + r.gap;
  out.centroid = {0, 0, r.gap - zmin};
  if (!r.hexes && stl) {
    // The tetrahedra of a remeshed STL are not the STL's polyhedron: their volume shares the
    // particles' mass only if close; the geometric volume stays the triangles'.
    double v = 0;
    for (const auto& t : out.tets)
      v += std::fabs(tet_volume(out.tet_nodes[static_cast<std::size_t>(t[0])], out.tet_nodes[static_cast<std::size_t>(t[1])],
                                out.tet_nodes[static_cast<std::size_t>(t[2])], out.tet_nodes[static_cast<std::size_t>(t[3])]));
    if (std::fabs(v / out.model_volume - 1) > 0.01)
      out.warnings.push_back("the tetrahedra that sort the particles hold " + std::to_string(v / out.model_volume) + " of the STL's volume");
  }
  return out;
}

}  // namespace

// gmsh reports its failures by throwing text: they leave here as runtime errors naming the file.
FileBody file_body(const FileBodyRequest& r) {
  try {
    return read_and_mesh(r);
  } catch (const std::string& e) {
    throw std::runtime_error("gmsh failed on '" + r.path + "': " + e);
  } catch (const char* e) {
    throw std::runtime_error("gmsh failed on '" + r.path + "': " + e);
  }
}

TetLocator::TetLocator(const std::vector<V3>& nodes, const std::vector<std::array<std::int32_t, 4>>& tets) : nodes_(nodes), tets_(tets) {
  V3 hi{};
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) {
      lo_[k] = i ? std::min(lo_[k], nodes[i][k]) : nodes[i][k];
      hi[k] = i ? std::max(hi[k], nodes[i][k]) : nodes[i][k];
    }
  // About two tetrahedra to a bucket.
  const double vol = std::max(1e-300, (hi[0] - lo_[0]) * (hi[1] - lo_[1]) * (hi[2] - lo_[2]));
  const double side = std::cbrt(vol / std::max<double>(1, static_cast<double>(tets.size()) / 2));
  for (std::size_t k = 0; k < 3; ++k) {
    n_[k] = std::clamp(static_cast<int>(std::ceil((hi[k] - lo_[k]) / side)), 1, 512);
    cell_[k] = std::max(1e-300, (hi[k] - lo_[k]) / n_[k]);
  }
  buckets_.resize(static_cast<std::size_t>(n_[0]) * static_cast<std::size_t>(n_[1]) * static_cast<std::size_t>(n_[2]));
  for (std::size_t t = 0; t < tets.size(); ++t) {
    std::array<int, 3> a{}, b{};
    for (std::size_t k = 0; k < 3; ++k) {
      double mn = 0, mx = 0;
      for (std::size_t v = 0; v < 4; ++v) {
        const double c = nodes[static_cast<std::size_t>(tets[t][v])][k];
        mn = v ? std::min(mn, c) : c, mx = v ? std::max(mx, c) : c;
      }
      a[k] = std::clamp(static_cast<int>(std::floor((mn - lo_[k]) / cell_[k])), 0, n_[k] - 1);
      b[k] = std::clamp(static_cast<int>(std::floor((mx - lo_[k]) / cell_[k])), 0, n_[k] - 1);
    }
    for (int z = a[2]; z <= b[2]; ++z)
      for (int y = a[1]; y <= b[1]; ++y)
        for (int x = a[0]; x <= b[0]; ++x)
          buckets_[static_cast<std::size_t>((z * n_[1] + y) * n_[0] + x)].push_back(static_cast<std::int32_t>(t));
  }
}

bool TetLocator::contains(const V3& p) const {
  std::array<int, 3> c{};
  for (std::size_t k = 0; k < 3; ++k) {
    const double f = std::floor((p[k] - lo_[k]) / cell_[k]);
    if (f < 0 || f >= n_[k]) return false;
    c[k] = static_cast<int>(f);
  }
  for (auto t : buckets_[static_cast<std::size_t>((c[2] * n_[1] + c[1]) * n_[0] + c[0])]) {
    const auto& q = tets_[static_cast<std::size_t>(t)];
    const V3 &a = nodes_[static_cast<std::size_t>(q[0])], &b = nodes_[static_cast<std::size_t>(q[1])],
             &cc = nodes_[static_cast<std::size_t>(q[2])], &d = nodes_[static_cast<std::size_t>(q[3])];
    const double v = tet_volume(a, b, cc, d);
    if (v == 0) continue;
    // Barycentric coordinates: the point's share of each sub-tetrahedron.
    const double l0 = tet_volume(p, b, cc, d) / v, l1 = tet_volume(a, p, cc, d) / v, l2 = tet_volume(a, b, p, d) / v, l3 = tet_volume(a, b, cc, p) / v;
    constexpr double eps = -1e-12;
    if (l0 >= eps && l1 >= eps && l2 >= eps && l3 >= eps) return true;
  }
  return false;
}

}  // namespace crater::meshes
