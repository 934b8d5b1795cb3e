// crater mesh projectile: the bodies' hexahedra and particles weigh what the analytic bodies
// weigh (sphere and RCC volumes within 0.5 %, inertia within 1 %, the FSP's 1.10 g within 2 %),
// every Jacobian is positive, the half and quarter models lie on the plate's symmetry planes
// with their sets there, the nose sits at the gap, bad parameters are refused by name, STEP and
// STL bodies mesh to their volume, and the file reads back through crater's deck reader.
#include <gmsh.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "fem/hex_geometry.hpp"
#include "meshes/gmsh_session.hpp"
#include "meshes/mesh_cache.hpp"
#include "support/mesh_test_support.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

using meshes::MeshParams;
constexpr double kPi = std::numbers::pi;
constexpr double kRho = 7.83e-6;

const meshes::MeshKind& projectile() { return test::mesh_kind("projectile"); }

MeshParams params(std::initializer_list<std::pair<const char*, const char*>> set) { return test::mesh_params(projectile(), set); }

double json_number(const meshes::SummaryJson& s, const std::string& key) { return test::summary_number(s, key); }

// The deck's own moments, computed here from its cards: volume (hexahedra) or mass
// (particles), centre and the second moments about the origin.
struct Moments {
  double v = 0;
  std::array<double, 3> first{};
  std::array<std::array<double, 3>, 3> second{};
  double min_quality = 1;
  std::array<double, 3> centre() const { return {first[0] / v, first[1] / v, first[2] / v}; }
  // rho (tr(S) 1 - S) about the centre, for a density rho (1 for point masses).
  double inertia(std::size_t i, std::size_t j, double rho) const {
    const auto c = centre();
    std::array<std::array<double, 3>, 3> s{};
    for (std::size_t a = 0; a < 3; ++a)
      for (std::size_t b = 0; b < 3; ++b) s[a][b] = second[a][b] - v * c[a] * c[b];
    return rho * ((i == j ? s[0][0] + s[1][1] + s[2][2] : 0.0) - s[i][j]);
  }
};

Moments deck_moments(const meshes::MeshDeck& d) {
  std::unordered_map<std::int64_t, std::array<double, 3>> x;
  for (const auto& n : d.nodes) x[n.id] = n.x;
  Moments m;
  for (const auto& h : d.hexes) {
    fem::HexNodes e{};
    for (std::size_t a = 0; a < 8; ++a) e[a] = x.at(h.nodes[a]);
    const auto mo = fem::hex_moments(e);
    m.v += mo.volume;
    for (std::size_t i = 0; i < 3; ++i) {
      m.first[i] += mo.first[i];
      for (std::size_t j = 0; j < 3; ++j) m.second[i][j] += mo.second[i][j];
    }
    m.min_quality = std::min(m.min_quality, fem::min_scaled_jacobian(e));
  }
  for (const auto& p : d.particles) {
    const auto& q = x.at(p.node);
    m.v += p.mass;
    for (std::size_t i = 0; i < 3; ++i) {
      m.first[i] += p.mass * q[i];
      for (std::size_t j = 0; j < 3; ++j) m.second[i][j] += p.mass * q[i] * q[j];
    }
  }
  return m;
}

double lowest_z(const meshes::MeshDeck& d) {
  double z = 1e300;
  for (const auto& n : d.nodes) z = std::min(z, n.x[2]);
  return z;
}

