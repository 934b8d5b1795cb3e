// States: the .vtu files open with VTK's own XML reader and hold the fields with the values
// the solver had; states.h5 holds the same values (read back with the HDF5 C library here,
// and with h5py by scripts/plot-state).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkSmartPointer.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <set>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "io/hdf5_states.hpp"
#include "io/vtk_states.hpp"
#include "solver/explicit.hpp"
#include "support/test_support.hpp"

namespace crater::io {
namespace {

// Runs the cube deck a few cycles with a known velocity field and keeps the final state.
struct Fixture {
  test::ReadText deck = test::read_text(test::cube_deck(
      "*MAT_PLASTIC_KINEMATIC\n2,7.85e-6,210.,0.3,0.4\n*PART\ncube 2\n2,1,2\n*NODE\n9,2,0,0\n10,2,1,0\n11,2,0,1\n12,2,1,1\n"
      "*ELEMENT_SOLID\n2,2,2,9,10,3,6,11,12,7\n*INITIAL_VELOCITY_NODE\n9,1.0\n10,1.0\n11,1.0\n12,1.0\n"
      "*CONTROL_TERMINATION\n1.0,5\n"));
  solver::State s;
  std::unique_ptr<solver::ExplicitSolver> solver;
  Fixture() {
    solver = std::make_unique<solver::ExplicitSolver>(deck->model, s);
    solver::StepObserver none;
    solver->run(none);
  }
};

TEST(States, VtkFilesOpenWithVtksReaderAndHoldTheFields) {
  Fixture fx;
  ASSERT_EQ(fx.deck.messages, "");
  test::TempDir dir;
  const auto fields = state_fields(fx.deck->model, fx.solver->setup());
  VtkStates vtk(dir.path().string(), "states", fields);
  vtk.write(fx.s);
  EXPECT_TRUE(std::filesystem::exists(dir.path() / "states.pvd"));
  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName((dir.path() / "states_000000.vtu").c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  ASSERT_EQ(g->GetNumberOfPoints(), 12);
  ASSERT_EQ(g->GetNumberOfCells(), 2);
  auto* stress = g->GetCellData()->GetArray("stress");
  ASSERT_NE(stress, nullptr);
  EXPECT_EQ(stress->GetNumberOfComponents(), 6);
  for (int e = 0; e < 2; ++e)
    for (int c = 0; c < 6; ++c) EXPECT_EQ(stress->GetComponent(e, c), fx.s.hexes.stress[6 * static_cast<std::size_t>(e) + static_cast<std::size_t>(c)]);
  auto* vel = g->GetPointData()->GetArray("velocity");
  ASSERT_NE(vel, nullptr);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(vel->GetComponent(i, 0), fx.s.nodes.vx[static_cast<std::size_t>(i)]);
  for (const char* name : {"displacement", "acceleration", "node_id"}) EXPECT_NE(g->GetPointData()->GetArray(name), nullptr) << name;
  for (const char* name : {"pressure", "von_mises", "effective_plastic_strain", "part_id", "element_id", "eroded", "back_stress_xx"})
    EXPECT_NE(g->GetCellData()->GetArray(name), nullptr) << name;
  // Deck ids: the element ids are 1 and 2 in some order, the part ids follow them.
  auto* eid = g->GetCellData()->GetArray("element_id");
  auto* pid = g->GetCellData()->GetArray("part_id");
  for (int e = 0; e < 2; ++e) EXPECT_EQ(eid->GetComponent(e, 0), pid->GetComponent(e, 0));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "states_000000.vtu.tmp"));
  // No particles, no particle series.
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "particles.pvd"));
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "particles_000000.vtu"));
}

