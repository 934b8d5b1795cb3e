#pragma once
// Helpers shared by the verification tests: decks written as text (free format, commas),
// structured hexahedral blocks, an observer built from a lambda, and a CSV reader for the
// files `crater run` writes. Header-only so that each test file stays self-contained.
#include <gtest/gtest.h>
#include <omp.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "solver/explicit.hpp"
#include "support/test_support.hpp"

namespace crater::verif {

// The models here are a few elements: threads only add waiting (and, on a loaded machine,
// seconds of it). In-process runs use one thread; runs of the binary pass --threads 1 (the
// thread-count test sets its own).
inline const bool kOneThread = [] {
  omp_set_num_threads(1);
  return true;
}();

// Steel in the decks' units (mm, ms, kg, GPa).
inline constexpr double kRho = 7.85e-6, kE = 210.0, kNu = 0.3;
inline double lame_lambda(double e = kE, double nu = kNu) { return e * nu / ((1 + nu) * (1 - 2 * nu)); }
inline double lame_mu(double e = kE, double nu = kNu) { return e / (2 * (1 + nu)); }
inline double plane_wave_modulus(double e = kE, double nu = kNu) { return lame_lambda(e, nu) + 2 * lame_mu(e, nu); }

// A real written so that the deck reader gets back the same double.
inline std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

inline std::string csv(std::initializer_list<double> v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : ",") + num(x);
  return s + "\n";
}

// nx x ny x nz hexahedra of edges hx, hy, hz from the origin, numbered as scripts/make-bar-mesh
// numbers them: node (i, j, k) is 1 + i + (nx+1) (j + (ny+1) k), elements x fastest, part 1.
struct Block {
  Block(int nx_, int ny_, int nz_, double hx_, double hy_, double hz_)
      : nx(nx_), ny(ny_), nz(nz_), hx(hx_), hy(hy_), hz(hz_) {}
  int nx, ny, nz;
  double hx, hy, hz;
  // Optional moved positions, by node id (for distorted meshes).
  std::map<long, std::array<double, 3>> moved;
  // Optional part ids by element id (default part 1).
  std::map<long, int> part_of;

  long id(int i, int j, int k) const { return 1 + i + (nx + 1L) * (j + (ny + 1L) * k); }
  long nodes() const { return (nx + 1L) * (ny + 1) * (nz + 1); }
  std::array<double, 3> position(int i, int j, int k) const {
    auto it = moved.find(id(i, j, k));
    if (it != moved.end()) return it->second;
    return {i * hx, j * hy, k * hz};
  }
  std::string deck_text() const {
    std::string d = "*NODE\n";
    for (int k = 0; k <= nz; ++k)
      for (int j = 0; j <= ny; ++j)
        for (int i = 0; i <= nx; ++i) {
          const auto p = position(i, j, k);
          d += std::to_string(id(i, j, k)) + "," + num(p[0]) + "," + num(p[1]) + "," + num(p[2]) + "\n";
        }
    d += "*ELEMENT_SOLID\n";
    long e = 0;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          const long n[8] = {id(i, j, k),     id(i + 1, j, k),     id(i + 1, j + 1, k),     id(i, j + 1, k),
                             id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
          ++e;
          d += std::to_string(e) + "," + std::to_string(part_of.count(e) ? part_of.at(e) : 1);
          for (long v : n) d += "," + std::to_string(v);
          d += "\n";
        }
    return d;
  }
};

// A node set card block (*SET_NODE_LIST) of the given ids.
inline std::string node_set(int sid, const std::vector<long>& ids) {
  std::string d = "*SET_NODE_LIST\n" + std::to_string(sid) + "\n";
  for (std::size_t i = 0; i < ids.size(); i += 8) {
    for (std::size_t k = i; k < std::min(ids.size(), i + 8); ++k) d += (k > i ? "," : "") + std::to_string(ids[k]);
    d += "\n";
  }
  return d;
}