TEST(MeshProjectile, SphereHexMatchesTheSphere) {
  const auto g = projectile().generate(params({{"sym", "full"}}));
  const double r = 4, v = 4.0 / 3.0 * kPi * r * r * r, i = 0.4 * kRho * v * r * r;
  const Moments m = deck_moments(g.deck);
  EXPECT_NEAR(m.v / v, 1, 0.005);
  EXPECT_NEAR(kRho * m.v / (kRho * v), 1, 0.005);
  for (std::size_t a = 0; a < 3; ++a) {
    EXPECT_NEAR(m.inertia(a, a, kRho) / i, 1, 0.01) << a;
    for (std::size_t b = 0; b < a; ++b) EXPECT_NEAR(m.inertia(a, b, kRho) / i, 0, 1e-9);
  }
  // Centred on the axis, the nose (its south pole) on z = gap = 0.5.
  EXPECT_NEAR(m.centre()[0], 0, 1e-9);
  EXPECT_NEAR(m.centre()[1], 0, 1e-9);
  EXPECT_NEAR(m.centre()[2], 4.5, 1e-9);
  EXPECT_NEAR(lowest_z(g.deck), 0.5, 1e-12);
  EXPECT_GT(m.min_quality, 0.5);
  // The summary says the same.
  EXPECT_NEAR(json_number(g.summary, "volumes.whole_body"), m.v, 1e-9 * m.v);
  EXPECT_NEAR(json_number(g.summary, "volumes.geometric"), v, 1e-9 * v);
  EXPECT_NEAR(json_number(g.summary, "hexahedra.min_scaled_jacobian"), m.min_quality, 1e-9);  // %.10g
  EXPECT_EQ(g.summary.value("hexahedra.jacobians_positive"), "true");
  EXPECT_LT(std::fabs(json_number(g.summary, "inertia.relative_error")), 0.01);
  EXPECT_GT(json_number(g.summary, "time_step.hex"), 0);
  EXPECT_NEAR(json_number(g.summary, "geometry.nose_z"), 0.5, 1e-12);
  // Ids after idbase, the part stub as asked.
  EXPECT_EQ(g.deck.nodes.front().id, 5000001);
  EXPECT_EQ(g.deck.hexes.front().id, 5000001);
  ASSERT_EQ(g.deck.parts.size(), 1u);
  EXPECT_EQ(g.deck.parts[0].id, 3);
  EXPECT_EQ(g.deck.parts[0].section, 3);
  EXPECT_EQ(g.deck.parts[0].material, 3);
}

TEST(MeshProjectile, CylinderHexMatchesTheCylinder) {
  const auto g = projectile().generate(params({{"shape", "rcc"}, {"sym", "full"}}));
  const double r = 4, l = 8, v = kPi * r * r * l, m0 = kRho * v;
  const Moments m = deck_moments(g.deck);
  EXPECT_NEAR(m.v / v, 1, 0.005);
  EXPECT_NEAR(m.inertia(0, 0, kRho) / (m0 * (3 * r * r + l * l) / 12), 1, 0.01);
  EXPECT_NEAR(m.inertia(1, 1, kRho) / (m0 * (3 * r * r + l * l) / 12), 1, 0.01);
  EXPECT_NEAR(m.inertia(2, 2, kRho) / (m0 * r * r / 2), 1, 0.01);
  EXPECT_GT(m.min_quality, 0.5);
  // Flat face first: the whole bottom face on z = gap.
  EXPECT_NEAR(lowest_z(g.deck), 0.5, 1e-12);
  EXPECT_NEAR(m.centre()[2], 4.5, 1e-9);
  EXPECT_NEAR(json_number(g.summary, "geometry.length_along_flight"), 8, 1e-12);
}

TEST(MeshProjectile, YawTipsTheCylinderAboutY) {
  // 30 degrees about y: the lowest rim point on the gap, the length along the flight
  // L cos + D sin, and the inertia tensor rotated (Ixz = (Izz' - Ixx') sin cos).
  const auto g = projectile().generate(params({{"shape", "rcc"}, {"sym", "half"}, {"yaw", "30"}}));
  const double r = 4, l = 8, s = 0.5, c = std::sqrt(3.0) / 2, m0 = kRho * kPi * r * r * l;
  EXPECT_NEAR(lowest_z(g.deck), 0.5, 1e-9);
  EXPECT_NEAR(json_number(g.summary, "geometry.length_along_flight"), l * c + 2 * r * s, 1e-9);
  const double ia = m0 * (3 * r * r + l * l) / 12, ic = m0 * r * r / 2;
  EXPECT_NEAR(json_number(g.summary, "inertia.xz") / ((ic - ia) * s * c), 1, 0.01);
  EXPECT_LT(json_number(g.summary, "inertia.relative_error"), 0.01);
  for (const auto& n : g.deck.nodes) EXPECT_GE(n.x[1], -1e-12);
  EXPECT_THROW(projectile().generate(params({{"shape", "rcc"}, {"sym", "quarter"}, {"yaw", "10"}})), std::invalid_argument);
}

