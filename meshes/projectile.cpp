// `crater mesh projectile`: a sphere, a right circular cylinder (RCC), the 1.1 g .22-calibre
// fragment-simulating projectile (FSP) or a body read from a file, as hexahedra or SPH
// particles, placed nose down above the plate (flight along -z, the plate's front face z = 0),
// whole or cut on the plate's symmetry planes (half: y >= 0; quarter: x >= 0, y >= 0).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "meshes/hex_stats.hpp"
#include "meshes/mesh_kind.hpp"
#include "meshes/ogrid.hpp"
#include "meshes/projectile_file.hpp"
#include "meshes/projectile_shapes.hpp"

namespace crater::meshes {
namespace {

// MIL-DTL-46593 .22-calibre FSP: 5.46 mm across, 6.35 mm long, 1.10 g.
constexpr double kFspDiameter = 5.46, kFspLength = 6.35, kFspBevel = 35, kFspMass = 1.10e-3;
constexpr double kSphereDiameter = 8, kRccDiameter = 8, kRccLength = 8;
constexpr std::int64_t kLargestId = 99999999;  // i8 fields of *NODE and *ELEMENT_SOLID

const std::vector<ParamSpec> kParams = {
    {"shape", ParamType::choice, "sphere", "sphere, rcc (right circular cylinder, flat face first), fsp (1.1 g .22-cal chisel nose), file", {"sphere", "rcc", "fsp", "file"}},
    {"form", ParamType::choice, "hex", "hex (O-grid sphere, butterfly cylinder, gmsh for files) or sph (cubic lattice)", {"hex", "sph"}},
    {"sym", ParamType::choice, "quarter", "model: quarter keeps x, y >= 0 (planes x = 0, y = 0), half y >= 0 (plane y = 0), as the plate; or full", {"quarter", "half", "full"}},
    {"diameter", ParamType::real, "auto", "mm; auto: sphere 8, rcc 8, fsp 5.46", {}},
    {"length", ParamType::real, "auto", "mm along the axis (rcc, fsp); auto: rcc 8, fsp 6.35", {}},
    {"land", ParamType::real, "auto", "fsp: width of the flat across the chisel tip, mm; auto: the width that weighs 1.10 g at rho", {}},
    {"bevel", ParamType::real, "35", "fsp: angle of each bevel to the axis, degrees", {}},
    {"yaw", ParamType::real, "0", "degrees: the axis tipped from the flight direction toward +x, about y (not with quarter)", {}},
    {"file", ParamType::path, "", "shape file: a STEP solid or a closed STL surface (z: the flight axis, nose at its lowest z)", {}},
    {"scale", ParamType::real, "1", "file coordinates times scale = mm", {}},
    {"gap", ParamType::real, "0.5", "mm from the plate's front face (z = 0) to the nose", {}},
    {"n", ParamType::integer, "32", "hex: cells across the diameter (even; files: about n across the largest extent)", {}},
    {"dx", ParamType::real, "0.25", "sph: particle spacing, mm", {}},
    {"rho", ParamType::real, "7.83e-6", "density, kg/mm3 (4340 steel)", {}},
    {"modulus", ParamType::real, "210", "Young's modulus, GPa (the summary's time step only)", {}},
    {"poisson", ParamType::real, "0.3", "Poisson's ratio (the summary's time step only)", {}},
    {"cslh", ParamType::real, "1.2", "sph: smoothing length over dx (the summary's time step only)", {}},
    {"spc", ParamType::choice, "yes", "hex with symmetry: yes writes *BOUNDARY_SPC_SET on the planes' node sets (a deformable body); no writes the sets only (a *MAT_RIGID body, which its CON1/CON2 hold)", {"yes", "no"}},
    {"idbase", ParamType::integer, "5000000", "node, element and set ids start after it (the plate's start at 1)", {}},
    {"part", ParamType::integer, "3", "part id (and its section id)", {}},
    {"mid", ParamType::integer, "3", "material id of the part stub", {}},
    {"eos", ParamType::integer, "0", "EOS id of the part stub", {}},
    {"hg", ParamType::integer, "0", "hourglass id of the part stub", {}},
};

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
std::invalid_argument bad(const std::string& name, const MeshParams& p, const std::string& why) {
  return std::invalid_argument("--" + name + " " + p.text(name) + ": " + why);
}

// A parameter that does nothing for this shape or form is refused rather than ignored: it would
// give the same mesh a second cache name.
void only_for(const MeshParams& p, const std::string& name, bool applies, const std::string& what) {
  if (!applies && !p.is_default(name)) throw bad(name, p, "applies to " + what + " only");
}

double positive(const MeshParams& p, const std::string& name) {
  const double v = p.real(name);
  if (!(v > 0)) throw bad(name, p, "must be > 0");
  return v;
}

// The body's moments in the placed frame, as the whole body, from those of the model (half or
// quarter): reflection in x = 0 (quarter) and y = 0 (half, quarter) cancels the moments odd in
// the reflected coordinate and multiplies the rest.
struct Moments {
  double volume = 0;  // or mass, for particles
  Vec3 first{};
  Mat3 second{};
};
Moments whole_body(Moments m, Symmetry sym) {
  if (sym == Symmetry::full) return m;
  const bool rx = sym == Symmetry::quarter, ry = true;
  const double f = sym == Symmetry::quarter ? 4 : 2;
  m.volume *= f;
  for (std::size_t i = 0; i < 3; ++i) {
    m.first[i] *= f;
    for (std::size_t j = 0; j < 3; ++j) m.second[i][j] *= f;
  }
  auto odd = [&](std::size_t i) { return (i == 0 && rx) || (i == 1 && ry); };
  for (std::size_t i = 0; i < 3; ++i) {
    if (odd(i)) m.first[i] = 0;
    for (std::size_t j = 0; j < 3; ++j)
      if (i != j && (odd(i) != odd(j) || (odd(i) && odd(j)))) m.second[i][j] = 0;
  }
  return m;
}

void put_vec(SummaryJson& s, const Vec3& v) { s.num("x", v[0]).num("y", v[1]).num("z", v[2]); }
void put_tensor(SummaryJson& s, const Mat3& t) {
  s.num("xx", t[0][0]).num("yy", t[1][1]).num("zz", t[2][2]).num("xy", t[0][1]).num("xz", t[0][2]).num("yz", t[1][2]);
}
std::array<double, 3> principal(const Mat3& t) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = t[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(m, Eigen::EigenvaluesOnly);
  return {es.eigenvalues()(0), es.eigenvalues()(1), es.eigenvalues()(2)};
}
// Largest difference of two tensors over the largest entry of the second.
double tensor_difference(const Mat3& a, const Mat3& b) {
  double d = 0, s = 0;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) d = std::max(d, std::fabs(a[i][j] - b[i][j])), s = std::max(s, std::fabs(b[i][j]));
  return s > 0 ? d / s : 0;
}

// Drops the hexahedra outside the model's part (by their centroids: the planes are grid planes)
// and the nodes no hexahedron keeps.
void cut_to_symmetry(HexMesh& m, Symmetry sym) {
  if (sym == Symmetry::full) return;
  HexMesh out;
  std::vector<std::int32_t> renumber(m.nodes.size(), -1);
  for (const auto& h : m.hexes) {
    Vec3 c{};
    for (auto a : h)
      for (std::size_t i = 0; i < 3; ++i) c[i] += m.nodes[static_cast<std::size_t>(a)][i] / 8;
    if (c[1] < 0 || (sym == Symmetry::quarter && c[0] < 0)) continue;
    std::array<std::int32_t, 8> e{};
    for (std::size_t a = 0; a < 8; ++a) {
      auto& r = renumber[static_cast<std::size_t>(h[a])];
      if (r < 0) r = static_cast<std::int32_t>(out.nodes.size()), out.nodes.push_back(m.nodes[static_cast<std::size_t>(h[a])]);
      e[a] = r;
    }
    out.hexes.push_back(e);
  }
  m = std::move(out);
}

struct Setup {
  std::string shape, form;
  Symmetry sym = Symmetry::full;
  Body body;  // the analytic shapes
  double yaw = 0, gap = 0, rho = 0;
};

// Body frame -> placed frame: about the centre of mass, tipped by the yaw, lowest point on gap.
struct Placement {
  double yaw = 0, zc_body = 0, zc_placed = 0;
  Vec3 place(const Vec3& b) const {
    const Vec3 r = rotate_point_about_y({b[0], b[1], b[2] - zc_body}, yaw);
    return {r[0], r[1], r[2] + zc_placed};
  }
  Vec3 body(const Vec3& p) const {
    const Vec3 r = rotate_point_about_y({p[0], p[1], p[2] - zc_placed}, -yaw);
    return {r[0], r[1], r[2] + zc_body};
  }
};

// The hexahedra of an analytic body in its own frame.
HexMesh body_hexes(const Body& b, int n) {
  const OgridDivisions d = ogrid_divisions(n);
  if (b.shape == BodyShape::sphere) {
    HexMesh m = ogrid_sphere(b.radius(), d);
    for (auto& x : m.nodes) x[2] += b.radius();
    return m;
  }
  // Layers along the axis as long as the cells across (the mean of core and surface cells).
  const double cell = b.diameter / n;
  const int layers = std::max(1, static_cast<int>(std::lround(b.length / cell)));
  HexMesh m = butterfly_cylinder(b.radius(), b.length, d, layers);
  if (b.shape == BodyShape::fsp) {
    // Each line along the axis starts on the chisel (land or bevel) and keeps its layers' shares.
    const double a = b.land / 2, t = std::tan(b.bevel * std::acos(-1.0) / 180);
    for (auto& x : m.nodes) {
      const double z0 = std::fabs(x[0]) <= a ? 0.0 : (std::fabs(x[0]) - a) / t;
      x[2] = z0 + x[2] / b.length * (b.length - z0);
    }
  }
  return m;
}

GeneratedMesh generate(const MeshParams& p) {
  GeneratedMesh g;
  Setup s;
  s.shape = p.text("shape");
  s.form = p.text("form");
  s.sym = p.text("sym") == "half" ? Symmetry::half : p.text("sym") == "quarter" ? Symmetry::quarter : Symmetry::full;
  const bool hex = s.form == "hex", file = s.shape == "file";
  const double factor = s.sym == Symmetry::full ? 1 : s.sym == Symmetry::half ? 2 : 4;

  // --- parameters
  only_for(p, "length", s.shape == "rcc" || s.shape == "fsp", "--shape rcc and fsp (a sphere's diameter is its length)");
  only_for(p, "diameter", !file, "the analytic shapes (a file gives its own size; --scale scales it)");
  only_for(p, "land", s.shape == "fsp", "--shape fsp");
  only_for(p, "bevel", s.shape == "fsp", "--shape fsp");
  only_for(p, "file", file, "--shape file");
  only_for(p, "scale", file, "--shape file");
  only_for(p, "n", hex, "--form hex");
  only_for(p, "dx", !hex, "--form sph");
  only_for(p, "spc", hex && p.text("sym") != "full", "--form hex with --sym half or quarter");
  only_for(p, "yaw", s.shape != "sphere", "shapes with an axis (a sphere has none)");
  s.yaw = p.real("yaw");
  if (!(std::fabs(s.yaw) < 90)) throw bad("yaw", p, "must lie in (-90, 90) degrees");
  if (s.yaw != 0 && s.sym == Symmetry::quarter)
    throw bad("yaw", p, "a yaw about y keeps only the plane y = 0: use --sym half or full, not quarter");
  s.gap = p.real("gap");
  if (!(s.gap > 0))
    throw bad("gap", p, "the nose must start clear of the plate (the plate's front face is z = 0): gap must be > 0");
  s.rho = positive(p, "rho");
  const double e = positive(p, "modulus"), pr = p.real("poisson");
  if (!(pr >= 0 && pr < 0.5)) throw bad("poisson", p, "must lie in [0, 0.5)");
  const std::int64_t idbase = p.integer("idbase"), part = p.integer("part"), mid = p.integer("mid");
  if (idbase < 0) throw bad("idbase", p, "must be >= 0");
  if (part <= 0) throw bad("part", p, "must be > 0");
  if (mid <= 0) throw bad("mid", p, "must be > 0");
  if (p.integer("eos") < 0) throw bad("eos", p, "must be >= 0");
  if (p.integer("hg") < 0) throw bad("hg", p, "must be >= 0");
  const int n = hex ? static_cast<int>(std::clamp<std::int64_t>(p.integer("n"), -1, 100000)) : 0;
  if (hex && (n < 4 || n % 2 || n > 400)) throw bad("n", p, "needs an even number of cells across, from 4 to 400");
  const double dx = hex ? 0 : positive(p, "dx");
  only_for(p, "cslh", !hex, "--form sph");
  if (!hex) positive(p, "cslh");

  if (!file) {
    Body& b = s.body;
    b.shape = s.shape == "sphere" ? BodyShape::sphere : s.shape == "rcc" ? BodyShape::rcc : BodyShape::fsp;
    const double d_def = s.shape == "sphere" ? kSphereDiameter : s.shape == "rcc" ? kRccDiameter : kFspDiameter;
    b.diameter = p.is_auto("diameter") ? d_def : positive(p, "diameter");
    b.length = s.shape == "sphere" ? b.diameter : p.is_auto("length") ? (s.shape == "rcc" ? kRccLength : kFspLength) : positive(p, "length");
    if (b.shape == BodyShape::fsp) {
      b.bevel = p.real("bevel");
      if (!(b.bevel > 0 && b.bevel < 90)) throw bad("bevel", p, "must lie in (0, 90) degrees");
      if (p.is_auto("land")) {
        const auto w = fsp_land_for_mass(kFspMass, b.diameter, b.length, b.bevel, s.rho);
        if (!w)
          throw bad("land", p, "no land width gives 1.10 g at rho " + p.text("rho") + " with this diameter, length and bevel: set --land");
        b.land = *w;
      } else {
        b.land = p.real("land");
        if (!(b.land >= 0 && b.land < b.diameter)) throw bad("land", p, "must lie in [0, diameter)");
      }
      if (!(b.bevel_depth() < b.length)) throw bad("length", p, "the bevels (" + fmt("%.4g", b.bevel_depth()) + " mm deep) need a longer body");
    }
    if (!hex && !(dx <= b.diameter / 4))
      throw bad("dx", p, "at least 4 particles across the diameter (" + fmt("%g", b.diameter) + " mm) need dx <= " + fmt("%g", b.diameter / 4));
  }

  // --- the model: hexahedra or particles, placed
  Placement pl;
  pl.yaw = s.yaw;
  HexMesh mesh;
  std::vector<Vec3> particles;
  double geometric_volume = 0;  // of the model's part
  std::optional<FileBody> fb;
  double lowest = 0, highest = 0;
  if (file) {
    if (p.text("file").empty()) throw std::invalid_argument("--shape file needs --file PATH (a STEP or STL file)");
    FileBodyRequest r;
    r.path = p.text("file");
    r.scale = positive(p, "scale");
    r.yaw = s.yaw, r.gap = s.gap, r.sym = s.sym, r.hexes = hex, r.n = n, r.dx = dx;
    fb = file_body(r);
    g.warnings.insert(g.warnings.end(), fb->warnings.begin(), fb->warnings.end());
    geometric_volume = fb->model_volume;
    lowest = fb->lowest, highest = fb->highest;
    if (hex) mesh = std::move(fb->hex);
    else {
      const double smallest = std::min({fb->extent[0], fb->extent[1], fb->extent[2]});
      if (!(dx <= smallest / 4))
        throw bad("dx", p, "at least 4 particles across the body's smallest extent (" + fmt("%g", smallest) + " mm) need dx <= " + fmt("%g", smallest / 4));
      const TetLocator loc(fb->tet_nodes, fb->tets);
      double xlo = 0, xhi = 0, ylo = 0, yhi = 0;
      for (const auto& x : fb->tet_nodes) xlo = std::min(xlo, x[0]), xhi = std::max(xhi, x[0]), ylo = std::min(ylo, x[1]), yhi = std::max(yhi, x[1]);
      const long i0 = static_cast<long>(std::floor(xlo / dx)) - 1, i1 = static_cast<long>(std::ceil(xhi / dx)) + 1;
      const long j0 = static_cast<long>(std::floor(ylo / dx)) - 1, j1 = static_cast<long>(std::ceil(yhi / dx)) + 1;
      const long nk = static_cast<long>(std::ceil((highest - lowest) / dx)) + 1;
      for (long k = 0; k < nk; ++k)
        for (long j = s.sym == Symmetry::full ? j0 : 0; j <= j1; ++j)
          for (long i = s.sym == Symmetry::quarter ? 0 : i0; i <= i1; ++i) {
            const Vec3 c{(static_cast<double>(i) + 0.5) * dx, (static_cast<double>(j) + 0.5) * dx, s.gap + (static_cast<double>(k) + 0.5) * dx};
            if (loc.contains(c)) particles.push_back(c);
          }
    }
  } else {
    const Body& b = s.body;
    pl.zc_body = b.centroid_z();
    pl.zc_placed = s.gap - b.lowest_after_yaw(s.yaw);
    lowest = s.gap;
    highest = pl.zc_placed - b.lowest_after_yaw(s.yaw + 180);
    geometric_volume = b.volume() / factor;
    if (hex) {
      mesh = body_hexes(b, n);
      for (auto& x : mesh.nodes) x = pl.place(x);
      cut_to_symmetry(mesh, s.sym);
    } else {
      // Cells of side dx: centres half a spacing off the symmetry planes, layers from the nose up.
      const double reach = std::sqrt(b.radius() * b.radius() + std::max(pl.zc_body, b.length - pl.zc_body) * std::max(pl.zc_body, b.length - pl.zc_body));
      const long nxy = static_cast<long>(std::ceil(reach / dx)) + 1, nk = static_cast<long>(std::ceil((highest - lowest) / dx)) + 1;
      for (long k = 0; k < nk; ++k)
        for (long j = s.sym == Symmetry::full ? -nxy : 0; j < nxy; ++j)
          for (long i = s.sym == Symmetry::quarter ? 0 : -nxy; i < nxy; ++i) {
            const Vec3 c{(static_cast<double>(i) + 0.5) * dx, (static_cast<double>(j) + 0.5) * dx, s.gap + (static_cast<double>(k) + 0.5) * dx};
            const Vec3 q = pl.body(c);
            if (b.inside(q[0], q[1], q[2])) particles.push_back(c);
          }
    }
  }
  if (hex && mesh.hexes.empty()) throw std::runtime_error("the projectile mesh has no hexahedra");
  if (!hex && particles.empty()) throw std::invalid_argument("--dx " + p.text("dx") + ": no particle centre falls inside the body");
  const std::int64_t count = static_cast<std::int64_t>(hex ? std::max(mesh.nodes.size(), mesh.hexes.size()) : particles.size());
  if (idbase + count + 2 > kLargestId)
    throw bad("idbase", p, "ids up to " + std::to_string(idbase + count) + " do not fit the 8-column id fields");

  // --- the deck
  MeshDeck& d = g.deck;
  const std::string what = file ? "file " + p.text("file") : s.body.describe();
  MeshPart mp;
  mp.id = part, mp.section = part, mp.material = mid, mp.eos = p.integer("eos"), mp.hourglass = p.integer("hg");
  // A heading LS-DYNA reads whole (70 columns): the shape and its sizes, the rest is in the header.
  std::string title = "projectile " + (file ? std::filesystem::path(p.text("file")).filename().string()
                                            : s.shape + " D " + fmt("%g", s.body.diameter) +
                                                  (s.shape == "sphere" ? "" : " L " + fmt("%g", s.body.length)) +
                                                  (s.shape == "fsp" ? " W " + fmt("%.4g", s.body.land) : ""));
  title += ", " + s.form + ", " + p.text("sym");
  mp.title = title.substr(0, 70);
  d.parts.push_back(mp);
  d.header.push_back("projectile: " + what + ", " + (hex ? "hexahedra" : "SPH particles") + ", " + p.text("sym"));
  if (s.shape == "fsp")
    d.header.push_back("FSP after MIL-DTL-46593 (.22 calibre, 1.1 g): land width " + (p.is_auto("land") ? std::string("solved for 1.10 g at rho") : std::string("set by --land")) +
                       " (no drawing value is used; see meshes/README.md)");
  d.header.push_back("flight along -z; plate front face z = 0; nose at z = " + fmt("%g", s.gap) + " mm, axis on x = y = 0" +
                     (s.yaw != 0 ? ", yaw " + fmt("%g", s.yaw) + " deg about y" : ""));
  if (s.sym != Symmetry::full)
    d.header.push_back(std::string("symmetry planes: ") + (s.sym == Symmetry::quarter ? "x = 0 and y = 0" : "y = 0") +
                       (hex ? " (node sets, *BOUNDARY_SPC_SET)" : " (*BOUNDARY_SPH_SYMMETRY_PLANE)"));

  SummaryJson& sm = g.summary;
  sm.text("kind", "projectile").text("shape", s.shape).text("form", s.form).text("sym", p.text("sym")).text("description", what);
  SummaryJson& geo = sm.object("geometry");
  if (!file) {
    geo.num("diameter", s.body.diameter).num("length", s.body.length);
    if (s.shape == "fsp") geo.num("land", s.body.land).num("bevel", s.body.bevel).num("bevel_depth", s.body.bevel_depth());
  } else {
    geo.text("format", fb->format).num("extent_x", fb->extent[0]).num("extent_y", fb->extent[1]).num("extent_z", fb->extent[2]);
  }
  geo.num("yaw", s.yaw).num("gap", s.gap);

  Moments model;  // of what the deck holds: volume (hexes) or mass (particles)
  const double c = p_wave_speed(e, pr, s.rho);
  if (hex) {
    for (std::size_t i = 0; i < mesh.nodes.size(); ++i) d.nodes.push_back({idbase + 1 + static_cast<std::int64_t>(i), mesh.nodes[i]});
    for (std::size_t k = 0; k < mesh.hexes.size(); ++k) {
      MeshHex h;
      h.id = idbase + 1 + static_cast<std::int64_t>(k), h.part = part;
      for (std::size_t a = 0; a < 8; ++a) h.nodes[a] = idbase + 1 + mesh.hexes[k][a];
      d.hexes.push_back(h);
    }
    const HexStats st = hex_stats(mesh);
    model.volume = st.volume, model.first = st.first, model.second = st.second;
    if (st.nonpositive > 0)
      throw std::runtime_error(std::to_string(st.nonpositive) + " hexahedra have a corner with a non-positive Jacobian (worst " +
                               fmt("%.3g", st.min_quality) + ", element " + std::to_string(idbase + 1 + static_cast<std::int64_t>(st.worst)) + ")");
    sm.object("counts").count("nodes", static_cast<std::int64_t>(mesh.nodes.size())).count("hexahedra", static_cast<std::int64_t>(mesh.hexes.size()));
    sm.object("hexahedra").num("min_scaled_jacobian", st.min_quality).flag("jacobians_positive", st.nonpositive == 0)
        .count("worst_element", idbase + 1 + static_cast<std::int64_t>(st.worst)).num("smallest_edge", st.min_edge).num("largest_edge", st.max_edge);
    sm.object("time_step").num("modulus", e).num("poisson", pr).num("wave_speed", c).num("hex_length", st.min_length).num("hex", st.min_length / c)
        .count("hex_element", idbase + 1 + static_cast<std::int64_t>(st.shortest));
    // Symmetry: the nodes on each plane, fixed normal to it.
    const double tol = 1e-9 * std::max(1.0, highest - lowest);
    std::int64_t set_id = idbase;
    for (int axis = 0; axis < 2; ++axis) {
      if (axis == 0 && s.sym != Symmetry::quarter) continue;
      if (s.sym == Symmetry::full) break;
      MeshNodeSet ns;
      ns.id = ++set_id;
      ns.title = std::string("projectile symmetry plane ") + (axis == 0 ? "x" : "y") + " = 0";
      for (std::size_t i = 0; i < mesh.nodes.size(); ++i)
        if (std::fabs(mesh.nodes[i][static_cast<std::size_t>(axis)]) <= tol) ns.nodes.push_back(idbase + 1 + static_cast<std::int64_t>(i));
      MeshSpc spc;
      spc.set = ns.id, spc.dof[axis] = true;
      spc.comment = std::string("symmetry: the projectile's nodes on ") + (axis == 0 ? "x" : "y") + " = 0 move in the plane";
      sm.object("counts").count(axis == 0 ? "symmetry_x_nodes" : "symmetry_y_nodes", static_cast<std::int64_t>(ns.nodes.size()));
      d.node_sets.push_back(std::move(ns));
      if (p.text("spc") == "yes") d.spcs.push_back(spc);
    }
  } else {
    const double pm = s.rho * geometric_volume / static_cast<double>(particles.size());
    for (std::size_t i = 0; i < particles.size(); ++i) {
      d.nodes.push_back({idbase + 1 + static_cast<std::int64_t>(i), particles[i]});
      d.particles.push_back({idbase + 1 + static_cast<std::int64_t>(i), part, pm});
      model.volume += pm;
      for (std::size_t a = 0; a < 3; ++a) {
        model.first[a] += pm * particles[i][a];
        for (std::size_t b = 0; b < 3; ++b) model.second[a][b] += pm * particles[i][a] * particles[i][b];
      }
    }
    if (s.sym == Symmetry::quarter) d.symmetry_planes.push_back({{0, 0, 0}, {1, 0, 0}});
    if (s.sym != Symmetry::full) d.symmetry_planes.push_back({{0, 0, 0}, {0, 1, 0}});
    const double lattice = static_cast<double>(particles.size()) * dx * dx * dx;
    sm.object("counts").count("particles", static_cast<std::int64_t>(particles.size()));
    sm.object("particles").num("dx", dx).num("mass", pm).num("lattice_volume", lattice).num("geometric_volume", geometric_volume)
        .num("lattice_over_geometric", lattice / geometric_volume).num("mass_over_rho_dx3", pm / (s.rho * dx * dx * dx));
    sm.object("time_step").num("modulus", e).num("poisson", pr).num("wave_speed", c).num("cslh", p.real("cslh")).num("sph", p.real("cslh") * dx / c);
  }

  // --- what the deck weighs, as the whole body it stands for
  const Moments whole = whole_body(model, s.sym);
  const double mass = hex ? s.rho * whole.volume : whole.volume, volume = hex ? whole.volume : whole.volume / s.rho;
  const double full_geometric = geometric_volume * factor;
  Vec3 com{};
  for (std::size_t i = 0; i < 3; ++i) com[i] = whole.first[i] / whole.volume;
  Mat3 inertia{};
  if (hex) inertia = inertia_about_centre(s.rho, whole.volume, whole.first, whole.second);
  else inertia = inertia_about_centre(1.0, whole.volume, whole.first, whole.second);  // point masses
  double zmin = 0, zmax = 0;
  for (std::size_t i = 0; i < d.nodes.size(); ++i) {
    zmin = i ? std::min(zmin, d.nodes[i].x[2]) : d.nodes[i].x[2];
    zmax = i ? std::max(zmax, d.nodes[i].x[2]) : d.nodes[i].x[2];
  }
  geo.num("nose_z", lowest).num("tail_z", highest).num("length_along_flight", highest - lowest).num("lowest_node_z", zmin).num("highest_node_z", zmax);

  SummaryJson& vol = sm.object("volumes");
  vol.num("model", hex ? model.volume : model.volume / s.rho).num("whole_body", volume).num("geometric", full_geometric)
      .num("relative_error", volume / full_geometric - 1);
  if (!hex) vol.text("note", "particles: their mass over rho (equal shares of the geometric mass)");
  SummaryJson& ms = sm.object("masses");
  ms.num("model", mass / factor).num("whole_body", mass).num("grams", mass * 1e3).num("geometric", s.rho * full_geometric)
      .num("relative_error", mass / (s.rho * full_geometric) - 1);
  put_vec(sm.object("centre_of_mass"), com);
  SummaryJson& in = sm.object("inertia");
  in.text("about", std::string("the whole body's centre of mass, kg mm2") + (hex ? "" : " (point masses)"));
  put_tensor(in, inertia);
  const auto pv = principal(inertia);
  in.object("principal").num("i1", pv[0]).num("i2", pv[1]).num("i3", pv[2]);
  std::optional<Mat3> exact;
  Vec3 exact_com{0, 0, pl.zc_placed};
  if (!file) {
    if (auto i = s.body.inertia(s.rho)) exact = rotate_about_y(*i, s.yaw);
  } else {
    exact_com = fb->centroid;
    if (fb->unit_inertia) {
      exact = *fb->unit_inertia;
      for (auto& row : *exact)
        for (auto& v : row) v *= s.rho;
    }
  }
  put_vec(sm.object("centre_of_mass").object("geometric"), exact_com);
  if (exact) {
    put_tensor(in.object("geometric"), *exact);
    const auto pe = principal(*exact);
    in.object("geometric").object("principal").num("i1", pe[0]).num("i2", pe[1]).num("i3", pe[2]);
    in.num("relative_error", tensor_difference(inertia, *exact));
  }
  d.header.push_back("mass " + fmt("%.6g", mass * 1e3) + " g (geometric " + fmt("%.6g", s.rho * full_geometric * 1e3) + " g" +
                     (s.sym == Symmetry::full ? "" : ", whole body") + "); " +
                     (hex ? std::to_string(mesh.hexes.size()) + " hexahedra" : std::to_string(particles.size()) + " particles of " + fmt("%.6g", mass / factor / static_cast<double>(particles.size())) + " kg"));
  return g;
}

}  // namespace

CRATER_MESH_KIND("projectile", "a sphere, RCC, 1.1 g FSP or a STEP/STL body as hexahedra or SPH particles, nose down above the plate",
                 kParams, generate)

}  // namespace crater::meshes
