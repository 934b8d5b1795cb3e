// The cell list against the O(N^2) reference, row for row, on clouds that stress it: random
// points of random h, lattices (exact ties at the cutoff), inactive points and a ghost tail,
// degenerate and huge boxes; the same rows whatever the thread count; nearest distances per
// group against their own brute force.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "sph/neighbours.hpp"

namespace crater::sph {
namespace {

struct Cloud {
  std::vector<double> x, y, z, h;
  std::vector<std::uint8_t> active;  // empty: all active

  void add(double px, double py, double pz, double ph) {
    x.push_back(px);
    y.push_back(py);
    z.push_back(pz);
    h.push_back(ph);
  }
  std::size_t size() const { return x.size(); }
  PointCloud view(std::size_t n_query) const {
    return {x.data(), y.data(), z.data(), h.data(), active.empty() ? nullptr : active.data(), size(), n_query};
  }
  PointCloud view() const { return view(size()); }
};

Cloud random_cloud(std::size_t n, double side, double h_lo, double h_hi, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, side), hs(h_lo, h_hi);
  Cloud c;
  for (std::size_t i = 0; i < n; ++i) {
    const double px = pos(rng), py = pos(rng), pz = pos(rng);
    c.add(px, py, pz, hs(rng));
  }
  return c;
}

// Where two lists first differ, or "" if they are the same (gtest would print whole vectors).
std::string difference(const NeighbourList& a, const NeighbourList& b) {
  if (a.offset.size() != b.offset.size())
    return "row counts " + std::to_string(a.offset.size()) + " vs " + std::to_string(b.offset.size());
  for (std::size_t i = 0; i + 1 < a.offset.size(); ++i) {
    const std::vector<std::int32_t> ra(a.index.begin() + a.offset[i], a.index.begin() + a.offset[i + 1]);
    const std::vector<std::int32_t> rb(b.index.begin() + b.offset[i], b.index.begin() + b.offset[i + 1]);
    if (ra != rb)
      return "row " + std::to_string(i) + ": " + std::to_string(ra.size()) + " vs " + std::to_string(rb.size());
  }
  if (a.index != b.index) return "index arrays differ past the rows";
  return "";
}

// The cell list equals the brute force, and its rows are ascending without i.
NeighbourList expect_matches_brute_force(const PointCloud& cloud, double skin) {
  NeighbourList cells, brute;
  build_neighbours(cloud, skin, cells);
  brute_force_neighbours(cloud, skin, brute);
  EXPECT_EQ(cells.offset.size(), cloud.n_query + 1);
  EXPECT_EQ(difference(cells, brute), "");
  for (std::size_t i = 0; i < cloud.n_query; ++i)
    for (auto k = cells.offset[i]; k < cells.offset[i + 1]; ++k) {
      EXPECT_NE(cells.index[k], static_cast<std::int32_t>(i));
      if (k > cells.offset[i]) {
        EXPECT_LT(cells.index[k - 1], cells.index[k]);
      }
    }
  return cells;
}

double mean_count(const NeighbourList& l) {
  return l.offset.size() > 1 ? double(l.index.size()) / double(l.offset.size() - 1) : 0.0;
}

TEST(SphNeighbours, RandomCloudOfRandomHMatchesBruteForce) {
  const Cloud c = random_cloud(3000, 14.0, 0.5, 1.5, 7);
  const NeighbourList l = expect_matches_brute_force(c.view(), 0.1);
  std::printf("random cloud: %zu points, mean %.1f neighbours\n", c.size(), mean_count(l));
  EXPECT_GT(mean_count(l), 20.0);  // a test of something: the rows are well filled
  expect_matches_brute_force(c.view(), 0.0);
}

TEST(SphNeighbours, LatticeWithVariableHMatchesBruteForce) {
  Cloud c;
  const int n = 14;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) c.add(i, j, k, 0.6 + 0.9 * (i + 2 * j + 3 * k) / (6.0 * (n - 1)));
  for (double skin : {0.0, 0.05, 0.5}) expect_matches_brute_force(c.view(), skin);
}