TEST(MeshProjectile, FspWeighsOnePointOneGram) {
  const auto hex = projectile().generate(params({{"shape", "fsp"}, {"sym", "full"}}));
  const Moments m = deck_moments(hex.deck);
  EXPECT_NEAR(kRho * m.v / 1.1e-3, 1, 0.02);
  EXPECT_NEAR(kRho * m.v / 1.1e-3, 1, 0.005);  // what it does: 0.14 % light at n 32
  EXPECT_GT(m.min_quality, 0.2);
  EXPECT_EQ(hex.summary.value("hexahedra.jacobians_positive"), "true");
  // The land that weighs 1.10 g at 7830 kg/m3 (scripts/make-fsp-sph: 2.6 mm).
  EXPECT_NEAR(json_number(hex.summary, "geometry.land"), 2.60, 0.01);
  EXPECT_NEAR(json_number(hex.summary, "masses.geometric"), 1.1e-3, 1e-12);
  EXPECT_NEAR(lowest_z(hex.deck), 0.5, 1e-12);
  // The chisel: nodes on the land at the gap reach |x| = W/2 and no further.
  double widest = 0;
  for (const auto& n : hex.deck.nodes)
    if (std::fabs(n.x[2] - 0.5) < 1e-12) widest = std::max(widest, std::fabs(n.x[0]));
  EXPECT_LE(widest, 1.3 + 1e-6);

  const auto sph = projectile().generate(params({{"shape", "fsp"}, {"form", "sph"}, {"sym", "full"}}));
  const Moments ms = deck_moments(sph.deck);
  EXPECT_NEAR(ms.v / 1.1e-3, 1, 1e-9);  // equal shares of the geometric mass
  EXPECT_NEAR(static_cast<double>(sph.deck.particles.size()) * 0.25 * 0.25 * 0.25 / (1.1e-3 / kRho), 1, 0.02);
}

TEST(MeshProjectile, SymmetryModelsLieOnThePlatesPlanes) {
  for (const char* shape : {"sphere", "fsp"}) {
    SCOPED_TRACE(shape);
    const auto full = projectile().generate(params({{"shape", shape}, {"sym", "full"}}));
    const auto half = projectile().generate(params({{"shape", shape}, {"sym", "half"}}));
    const auto quarter = projectile().generate(params({{"shape", shape}, {"sym", "quarter"}}));
    const double vf = deck_moments(full.deck).v;
    EXPECT_NEAR(deck_moments(half.deck).v / (vf / 2), 1, 0.005);
    EXPECT_NEAR(deck_moments(quarter.deck).v / (vf / 4), 1, 0.005);
    // As the whole body, the same as the full model.
    EXPECT_NEAR(json_number(quarter.summary, "volumes.whole_body") / vf, 1, 1e-9);
    EXPECT_NEAR(json_number(quarter.summary, "inertia.xx") / json_number(full.summary, "inertia.xx"), 1, 1e-9);
    EXPECT_TRUE(full.deck.node_sets.empty());
    EXPECT_TRUE(full.deck.spcs.empty());
    // Half: y >= 0, the set on y = 0 fixed in y; quarter: also x >= 0 and x = 0 fixed in x.
    std::unordered_map<std::int64_t, std::array<double, 3>> x;
    for (const auto& n : quarter.deck.nodes) x[n.id] = n.x;
    ASSERT_EQ(quarter.deck.node_sets.size(), 2u);
    ASSERT_EQ(quarter.deck.spcs.size(), 2u);
    for (int axis = 0; axis < 2; ++axis) {
      const auto& set = quarter.deck.node_sets[static_cast<std::size_t>(axis)];
      EXPECT_EQ(set.id, 5000001 + axis);
      EXPECT_EQ(quarter.deck.spcs[static_cast<std::size_t>(axis)].set, set.id);
      EXPECT_TRUE(quarter.deck.spcs[static_cast<std::size_t>(axis)].dof[axis]);
      EXPECT_FALSE(quarter.deck.spcs[static_cast<std::size_t>(axis)].dof[2]);
      EXPECT_GT(set.nodes.size(), 100u);
      for (auto id : set.nodes) EXPECT_NEAR(x.at(id)[static_cast<std::size_t>(axis)], 0, 1e-12);
      std::size_t on = 0;
      for (const auto& [id, p] : x) {
        EXPECT_GE(p[static_cast<std::size_t>(axis)], -1e-12);
        on += std::fabs(p[static_cast<std::size_t>(axis)]) < 1e-12;
      }
      EXPECT_EQ(on, set.nodes.size());
    }
    ASSERT_EQ(half.deck.node_sets.size(), 1u);
    EXPECT_TRUE(half.deck.spcs[0].dof[1]);
    EXPECT_FALSE(half.deck.spcs[0].dof[0]);
  }
}