// The cube beside a 3 x 3 x 3 lattice of MAT_PLASTIC_KINEMATIC particles (part 2, ids 101-127,
// at x, y, z = 3..5 mm), its bottom layer moving up: a few cycles of a mixed model.
struct ParticleFixture {
  static std::string deck_text() {
    std::string v = "*INITIAL_VELOCITY_NODE\n";
    for (int id = 101; id <= 109; ++id) v += std::to_string(id) + ",0.0,0.0,10.0\n";
    return test::cube_deck("*MAT_PLASTIC_KINEMATIC\n2,7.85e-6,210.,0.3,0.4\n*PART\nlattice\n2,2,2\n*SECTION_SPH\n2\n" +
                           test::sph_lattice(3, 2, "7.85e-6", 101, 3.0) + v + "*CONTROL_TERMINATION\n1.0,5\n");
  }
  test::ReadText deck = test::read_text(deck_text());
  solver::State s;
  std::unique_ptr<solver::ExplicitSolver> solver;
  ParticleFixture() {
    solver = std::make_unique<solver::ExplicitSolver>(deck->model, s);
    solver::StepObserver none;
    solver->run(none);
  }
  // The deck id of a particle (its node's id).
  long long id(std::size_t k) const {
    const auto i = static_cast<std::size_t>(s.particles.node[k]);
    return deck->model.nodes.id[static_cast<std::size_t>(solver->setup().order.model_of_node[i])];
  }
};

TEST(States, VtkParticlesAreVerticesWithTheParticleFields) {
  ParticleFixture fx;
  ASSERT_EQ(fx.deck.messages, "");
  ASSERT_EQ(fx.s.particles.n, 27u);
  test::TempDir dir;
  VtkStates vtk(dir.path().string(), "states", state_fields(fx.deck->model, fx.solver->setup()));
  vtk.write(fx.s);
  vtk.write(fx.s);
  for (const char* f : {"particles.pvd", "particles_000000.vtu", "particles_000001.vtu", "states.pvd"})
    EXPECT_TRUE(std::filesystem::exists(dir.path() / f)) << f;
  // The hexahedra's file: every node a point, the one hex a cell, no particle fields.
  auto hex_reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  hex_reader->SetFileName((dir.path() / "states_000001.vtu").c_str());
  hex_reader->Update();
  vtkUnstructuredGrid* hg = hex_reader->GetOutput();
  EXPECT_EQ(hg->GetNumberOfPoints(), 8 + 27);
  EXPECT_EQ(hg->GetNumberOfCells(), 1);
  EXPECT_EQ(hg->GetPointData()->GetArray("density"), nullptr);

  auto reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  reader->SetFileName((dir.path() / "particles_000001.vtu").c_str());
  reader->Update();
  vtkUnstructuredGrid* g = reader->GetOutput();
  ASSERT_EQ(g->GetNumberOfPoints(), 27);
  ASSERT_EQ(g->GetNumberOfCells(), 27);
  for (vtkIdType c = 0; c < 27; ++c) EXPECT_EQ(g->GetCellType(c), VTK_VERTEX);
  auto* pd = g->GetPointData();
  for (const char* name : {"particle_id", "part_id", "active", "displacement", "velocity", "acceleration", "density", "h",
                           "neighbours", "stress", "pressure", "von_mises", "effective_plastic_strain", "back_stress_xx"})
    EXPECT_NE(pd->GetArray(name), nullptr) << name;
  const auto& p = fx.s.particles;
  const auto& nd = fx.s.nodes;
  std::set<long long> ids;
  for (vtkIdType k = 0; k < 27; ++k) {
    const auto uk = static_cast<std::size_t>(k);
    const auto i = static_cast<std::size_t>(p.node[uk]);
    double x[3];
    g->GetPoint(k, x);
    EXPECT_EQ(x[0], nd.x[i]);
    EXPECT_EQ(x[2], nd.z[i]);
    EXPECT_EQ(pd->GetArray("particle_id")->GetComponent(k, 0), static_cast<double>(fx.id(uk)));
    ids.insert(static_cast<long long>(pd->GetArray("particle_id")->GetComponent(k, 0)));
    EXPECT_EQ(pd->GetArray("part_id")->GetComponent(k, 0), 2);
    EXPECT_EQ(pd->GetArray("active")->GetComponent(k, 0), p.active[uk]);
    EXPECT_EQ(pd->GetArray("density")->GetComponent(k, 0), p.rho[uk]);
    EXPECT_EQ(pd->GetArray("h")->GetComponent(k, 0), p.h[uk]);
    EXPECT_EQ(pd->GetArray("neighbours")->GetComponent(k, 0), p.neighbours[uk]);
    EXPECT_EQ(pd->GetArray("velocity")->GetComponent(k, 2), nd.vz[i]);
    EXPECT_EQ(pd->GetArray("effective_plastic_strain")->GetComponent(k, 0), p.plastic_strain[uk]);
    const double* sg = &p.stress[6 * uk];
    for (int c = 0; c < 6; ++c) EXPECT_EQ(pd->GetArray("stress")->GetComponent(k, c), sg[c]);
    EXPECT_DOUBLE_EQ(pd->GetArray("pressure")->GetComponent(k, 0), -(sg[0] + sg[1] + sg[2]) / 3);
  }
  EXPECT_EQ(ids.size(), 27u);
  EXPECT_EQ(*ids.begin(), 101);
  EXPECT_EQ(*ids.rbegin(), 127);
  // The run moved the lattice: the fields are the state's, not the initial ones.
  double vz_max = 0, szz_min = 0;
  for (std::size_t k = 0; k < 27; ++k) {
    vz_max = std::max(vz_max, nd.vz[static_cast<std::size_t>(p.node[k])]);
    szz_min = std::min(szz_min, p.stress[6 * k + 2]);
  }
  EXPECT_GT(vz_max, 0);
  EXPECT_LT(szz_min, 0);
}