TEST(SphNeighbours, LatticeTiesAtTheCutoffAreExcluded) {
  // h = 1, skin 0: the cutoff 2 equals the distance to the second neighbours along the axes,
  // which the strict criterion leaves out; the slightest skin brings them in.
  Cloud c;
  const int n = 7;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) c.add(i, j, k, 1.0);
  const std::size_t centre = (3 * n + 3) * n + 3;
  EXPECT_EQ(expect_matches_brute_force(c.view(), 0.0).count(centre), 26u);   // |n|^2 = 1, 2, 3
  EXPECT_EQ(expect_matches_brute_force(c.view(), 1e-9).count(centre), 32u);  // and |n|^2 = 4
  // h = 1.2, skin 0.1: |n|^2 <= 6, 80 neighbours in the interior.
  for (double& h : c.h) h = 1.2;
  EXPECT_EQ(expect_matches_brute_force(c.view(), 0.1).count(centre), 80u);
}

TEST(SphNeighbours, InactivePointsAndAGhostTail) {
  Cloud c = random_cloud(2500, 13.0, 0.6, 1.2, 11);
  c.active.assign(c.size(), 1);
  for (std::size_t i = 0; i < c.size(); i += 7) c.active[i] = 0;
  c.x[14] = std::numeric_limits<double>::quiet_NaN();  // an inactive point's coordinates are not read
  const std::size_t n_query = 1800;                    // points 1800.. are like symmetry ghosts
  const NeighbourList l = expect_matches_brute_force(c.view(n_query), 0.1);
  for (std::size_t i = 0; i < n_query; ++i)
    if (!c.active[i]) {
      EXPECT_EQ(l.count(i), 0u) << "inactive query " << i;
    }
  bool ghost_found = false;
  for (std::int32_t j : l.index) {
    EXPECT_TRUE(c.active[static_cast<std::size_t>(j)]) << "inactive point " << j << " found";
    ghost_found |= static_cast<std::size_t>(j) >= n_query;
  }
  EXPECT_TRUE(ghost_found);
}

TEST(SphNeighbours, DegenerateClouds) {
  const Cloud empty;
  NeighbourList l;
  build_neighbours(empty.view(), 0.1, l);
  EXPECT_EQ(l.offset, std::vector<std::int64_t>{0});
  EXPECT_TRUE(l.index.empty());
  expect_matches_brute_force(empty.view(), 0.1);

  Cloud one;
  one.add(1.0, 2.0, 3.0, 1.0);
  EXPECT_EQ(expect_matches_brute_force(one.view(), 0.1).count(0), 0u);

  Cloud same;  // all at one place: every other point is a neighbour
  for (int i = 0; i < 40; ++i) same.add(-4.0, 5.0, 1e6, 0.5);
  const NeighbourList all = expect_matches_brute_force(same.view(), 0.0);
  for (std::size_t i = 0; i < same.size(); ++i) EXPECT_EQ(all.count(i), 39u);
  for (double& h : same.h) h = 0.0;  // zero cutoff: the strict criterion admits no pair
  EXPECT_TRUE(expect_matches_brute_force(same.view(), 0.0).index.empty());

  Cloud all_inactive = random_cloud(50, 3.0, 0.5, 1.0, 3);
  all_inactive.active.assign(all_inactive.size(), 0);
  EXPECT_TRUE(expect_matches_brute_force(all_inactive.view(), 0.1).index.empty());

  Cloud flat = random_cloud(1500, 20.0, 0.5, 1.5, 5);  // a layer: all z equal
  for (double& z : flat.z) z = 2.0;
  expect_matches_brute_force(flat.view(), 0.1);
}

TEST(SphNeighbours, HugeBoxWithFewPoints) {
  // Cells of the support would number about 1e26: the grid must coarsen instead.
  Cloud c = random_cloud(200, 2e9, 1.0, 1.0, 9);
  for (std::size_t i = 0; i < 60; ++i) c.add(c.x[i] + 0.5, c.y[i], c.z[i] + 1.1, 0.8);  // close pairs
  const NeighbourList l = expect_matches_brute_force(c.view(), 0.1);
  EXPECT_EQ(l.index.size(), 2u * 60u);
}

TEST(SphNeighbours, NonFiniteInputsNameThePoint) {
  Cloud c = random_cloud(30, 5.0, 0.5, 1.0, 2);
  c.z[17] = std::numeric_limits<double>::infinity();
  for (auto build : {&build_neighbours, &brute_force_neighbours}) {
    NeighbourList l;
    try {
      build(c.view(), 0.1, l);
      ADD_FAILURE() << "no exception for an infinite coordinate";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("point 17"), std::string::npos) << e.what();
    }
  }
  c.z[17] = 1.0;
  c.h[4] = std::numeric_limits<double>::quiet_NaN();
  NeighbourList l;
  try {
    build_neighbours(c.view(), 0.1, l);
    ADD_FAILURE() << "no exception for a NaN smoothing length";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("point 4"), std::string::npos) << e.what();
  }
  c.h[4] = 1.0;
  EXPECT_THROW(build_neighbours(c.view(c.size() + 1), 0.1, l), std::invalid_argument);
  EXPECT_THROW(build_neighbours(c.view(), -1.0, l), std::invalid_argument);
}