TEST(MeshProjectile, SphSphereSharesTheMassEqually) {
  const auto g = projectile().generate(params({{"form", "sph"}, {"sym", "full"}}));
  const double r = 4, v = 4.0 / 3.0 * kPi * r * r * r, dx = 0.25;
  ASSERT_FALSE(g.deck.particles.empty());
  EXPECT_TRUE(g.deck.hexes.empty());
  double m = 0;
  for (const auto& p : g.deck.particles) {
    m += p.mass;
    EXPECT_EQ(p.mass, g.deck.particles[0].mass);
    EXPECT_EQ(p.part, 3);
  }
  EXPECT_NEAR(m, kRho * v, 1e-12 * m);
  // About V / dx^3 particles (the staircase of cells: 17 256 here, 0.6 % over).
  EXPECT_NEAR(static_cast<double>(g.deck.particles.size()) / (v / (dx * dx * dx)), 1, 0.01);
  for (const auto& n : g.deck.nodes) EXPECT_LE(n.x[0] * n.x[0] + n.x[1] * n.x[1] + (n.x[2] - 4.5) * (n.x[2] - 4.5), r * r);
  // Cell centres: half a spacing off the planes and off the gap.
  EXPECT_NEAR(lowest_z(g.deck), 0.5 + dx / 2, 1e-12);
  // The quarter is exactly a quarter of the particles, with its two symmetry planes.
  const auto q = projectile().generate(params({{"form", "sph"}}));
  EXPECT_EQ(4 * q.deck.particles.size(), g.deck.particles.size());
  ASSERT_EQ(q.deck.symmetry_planes.size(), 2u);
  EXPECT_EQ(q.deck.symmetry_planes[0].head, (meshes::Vec3{1, 0, 0}));
  EXPECT_EQ(q.deck.symmetry_planes[1].head, (meshes::Vec3{0, 1, 0}));
  for (const auto& n : q.deck.nodes) EXPECT_TRUE(n.x[0] > 0 && n.x[1] > 0);
  EXPECT_TRUE(q.deck.spcs.empty());
  EXPECT_NEAR(q.deck.particles[0].mass, g.deck.particles[0].mass, 1e-12 * q.deck.particles[0].mass);
}

// The message of what `p` throws (of type E), or "" when nothing is thrown.
template <class E>
std::string thrown(const MeshParams& p) {
  try {
    projectile().generate(p);
  } catch (const E& e) {
    return e.what();
  }
  return "";
}

