// crater mesh plate: the plate's hexahedra and particles fill it exactly, the counts are the
// layout's formulas (the default quarter plate is the thesis's: 145 800 particles, about 62 000
// hexahedra), every tie slave binds, the symmetry sets lie on their planes, and the mesh reads
// back through crater's own deck reader with the sets and cards it names.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "meshes/mesh_cache.hpp"
#include "meshes/plate_layout.hpp"
#include "support/mesh_test_support.hpp"
#include "support/test_support.hpp"

namespace crater {
namespace {

using meshes::MeshParams;

const meshes::MeshKind& plate() { return test::mesh_kind("plate"); }

MeshParams params(std::initializer_list<std::pair<const char*, const char*>> set) { return test::mesh_params(plate(), set); }

double json_number(const meshes::SummaryJson& s, const std::string& key) { return test::summary_number(s, key); }

const meshes::MeshNodeSet* node_set(const meshes::MeshDeck& d, std::int64_t id) {
  for (const auto& s : d.node_sets)
    if (s.id == id) return &s;
  return nullptr;
}

TEST(MeshPlate, DefaultQuarterPlateCountsVolumesAndTie) {
  const MeshParams p(plate().params);
  const auto L = meshes::plate_layout(p);
  const auto g = plate().generate(p);
  // The layout: 18 elements of 3 mm along the 54 mm core side, n outward, 17 layers.
  ASSERT_EQ(L.x.intervals.size(), 2u);
  const long nc = L.x.intervals[0].divisions, no = L.x.intervals[1].divisions, nz = L.z_divisions;
  EXPECT_EQ(nc, 18);
  EXPECT_EQ(nz, 17);
  EXPECT_EQ(static_cast<long>(g.deck.hexes.size()), (2 * nc * no + no * no) * nz);
  // The thesis's quarter model: 145 800 particles (54 x 54 x 50 at 1 mm) and 62 000 hexahedra.
  EXPECT_EQ(g.deck.particles.size(), 145800u);
  EXPECT_NEAR(static_cast<double>(g.deck.hexes.size()), 62000, 0.05 * 62000);
  // Volumes: hexahedra + particles = the quarter plate, to round-off.
  EXPECT_NEAR(json_number(g.summary, "volumes.model"), 250.0 * 250.0 * 50.0, 1e-6);
  EXPECT_LT(std::fabs(json_number(g.summary, "volumes.relative_error")), 1e-9);
  // SPH mass = rho x the core's volume.
  double m = 0;
  for (const auto& q : g.deck.particles) m += q.mass;
  // (each particle exactly rho dx^3; the sum of 145 800 of them rounds by at most N eps = 1.6e-11)
  EXPECT_NEAR(m, 2.3e-6 * 54 * 54 * 50, 2e-11 * m);
  // The tie: the outer layer of two core sides, and the hex faces on them; all bound at 0.5 mm.
  EXPECT_EQ(node_set(g.deck, 1)->nodes.size(), static_cast<std::size_t>((54 + 54 - 1) * 50));
  ASSERT_EQ(g.deck.segment_sets.size(), 1u);
  EXPECT_EQ(static_cast<long>(g.deck.segment_sets[0].segments.size()), 2 * nc * nz);
  EXPECT_EQ(g.summary.value("tie.bound"), g.summary.value("tie.slaves"));
  EXPECT_NEAR(json_number(g.summary, "tie.largest_offset"), 0.5, 1e-9);
  // Quality: a structured, graded mesh of boxes.
  EXPECT_EQ(g.summary.value("hexahedra.jacobians_positive"), "true");
  EXPECT_NEAR(json_number(g.summary, "hexahedra.min_scaled_jacobian"), 1.0, 1e-9);
}

TEST(MeshPlate, NodeCountIsTheBlockFormula) {
  const MeshParams p(plate().params);
  const auto L = meshes::plate_layout(p);
  const auto g = plate().generate(p);
  const long nc = L.x.intervals[0].divisions, no = L.x.intervals[1].divisions, nz = L.z_divisions;
  // Nodes of one layer: the (nc + no + 1)^2 grid less the core's nc x nc interior-and-axis nodes
  // (the core block's nodes off its two outer sides).
  const long per_layer = (nc + no + 1) * (nc + no + 1) - nc * nc;
  EXPECT_EQ(static_cast<long>(g.deck.nodes.size() - g.deck.particles.size()), per_layer * (nz + 1));
}

TEST(MeshPlate, OuterElementsGrowFromTheCoreBoundary) {
  const MeshParams p(plate().params);
  const auto g = plate().generate(p);
  std::set<double> xs;
  for (std::size_t i = 0; i + g.deck.particles.size() < g.deck.nodes.size(); ++i) {
    const auto& x = g.deck.nodes[i].x;
    if (x[1] == 0 && x[2] == -50) xs.insert(x[0]);
  }
  std::vector<double> v(xs.begin(), xs.end());
  ASSERT_GT(v.size(), 20u);
  // On y = 0 the hexahedra start at the core boundary, x = 54, with an element of `hex` (3 mm).
  EXPECT_EQ(v[0], 54.0);
  EXPECT_NEAR(v[1] - v[0], 3.0, 5e-8);  // gmsh places progression nodes to about 1e-8 (9e-9 seen)
  double largest_ratio = 0;
  for (std::size_t i = 1; i + 1 < v.size(); ++i) largest_ratio = std::max(largest_ratio, (v[i + 1] - v[i]) / (v[i] - v[i - 1]));
  EXPECT_LE(largest_ratio, 1.015 + 1e-9);
  EXPECT_GT(largest_ratio, 1.0);
  EXPECT_NEAR(v.back(), 250.0, 1e-9);
}

TEST(MeshPlate, SymmetrySetsLieOnTheirPlanesWithTheirCards) {
  const auto g = plate().generate(params({{"size", "200x160x20"}, {"core", "40"}, {"hex", "4"}}));
  ASSERT_EQ(g.deck.symmetry_planes.size(), 2u);
  ASSERT_EQ(g.deck.spcs.size(), 2u);
  std::map<std::int64_t, meshes::Vec3> at;
  for (const auto& n : g.deck.nodes) at[n.id] = n.x;
  for (int axis = 0; axis < 2; ++axis) {
    const auto* s = node_set(g.deck, 2 + axis);
    ASSERT_NE(s, nullptr);
    EXPECT_FALSE(s->nodes.empty());
    for (auto id : s->nodes) EXPECT_EQ(at[id][static_cast<std::size_t>(axis)], 0.0) << id;
    // Every hex node on the plane is in the set.
    std::size_t on = 0;
    for (std::size_t i = 0; i + g.deck.particles.size() < g.deck.nodes.size(); ++i) on += g.deck.nodes[i].x[static_cast<std::size_t>(axis)] == 0;
    EXPECT_EQ(on, s->nodes.size());
    EXPECT_TRUE(g.deck.spcs[static_cast<std::size_t>(axis)].dof[axis]);
    EXPECT_FALSE(g.deck.spcs[static_cast<std::size_t>(axis)].dof[1 - axis]);
    EXPECT_EQ(g.deck.symmetry_planes[static_cast<std::size_t>(axis)].head[static_cast<std::size_t>(axis)], 1.0);
  }
  // No particle on or beyond a plane: the lattice starts half a spacing in.
  for (std::size_t i = g.deck.nodes.size() - g.deck.particles.size(); i < g.deck.nodes.size(); ++i) {
    EXPECT_GE(g.deck.nodes[i].x[0], 0.5 - 1e-12);
    EXPECT_GE(g.deck.nodes[i].x[1], 0.5 - 1e-12);
  }
}

TEST(MeshPlate, HalfAndFullPlatesFillTheirVolume) {
  for (const char* sym : {"half", "full"}) {
    const auto g = plate().generate(params({{"sym", sym}, {"size", "200x160x20"}, {"core", "40"}, {"hex", "4"}, {"dx", "2"}}));
    const double model = 200.0 * (std::string(sym) == "half" ? 80.0 : 160.0) * 20.0;
    EXPECT_NEAR(json_number(g.summary, "volumes.model"), model, 1e-9 * model) << sym;
    EXPECT_LT(std::fabs(json_number(g.summary, "volumes.relative_error")), 1e-9) << sym;
    EXPECT_EQ(g.summary.value("tie.bound"), g.summary.value("tie.slaves")) << sym;
    const std::size_t cells = std::string(sym) == "half" ? 20 * 10 * 10 : 20 * 20 * 10;
    EXPECT_EQ(g.deck.particles.size(), cells) << sym;
    EXPECT_EQ(g.deck.symmetry_planes.size(), std::string(sym) == "half" ? 1u : 0u) << sym;
    // Tie slaves: the outer layer of the core's sides that face hexahedra (four for the full
    // plate, three for the half).
    const std::size_t ring = std::string(sym) == "half" ? (20 + 2 * 10 - 2) * 10 : (4 * 20 - 4) * 10;
    EXPECT_EQ(node_set(g.deck, 1)->nodes.size(), ring) << sym;
  }
}

TEST(MeshPlate, PerturbedLatticeIsSeededBoundedAndStillTied) {
  auto positions = [](const meshes::GeneratedMesh& g) {
    std::vector<meshes::Vec3> x;
    for (std::size_t i = g.deck.nodes.size() - g.deck.particles.size(); i < g.deck.nodes.size(); ++i) x.push_back(g.deck.nodes[i].x);
    return x;
  };
  const auto base = {std::pair{"size", "100x100x10"}, std::pair{"core", "20"}, std::pair{"hex", "2"}};
  auto with = [&](const char* f, const char* seed) {
    MeshParams p(plate().params);
    for (const auto& [k, v] : base) p.set(k, v);
    p.set("perturb", f), p.set("seed", seed);
    return plate().generate(p);
  };
  const auto regular = positions(with("0", "1")), a = positions(with("0.3", "7")), b = positions(with("0.3", "7")),
             c = positions(with("0.3", "8"));
  ASSERT_EQ(a.size(), regular.size());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  double largest = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t k = 0; k < 3; ++k) largest = std::max(largest, std::fabs(a[i][k] - regular[i][k]));
  EXPECT_LE(largest, 0.3 + 1e-12);
  EXPECT_GT(largest, 0.25);  // 2000 particles x 3 axes: the bound is reached closely
  const auto g = with("0.3", "7");
  EXPECT_EQ(g.summary.value("tie.bound"), g.summary.value("tie.slaves"));
}

// The thesis's 1.5 particles/mm: a spacing written to ten digits divides the 54 mm core and the
// 50 mm thickness (81 x 81 x 75 cells, the thesis's 492 075 particles).
TEST(MeshPlate, FifteenTenthsParticlesPerMillimetre) {
  const MeshParams p = params({{"dx", "0.6666666667"}});
  const auto L = meshes::plate_layout(p);
  EXPECT_EQ(L.core_cells[0] * L.core_cells[1] * L.core_cells[2], 492075);
}

TEST(MeshPlate, BadParametersNameTheParameter) {
  auto message = [](std::initializer_list<std::pair<const char*, const char*>> set) -> std::string {
    try {
      plate().generate(params(set));
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no error)";
  };
  EXPECT_NE(message({{"core", "600"}}).find("--core 600: the SPH core must be smaller than the plate"), std::string::npos);
  EXPECT_NE(message({{"dx", "0.7"}}).find("--dx 0.7: the particle spacing must divide"), std::string::npos);
  EXPECT_NE(message({{"perturb", "0.5"}}).find("--perturb 0.5"), std::string::npos);
  EXPECT_NE(message({{"ratio", "0.9"}}).find("--ratio 0.9"), std::string::npos);
  EXPECT_NE(message({{"size", "500x0x50"}}).find("--size"), std::string::npos);
  EXPECT_THROW(params({{"thickness", "50"}}), std::invalid_argument);
  EXPECT_THROW(params({{"dx", "one"}}), std::invalid_argument);
  EXPECT_THROW(params({{"sym", "eighth"}}), std::invalid_argument);
}

TEST(MeshPlate, CacheNamesSpellTheParameters) {
  const MeshParams defaults(plate().params);
  const std::string name = meshes::cache_file_name(plate(), defaults);
  EXPECT_EQ(name.size(), std::string("plate_12345678.k").size()) << name;
  const auto p = params({{"dx", "0.50"}, {"sym", "full"}});
  const std::string named = meshes::cache_file_name(plate(), p);
  EXPECT_EQ(named.rfind("plate_sym=full_dx=0.5_", 0), 0u) << named;
  EXPECT_EQ(meshes::cache_file_name(plate(), params({{"dx", "5e-1"}, {"sym", "full"}})), named);  // canonical numbers
  const auto back = meshes::parse_cache_name("/some/dir/" + named);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->kind, &plate());
  EXPECT_EQ(back->params.canonical(), p.canonical());
  EXPECT_FALSE(meshes::parse_cache_name("plate.k"));
  EXPECT_FALSE(meshes::parse_cache_name("bolt_12345678.k"));
  EXPECT_THROW(meshes::parse_cache_name("plate_colour=red_12345678.k"), std::invalid_argument);
}