// Restores the thread count a test changed.
class ThreadCount {
 public:
  ThreadCount() : saved_(omp_get_max_threads()) {}
  ~ThreadCount() { omp_set_num_threads(saved_); }

 private:
  int saved_;
};

TEST(SphNeighbours, SameListsWhateverTheThreadCount) {
  const ThreadCount restore;
  Cloud c = random_cloud(6000, 18.0, 0.4, 1.6, 21);
  c.active.assign(c.size(), 1);
  for (std::size_t i = 3; i < c.size(); i += 11) c.active[i] = 0;
  NeighbourList reference;
  omp_set_num_threads(1);
  build_neighbours(c.view(5000), 0.1, reference);
  const std::vector<double> nearest_reference =
      nearest_distances(c.x.data(), c.y.data(), c.z.data(), nullptr, c.size());
  for (int threads : {2, 3}) {
    omp_set_num_threads(threads);
    NeighbourList l;
    build_neighbours(c.view(5000), 0.1, l);
    EXPECT_EQ(l.offset, reference.offset) << threads << " threads";
    EXPECT_EQ(l.index, reference.index) << threads << " threads";
    EXPECT_EQ(nearest_distances(c.x.data(), c.y.data(), c.z.data(), nullptr, c.size()), nearest_reference);
  }
}

TEST(SphNeighbours, RebuildingIntoAUsedListGivesTheSameList) {
  // The index array is reused, not cleared: a longer old list must leave nothing behind.
  const Cloud dense = random_cloud(2000, 8.0, 1.0, 1.5, 4), sparse = random_cloud(1000, 8.0, 0.5, 0.8, 6);
  NeighbourList l, fresh;
  build_neighbours(dense.view(), 0.1, l);
  build_neighbours(sparse.view(), 0.1, l);
  brute_force_neighbours(sparse.view(), 0.1, fresh);
  EXPECT_EQ(difference(l, fresh), "");
}

TEST(SphNeighbours, LatticeInSpatialOrderMatchesBruteForceForAnyThreadCount) {
  // The case the search is tuned for: a lattice numbered along a Morton-like curve (bit
  // interleaving), so that a cell's queries are compact; and the same lattice shuffled, so that
  // they are not. Both span several chunks of queries, at 1, 2 and 3 threads.
  const ThreadCount restore;
  const int n = 18;
  std::vector<std::array<int, 3>> points;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) points.push_back({i, j, k});
  auto morton = [](const std::array<int, 3>& p) {
    std::uint64_t code = 0;
    for (int b = 0; b < 5; ++b)
      for (int d = 0; d < 3; ++d) code |= static_cast<std::uint64_t>((p[d] >> b) & 1) << (3 * b + d);
    return code;
  };
  std::sort(points.begin(), points.end(), [&](const auto& a, const auto& b) { return morton(a) < morton(b); });
  Cloud sorted, shuffled;
  for (const auto& p : points) sorted.add(p[0], p[1], p[2], 1.2);
  std::shuffle(points.begin(), points.end(), std::mt19937(3));
  for (const auto& p : points) shuffled.add(p[0], p[1], p[2], 1.2);
  for (const Cloud* c : {&sorted, &shuffled}) {
    NeighbourList brute;
    brute_force_neighbours(c->view(), 0.12, brute);
    EXPECT_NEAR(mean_count(brute), 70.0, 10.0);  // 80 in the interior
    for (int threads : {1, 2, 3}) {
      omp_set_num_threads(threads);
      NeighbourList l;
      build_neighbours(c->view(), 0.12, l);
      EXPECT_EQ(difference(l, brute), "") << threads << " threads";
    }
  }
}

TEST(SphNeighbours, CrowdedCellsAreSplitIntoGroups) {
  // One point of huge h makes the cells huge: each then holds hundreds of points, whose
  // queries are searched in several groups of one cell, each with its own candidates.
  Cloud c = random_cloud(4000, 10.0, 0.3, 0.6, 23);
  c.add(5.0, 5.0, 5.0, 4.0);
  c.active.assign(c.size(), 1);
  for (std::size_t i = 5; i < c.size(); i += 13) c.active[i] = 0;
  const NeighbourList l = expect_matches_brute_force(c.view(3500), 0.05);
  EXPECT_GT(l.count(3000), 0u);
  // And a dense clump of coincident points in one cell, among others.
  Cloud clump = random_cloud(300, 4.0, 0.5, 1.0, 29);
  for (int i = 0; i < 500; ++i) clump.add(2.0, 2.0, 2.0, 0.7);
  const NeighbourList lc = expect_matches_brute_force(clump.view(), 0.0);
  EXPECT_GE(lc.count(clump.size() - 1), 499u);
}