// states.h5: the particle fields in each state's `particles` group, the hex fields where they
// were; read back with the HDF5 library and with h5py.
TEST(States, Hdf5HoldsTheParticlesInTheirGroup) {
  ParticleFixture fx;
  test::TempDir dir;
  const auto path = (dir.path() / "states.h5").string();
  {
    Hdf5States h5(path, state_fields(fx.deck->model, fx.solver->setup()), "mm ms kg");
    h5.write(fx.s);
  }
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  auto read = [f](const char* name) {
    std::vector<double> v;
    const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
    if (d < 0) return v;
    const hid_t space = H5Dget_space(d);
    v.resize(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space)));
    H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Sclose(space);
    H5Dclose(d);
    return v;
  };
  const auto& p = fx.s.particles;
  EXPECT_EQ(read("/state_000000/particles/density"), p.rho);
  EXPECT_EQ(read("/state_000000/particles/stress"), p.stress);
  const auto nb = read("/state_000000/particles/neighbours");
  ASSERT_EQ(nb.size(), 27u);
  for (std::size_t k = 0; k < 27; ++k) EXPECT_EQ(nb[k], p.neighbours[k]);
  const auto xyz = read("/state_000000/particles/coordinates");
  ASSERT_EQ(xyz.size(), 81u);
  EXPECT_EQ(xyz[3 * 5 + 1], fx.s.nodes.y[static_cast<std::size_t>(p.node[5])]);
  EXPECT_EQ(read("/state_000000/particles/back_stress_xx").size(), 27u);
  EXPECT_EQ(read("/state_000000/stress"), fx.s.hexes.stress);  // the hex's, unchanged
  H5Fclose(f);
  long sum = 0;
  for (auto c : p.neighbours) sum += c;
  const std::string cmd = "/usr/bin/python3 -c \"import h5py, sys; g = h5py.File(sys.argv[1], 'r')['state_000000/particles']; "
                          "print(int(g['neighbours'][:].sum()), g['stress'].shape, int(g['particle_id'][:].max()))\" '" +
                          path + "' 2>&1";
  FILE* py = popen(cmd.c_str(), "r");
  ASSERT_NE(py, nullptr);
  char buf[256] = {0};
  const std::string out = std::fgets(buf, sizeof buf, py) ? buf : "";
  ASSERT_EQ(pclose(py), 0) << out;
  EXPECT_EQ(out, std::to_string(sum) + " (27, 6) 127\n");
}