// A deck that *INCLUDEs a cache name has the mesh made when it is read, then reads it: the tie's
// sets and the symmetry cards arrive with the ids the header names.
TEST(MeshPlate, DeckIncludingACacheNameGeneratesAndReadsIt) {
  test::TempDir dir;
  const auto p = params({{"size", "100x100x10"}, {"core", "20"}, {"hex", "2"}});
  const std::string name = meshes::cache_file_name(plate(), p);
  const std::string deck = dir.write("deck.k", "*KEYWORD\n*SECTION_SOLID\n1,1\n*SECTION_SPH\n2,1.2\n*MAT_ELASTIC\n1,2.3e-6,29.4,0.15\n"
                                               "*CONTACT_TIED_NODES_TO_SURFACE_CONSTRAINED_OFFSET\n1,1,4,0\n\n1.0,1.0,-0.6\n"
                                               "*INCLUDE\n" + name + "\n*END\n");
  ASSERT_FALSE(std::filesystem::exists(dir.path() / name));
  const auto r = deck::read_deck(deck);
  ASSERT_TRUE(r->ok()) << r->diag.format_all();
  ASSERT_TRUE(std::filesystem::exists(dir.path() / name));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / (name.substr(0, name.size() - 2) + ".json")));
  const auto g = plate().generate(p);
  EXPECT_EQ(r->model.particles.size(), g.deck.particles.size());
  EXPECT_EQ(r->model.hexes.size(), g.deck.hexes.size());
  ASSERT_EQ(r->model.segment_sets.size(), 1u);
  EXPECT_EQ(r->model.segment_sets[0].segment.size(), g.deck.segment_sets[0].segments.size());
  EXPECT_EQ(r->model.node_sets.size(), 3u);
  // Read again: the cached file is used as it is (same bytes, not rewritten).
  const auto stamp = std::filesystem::last_write_time(dir.path() / name);
  const auto again = deck::read_deck(deck);
  EXPECT_TRUE(again->ok());
  EXPECT_EQ(std::filesystem::last_write_time(dir.path() / name), stamp);
}