inline std::string elastic_steel(int mid = 1) {
  return "*MAT_ELASTIC\n" + std::to_string(mid) + "," + num(kRho) + "," + num(kE) + "," + num(kNu) + "\n";
}

// Part 1, section 1 (ELFORM 1) and material 1: MAT_ELASTIC steel unless `material` is given.
inline std::string part_and_material(const std::string& material = "") {
  return "*PART\nblock\n1,1,1\n*SECTION_SOLID\n1,1\n" + (material.empty() ? elastic_steel() : material);
}

// Controls: end time, end cycle; TSSFAC; default hourglass form; bulk viscosity (1e-20 = off).
struct Controls {
  double endtim = 1.0;
  long endcyc = 0;
  double dtmin = 0, endeng = 0;
  double tssfac = 0.9;
  int erode = 0;
  int ihq = 4;
  double qh = 0.1;
  double q1 = 1.5, q2 = 0.06;
  std::string text() const {
    return "*CONTROL_TERMINATION\n" + num(endtim) + "," + std::to_string(endcyc) + "," + num(dtmin) + "," +
           num(endeng) + "\n*CONTROL_TIMESTEP\n0.0," + num(tssfac) + ",0,0.0,0.0,0," + std::to_string(erode) +
           "\n*CONTROL_HOURGLASS\n" + std::to_string(ihq) + "," + num(qh) + "\n*CONTROL_BULK_VISCOSITY\n" + num(q1) +
           "," + num(q2) + "\n";
  }
};

// An observer from a lambda.
struct Observe : solver::StepObserver {
  std::function<void(const solver::State&)> f;
  explicit Observe(std::function<void(const solver::State&)> fn) : f(std::move(fn)) {}
  void on_step(const solver::State& s) override { f(s); }
};

// A deck read in process; fails the calling test (returns null) if the reader complained.
inline test::ReadText read_ok(const std::string& text) {
  auto r = test::read_text(text);
  EXPECT_TRUE(r->ok()) << r.messages;
  EXPECT_EQ(r.messages, "");
  return r;
}

// Solver index of the node with deck id `id`.
inline std::size_t node_index(const model::Model& m, const solver::ExplicitSolver& s, long id) {
  return static_cast<std::size_t>(s.setup().node(m.nodes.find(id)));
}
inline std::size_t element_index(const model::Model& m, const solver::ExplicitSolver& s, long id) {
  return static_cast<std::size_t>(s.setup().element(m.hex_index.at(id)));
}

// A CSV file as written by crater run: header names and rows of numbers.
struct Csv {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  std::size_t col(const std::string& n) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == n) return i;
    ADD_FAILURE() << "no column " << n;
    return 0;
  }
};

inline Csv read_csv(const std::filesystem::path& p) {
  Csv c;
  std::ifstream in(p);
  std::string line;
  if (!std::getline(in, line)) {
    ADD_FAILURE() << "cannot read " << p;
    return c;
  }
  std::stringstream hs(line);
  for (std::string f; std::getline(hs, f, ',');) c.names.push_back(f);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream ls(line);
    for (std::string f; std::getline(ls, f, ',');) row.push_back(std::strtod(f.c_str(), nullptr));
    c.rows.push_back(row);
  }
  return c;
}

// First time the velocity column `column` of nodout rows for `node` reaches `level`, linear
// between output rows (NaN if it never does): the arrival of a wave front's half amplitude.
inline double arrival(const Csv& c, long node, double level, const std::string& column = "vx") {
  const auto t = c.col("time"), n = c.col("node"), v = c.col(column);
  double tp = NAN, vp = 0;
  for (const auto& row : c.rows) {
    if (static_cast<long>(row[n]) != node) continue;
    if (row[v] >= level && !std::isnan(tp)) return tp + (level - vp) * (row[t] - tp) / (row[v] - vp);
    tp = row[t];
    vp = row[v];
  }
  return NAN;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace crater::verif