TEST(MeshProjectile, BadParametersAreRefusedByName) {
  const std::pair<MeshParams, std::string> cases[] = {
      {params({{"diameter", "-1"}}), "--diameter -1"},
      {params({{"diameter", "0"}}), "--diameter 0"},
      {params({{"form", "sph"}, {"dx", "3"}}), "--dx 3"},
      {params({{"form", "sph"}, {"dx", "0"}}), "--dx 0"},
      {params({{"shape", "rcc"}, {"yaw", "5"}}), "--yaw 5"},  // the default model is a quarter
      {params({{"yaw", "5"}, {"sym", "full"}}), "--yaw 5"},   // a sphere has no axis
      {params({{"shape", "rcc"}, {"yaw", "90"}, {"sym", "full"}}), "--yaw 90"},
      {params({{"gap", "0"}}), "--gap 0"},
      {params({{"gap", "-0.2"}}), "--gap -0.2"},
      {params({{"n", "7"}}), "--n 7"},
      {params({{"n", "2"}}), "--n 2"},
      {params({{"length", "4"}}), "--length 4"},          // a sphere
      {params({{"shape", "rcc"}, {"land", "1"}}), "--land 1"},
      {params({{"shape", "fsp"}, {"land", "6"}}), "--land 6"},
      {params({{"shape", "fsp"}, {"length", "1"}, {"land", "2.6"}}), "--length 1"},  // shorter than the bevels
      {params({{"shape", "fsp"}, {"rho", "1e-6"}}), "--land auto"},  // no width weighs 1.1 g
      {params({{"dx", "0.5"}}), "--dx 0.5"},             // a hex model
      {params({{"shape", "file"}}), "--file"},
      {params({{"rho", "0"}}), "--rho 0"},
      {params({{"poisson", "0.5"}}), "--poisson 0.5"},
      {params({{"idbase", "99999000"}}), "--idbase 99999000"},
  };
  for (const auto& [p, name] : cases) {
    const std::string m = thrown<std::invalid_argument>(p);
    EXPECT_NE(m.find(name), std::string::npos) << p.canonical() << ": '" << m << "'";
  }
  // A choice outside its list is refused when it is set.
  MeshParams p(projectile().params);
  EXPECT_THROW(p.set("shape", "cone"), std::invalid_argument);
  // A file that is not there, or that gmsh cannot read, names the file.
  test::TempDir dir;
  const std::string junk = dir.write("junk.step", "not a STEP file\n");
  for (const std::string& f : {junk, (dir.path() / "missing.stl").string()}) {
    MeshParams q = params({{"shape", "file"}});
    q.set("file", f);
    const std::string m = thrown<std::runtime_error>(q);
    EXPECT_NE(m.find(f), std::string::npos) << m;
  }
}

// A 2 x 4 x 6 mm box and an 8 mm sphere written by gmsh: STEP solids and an STL surface.
void write_shapes(const std::filesystem::path& dir) {
  meshes::GmshSession s("shapes");
  gmsh::model::occ::addBox(10, 20, 30, 2, 4, 6);
  gmsh::model::occ::synchronize();
  gmsh::write((dir / "box.step").string());
  gmsh::option::setNumber("Mesh.MeshSizeMax", 1.0);
  gmsh::model::mesh::generate(2);
  gmsh::write((dir / "box.stl").string());
  gmsh::clear();
  gmsh::model::add("sphere");
  gmsh::model::occ::addSphere(0, 0, 0, 4);
  gmsh::model::occ::synchronize();
  gmsh::write((dir / "sphere.step").string());
}