TEST(MeshPlate, ACacheNameWithAWrongHashIsAnIncludeError) {
  test::TempDir dir;
  const std::string deck = dir.write("deck.k", "*KEYWORD\n*INCLUDE\nplate_dx=2_00000000.k\n*END\n");
  const auto r = deck::read_deck(deck);
  EXPECT_FALSE(r->ok());
  const std::string m = r->diag.format_all();
  EXPECT_NE(m.find("deck.k:3"), std::string::npos) << m;
  EXPECT_NE(m.find("its hash does not match its parameters"), std::string::npos) << m;
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "plate_dx=2_00000000.k"));
}

// Without the hash (as a deck spells a name from its *PARAMETERs): the name's parameters make
// the file, its header's parameters say whether it is current, and a file crater did not write
// is left as it is.
TEST(MeshPlate, ACacheNameWithoutTheHashIsMadeFromItsParameters) {
  const auto c = meshes::parse_cache_name("plate_size=100x100x10_core=20_hex=2_dx=2.k");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->hash, "");
  EXPECT_EQ(c->params.canonical(), params({{"size", "100x100x10"}, {"core", "20"}, {"hex", "2"}, {"dx", "2"}}).canonical());
  EXPECT_FALSE(meshes::parse_cache_name("plate_thin.k"));  // no NAME=VALUE: a user's file name
  test::TempDir dir;
  const std::string name = "plate_size=100x100x10_core=20_hex=2_dx=2.k";
  std::string error;
  ASSERT_TRUE(meshes::provide_cached_mesh((dir.path() / name).string(), error)) << error;
  EXPECT_EQ(error, "");
  const std::string made = test::file_text(dir.path() / name);
  EXPECT_NE(made.find("$ parameters: " + c->params.canonical()), std::string::npos);
  const auto stamp = std::filesystem::last_write_time(dir.path() / name);
  ASSERT_TRUE(meshes::provide_cached_mesh((dir.path() / name).string(), error));
  EXPECT_EQ(std::filesystem::last_write_time(dir.path() / name), stamp);  // current: not made again
  // Another header's parameters: made again. No crater header: the user's file, kept.
  std::string other = made;
  other.replace(other.find("dx=2;"), 5, "dx=1;");
  dir.write(name, other);
  ASSERT_TRUE(meshes::provide_cached_mesh((dir.path() / name).string(), error));
  EXPECT_EQ(test::file_text(dir.path() / name), made);
  dir.write(name, "*NODE\n       1\n");
  EXPECT_FALSE(meshes::provide_cached_mesh((dir.path() / name).string(), error));
  EXPECT_EQ(test::file_text(dir.path() / name), "*NODE\n       1\n");
}