TEST(SphNeighbours, CutoffsThatUnderflowAdmitNoPair) {
  // h and spacing of 1e-170: the support is positive, but every squared cutoff (and the reach
  // of a group's candidates) underflows to 0, so the strict criterion admits no pair and a
  // query is not even its own candidate.
  Cloud c;
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i) c.add(i * 1e-170, j * 1e-170, k * 1e-170, 1e-170);
  EXPECT_TRUE(expect_matches_brute_force(c.view(), 0.0).index.empty());
}

std::vector<double> brute_force_nearest(const Cloud& c, const std::vector<std::int32_t>& group) {
  std::vector<double> d(c.size(), std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < c.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < c.size(); ++j) {
      if (j == i || group[j] != group[i]) continue;
      const double dx = c.x[i] - c.x[j], dy = c.y[i] - c.y[j], dz = c.z[i] - c.z[j];
      best = std::min(best, dx * dx + dy * dy + dz * dz);
    }
    d[i] = std::sqrt(best);
  }
  return d;
}

TEST(SphNeighbours, NearestDistancesPerGroupMatchBruteForce) {
  Cloud c = random_cloud(2500, 12.0, 1.0, 1.0, 13);
  std::mt19937 rng(17);
  std::vector<std::int32_t> group(c.size());
  for (auto& g : group) g = static_cast<std::int32_t>(rng() % 3);
  // A lattice plate, a layer (flat) and a line, each its own group, beside the cloud.
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 30; ++i) {
      c.add(40.0 + 0.5 * i, 0.5 * j, 3.0, 1.0);
      group.push_back(7);
      c.add(40.0 + 0.3 * i, 0.3 * j, 5.0 + 0.3 * (i % 3), 1.0);
      group.push_back(8);
    }
  for (int i = 0; i < 100; ++i) {
    c.add(-5.0, 0.1 * i * i, 2.0, 1.0);  // uneven spacing along a line
    group.push_back(-2);
  }
  c.add(3.0, 3.0, 3.0, 1.0);  // alone in its group: no nearest point
  group.push_back(42);
  c.add(c.x[10], c.y[10], c.z[10], 1.0);  // a duplicate of point 10: distance 0 for both
  group.push_back(group[10]);

  const std::vector<double> d = nearest_distances(c.x.data(), c.y.data(), c.z.data(), group.data(), c.size());
  const std::vector<double> ref = brute_force_nearest(c, group);
  ASSERT_EQ(d.size(), ref.size());
  for (std::size_t i = 0; i < d.size(); ++i) EXPECT_DOUBLE_EQ(d[i], ref[i]) << "point " << i;
  EXPECT_EQ(d[c.size() - 2], std::numeric_limits<double>::infinity());
  EXPECT_EQ(d[10], 0.0);
  EXPECT_EQ(d.back(), 0.0);

  // Without groups, every point is in one.
  const std::vector<double> one = nearest_distances(c.x.data(), c.y.data(), c.z.data(), nullptr, c.size());
  const std::vector<double> one_ref = brute_force_nearest(c, std::vector<std::int32_t>(c.size(), 0));
  for (std::size_t i = 0; i < one.size(); ++i) EXPECT_DOUBLE_EQ(one[i], one_ref[i]) << "point " << i;

  EXPECT_TRUE(nearest_distances(nullptr, nullptr, nullptr, nullptr, 0).empty());
  // Many points at one place, one cell: each search ends at its first duplicate, not after m.
  const std::vector<double> px(20000, 1.5), py(20000, -2.0), pz(20000, 0.25);
  for (double di : nearest_distances(px.data(), py.data(), pz.data(), nullptr, px.size())) ASSERT_EQ(di, 0.0);
  c.y[5] = std::numeric_limits<double>::quiet_NaN();
  try {
    nearest_distances(c.x.data(), c.y.data(), c.z.data(), group.data(), c.size());
    ADD_FAILURE() << "no exception for a NaN coordinate";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("point 5"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace crater::sph