TEST(MeshProjectile, StepAndStlBodiesMeshToTheirVolume) {
  test::TempDir dir;
  write_shapes(dir.path());
  for (const char* f : {"box.step", "box.stl"}) {
    SCOPED_TRACE(f);
    MeshParams hex = params({{"shape", "file"}, {"sym", "full"}, {"n", "16"}});
    hex.set("file", (dir.path() / f).string());
    const auto g = projectile().generate(hex);
    const Moments m = deck_moments(g.deck);
    EXPECT_NEAR(m.v, 48, 1e-9);  // flat faces: exact
    EXPECT_GT(m.min_quality, 0);
    EXPECT_NEAR(m.centre()[0], 0, 1e-9);
    EXPECT_NEAR(m.centre()[1], 0, 1e-9);
    EXPECT_NEAR(lowest_z(g.deck), 0.5, 1e-9);
    EXPECT_NEAR(json_number(g.summary, "volumes.geometric"), 48, 1e-6);
    // I_zz of the box: m (a^2 + b^2) / 12.
    EXPECT_NEAR(m.inertia(2, 2, kRho) / (kRho * 48 * (4 + 16) / 12.0), 1, 1e-9);
    EXPECT_NEAR(json_number(g.summary, "inertia.geometric.zz") / (kRho * 48 * (4 + 16) / 12.0), 1, 1e-6);

    // gmsh runs on one thread: the same file gives the same mesh.
    const auto again = projectile().generate(hex);
    ASSERT_EQ(again.deck.nodes.size(), g.deck.nodes.size());
    for (std::size_t i = 0; i < g.deck.nodes.size(); ++i) ASSERT_EQ(again.deck.nodes[i].x, g.deck.nodes[i].x) << i;
    for (std::size_t i = 0; i < g.deck.hexes.size(); ++i) ASSERT_EQ(again.deck.hexes[i].nodes, g.deck.hexes[i].nodes) << i;

    MeshParams sph = params({{"shape", "file"}, {"sym", "full"}, {"form", "sph"}, {"dx", "0.5"}});
    sph.set("file", (dir.path() / f).string());
    const auto s = projectile().generate(sph);
    EXPECT_EQ(s.deck.particles.size(), 4u * 8u * 12u);  // the box's cells at 0.5 mm
  }
  // A STEP sphere, quarter: a quarter of the sphere's volume within 0.5 %, sets on its planes.
  MeshParams q = params({{"shape", "file"}, {"n", "16"}});
  q.set("file", (dir.path() / "sphere.step").string());
  const auto g = projectile().generate(q);
  const double v = 4.0 / 3.0 * kPi * 64;
  EXPECT_NEAR(deck_moments(g.deck).v / (v / 4), 1, 0.005);
  ASSERT_EQ(g.deck.node_sets.size(), 2u);
  EXPECT_GT(g.deck.node_sets[0].nodes.size(), 20u);
  EXPECT_NEAR(json_number(g.summary, "volumes.geometric"), v, 1e-6 * v);
  // An STL cannot be cut on the planes.
  MeshParams stl = params({{"shape", "file"}});
  stl.set("file", (dir.path() / "box.stl").string());
  EXPECT_NE(thrown<std::invalid_argument>(stl).find("--sym quarter"), std::string::npos);
}

std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(MeshProjectile, FilesReadBackAndRepeatByteForByte) {
  test::TempDir dir;
  const char* solid = "*KEYWORD\n*CONTROL_TERMINATION\n0.01\n*SECTION_SOLID\n3,1\n*MAT_ELASTIC\n3,7.83e-6,210.0,0.3\n*INCLUDE\n%s\n*END\n";
  const char* sph = "*KEYWORD\n*CONTROL_TERMINATION\n0.01\n*SECTION_SPH\n3,1.2\n*MAT_ELASTIC\n3,7.83e-6,210.0,0.3\n*INCLUDE\n%s\n*END\n";
  struct Case {
    MeshParams p;
    const char* wrapper;
  };
  const Case cases[] = {{params({}), solid}, {params({{"shape", "fsp"}, {"form", "sph"}}), sph}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.p.canonical());
    const std::string name = meshes::cache_file_name(projectile(), c.p);
    const auto g = meshes::generate_mesh_file(projectile(), c.p, (dir.path() / name).string());
    char deck[512];
    std::snprintf(deck, sizeof deck, c.wrapper, name.c_str());
    const std::string main = dir.write("main.k", deck);
    const auto r = deck::read_deck(main);
    ASSERT_TRUE(r->ok()) << r->diag.format_all();
    EXPECT_EQ(r->model.nodes.size(), g.deck.nodes.size());
    EXPECT_EQ(r->model.hexes.size(), g.deck.hexes.size());
    EXPECT_EQ(r->model.particles.size(), g.deck.particles.size());
    EXPECT_EQ(r->model.node_sets.size(), g.deck.node_sets.size());
    EXPECT_EQ(r->model.spcs.size(), g.deck.spcs.size());
    EXPECT_EQ(r->model.sph_symmetry_planes.size(), g.deck.symmetry_planes.size());
    EXPECT_NEAR(r->model.nodes.x[0], g.deck.nodes[0].x[0], 1e-6);
    // Made again: the same bytes.
    meshes::generate_mesh_file(projectile(), c.p, (dir.path() / "again.k").string());
    EXPECT_EQ(file_text(dir.path() / name), file_text(dir.path() / "again.k"));
  }
}

}  // namespace
}  // namespace crater