TEST(MeshPlate, CommandLine) {
  test::TempDir dir;
  const auto help = test::run_crater("mesh plate --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--dx"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("(default 1)"), std::string::npos) << help.out;
  const auto name = test::run_crater("mesh plate --dx 2 --name-only");
  EXPECT_EQ(name.exit_code, 0);
  EXPECT_EQ(name.out, meshes::cache_file_name(plate(), params({{"dx", "2"}})) + "\n");
  const auto bad = test::run_crater("mesh plate --dx 0.7 --out " + dir.path().string());
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.out.find("--dx 0.7: the particle spacing must divide the core's side in the model (54 mm gives 77.1429 cells; --dx 0.7012987013 gives 77)"),
            std::string::npos) << bad.out;
  const auto unknown = test::run_crater("mesh plate --thickness 40");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.out.find("unknown parameter --thickness"), std::string::npos) << unknown.out;
  const std::string file = (dir.path() / "p.k").string();
  const auto ok = test::run_crater("mesh plate --size 100x100x10 --core 20 --hex 2 -o " + file);
  EXPECT_EQ(ok.exit_code, 0) << ok.out;
  EXPECT_TRUE(std::filesystem::exists(file));
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "p.json"));
  EXPECT_NE(ok.out.find("\"particles\": 1000"), std::string::npos) << ok.out;
}

}  // namespace
}  // namespace crater