TEST(States, Hdf5HoldsTheSameValues) {
  Fixture fx;
  test::TempDir dir;
  const auto path = (dir.path() / "states.h5").string();
  {
    Hdf5States h5(path, state_fields(fx.deck->model, fx.solver->setup()), "mm ms kg");
    h5.write(fx.s);
    h5.write(fx.s);
  }
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  const hid_t d = H5Dopen2(f, "/state_000001/stress", H5P_DEFAULT);
  ASSERT_GE(d, 0);
  std::vector<double> v(12);
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  for (std::size_t k = 0; k < 12; ++k) EXPECT_EQ(v[k], fx.s.hexes.stress[k]);
  const hid_t g = H5Gopen2(f, "/state_000001", H5P_DEFAULT);
  long long cycle = -1;
  const hid_t a = H5Aopen(g, "cycle", H5P_DEFAULT);
  H5Aread(a, H5T_NATIVE_LLONG, &cycle);
  EXPECT_EQ(cycle, fx.s.cycle);
  H5Aclose(a);
  H5Gclose(g);
  H5Dclose(d);
  H5Fclose(f);
}

// LCDT: the state interval as a curve of time (0.001 until t = 0.002, then 0.0005).
TEST(States, LcdtCurveSetsTheInterval) {
  test::TempDir dir;
  const std::string deck = dir.write(
      "deck.k", test::cube_deck("*DATABASE_BINARY_D3PLOT\n0.0,5\n*DEFINE_CURVE\n5\n0,0.001\n0.002,0.001\n0.002,0.0005\n"
                                "1.0,0.0005\n*CONTROL_TERMINATION\n0.004\n*CONTROL_TIMESTEP\n0.0,0.6\n"));
  auto r = test::run_crater("run '" + deck + "' --quiet -o '" + (dir.path() / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  std::ifstream in(dir.path() / "out" / "states.pvd");
  std::vector<double> times;
  for (std::string line; std::getline(in, line);)
    if (auto at = line.find("timestep=\""); at != std::string::npos) times.push_back(std::stod(line.substr(at + 10)));
  // Due at 0, 0.001, 0.002, then every 0.0005: 0.0025, 0.003, 0.0035, 0.004 (each at the first
  // step on or after it, so within one step of it).
  const double expect[] = {0, 0.001, 0.002, 0.0025, 0.003, 0.0035, 0.004};
  ASSERT_EQ(times.size(), std::size(expect)) << r.out;
  for (std::size_t k = 0; k < times.size(); ++k) EXPECT_NEAR(times[k], expect[k], 1.2e-4) << k;
}

// The run's states.h5 as a Python user reads it: h5py (Debian's, /usr/bin/python3) gets the
// same numbers the HDF5 library does, through the example script's own reader.
TEST(States, H5pyReadsWhatARunWrote) {
  test::TempDir dir;
  auto r = test::run_crater("run '" + test::source_path("decks/examples/bar_wave.k") + "' --quiet -o '" +
                            dir.path().string() + "' --set ENDT=0.004");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  const std::string cmd = "/usr/bin/python3 '" + test::source_path("scripts/plot-state") + "' '" + dir.path().string() +
                          "' --field velocity --no-plot 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  char buf[512] = {0};
  const std::string out = std::fgets(buf, sizeof buf, p) ? buf : "";
  ASSERT_EQ(pclose(p), 0) << out;
  // The same maximum through the C library: the last state's velocity dataset.
  const hid_t f = H5Fopen((dir.path() / "states.h5").c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  hsize_t n = 0;
  H5Gget_num_objs(f, &n);
  char name[32];
  std::snprintf(name, sizeof name, "/state_%06llu/velocity", static_cast<unsigned long long>(n - 1));
  const hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
  const hid_t space = H5Dget_space(d);
  const hssize_t count = H5Sget_simple_extent_npoints(space);
  std::vector<double> v(static_cast<std::size_t>(count));
  H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(space);
  H5Dclose(d);
  H5Fclose(f);
  const double mx = *std::max_element(v.begin(), v.end());
  char expect[64];
  std::snprintf(expect, sizeof expect, "to %.6g", mx);
  EXPECT_NE(out.find(expect), std::string::npos) << out << " vs " << expect;
}

}  // namespace
}  // namespace crater::io
