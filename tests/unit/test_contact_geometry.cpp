// Closest points on contact segments against analytic answers (a planar square, a triangle)
// and against a brute-force dense sampling of warped bilinear surfaces; the bucket search and
// the nearest segment against their O(N M) references, with 1 and 2 threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "contact/segment_buckets.hpp"
#include "contact/segment_projection.hpp"

namespace crater::contact {
namespace {

constexpr double kTol = 1e-12;

// The test's own bilinear map, so that the sampling does not lean on the code under test.
Vec3 bilinear(const SegmentNodes& n, double xi, double eta) {
  const double w[4] = {(1 - xi) * (1 - eta) / 4, (1 + xi) * (1 - eta) / 4, (1 + xi) * (1 + eta) / 4,
                       (1 - xi) * (1 + eta) / 4};
  Vec3 x{};
  for (int k = 0; k < 4; ++k)
    for (int d = 0; d < 3; ++d) x[d] += w[k] * n[k][d];
  return x;
}

double dist(const Vec3& a, const Vec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

void expect_near(const Vec3& a, const Vec3& b, double tol, const std::string& what) {
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(a[d], b[d], tol) << what << ", component " << d;
}

// A square of half-side h centred at c in the plane z = c_z, nodes counter-clockwise seen
// from +z: local coordinates are (x - c_x, y - c_y) / h.
struct Square {
  Vec3 c{3.0, -2.0, 1.0};
  double h = 1.5;
  SegmentNodes nodes() const {
    return {Vec3{c[0] - h, c[1] - h, c[2]}, Vec3{c[0] + h, c[1] - h, c[2]}, Vec3{c[0] + h, c[1] + h, c[2]},
            Vec3{c[0] - h, c[1] + h, c[2]}};
  }
  Vec3 at(double xi, double eta, double z) const { return {c[0] + h * xi, c[1] + h * eta, c[2] + z}; }
};

TEST(ContactGeometry, SquareInteriorAboveAndBelow) {
  const Square sq;
  for (double z : {0.7, -0.7, 0.0}) {
    const auto r = project_to_segment(sq.at(0.3, -0.4, z), sq.nodes());
    EXPECT_EQ(r.feature, SegmentFeature::interior);
    EXPECT_EQ(r.feature_index, -1);
    EXPECT_NEAR(r.xi, 0.3, kTol);
    EXPECT_NEAR(r.eta, -0.4, kTol);
    expect_near(r.point, sq.at(0.3, -0.4, 0.0), kTol, "point");
    EXPECT_NEAR(r.distance, std::abs(z), kTol);
    EXPECT_NEAR(r.gap, z, kTol);
    expect_near(r.normal, {0, 0, 1}, kTol, "normal");
  }
}

TEST(ContactGeometry, SquareEdges) {
  const Square sq;
  struct Case {
    double pxi, peta, xi, eta;
    int edge;
  };
  // Beside each edge, and straight above it.
  const Case cases[] = {{0.25, -1.5, 0.25, -1.0, 0}, {1.5, 0.25, 1.0, 0.25, 1},   {0.25, 1.5, 0.25, 1.0, 2},
                        {-1.5, 0.25, -1.0, 0.25, 3}, {0.25, -1.0, 0.25, -1.0, 0}, {1.0, -0.6, 1.0, -0.6, 1},
                        {-0.7, 1.0, -0.7, 1.0, 2},   {-1.0, 0.8, -1.0, 0.8, 3}};
  for (const Case& k : cases) {
    const std::string what =
        "edge " + std::to_string(k.edge) + " at (" + std::to_string(k.pxi) + ", " + std::to_string(k.peta) + ")";
    const auto r = project_to_segment(sq.at(k.pxi, k.peta, 0.3), sq.nodes());
    EXPECT_EQ(r.feature, SegmentFeature::edge) << what;
    EXPECT_EQ(r.feature_index, k.edge) << what;
    EXPECT_NEAR(r.xi, k.xi, kTol) << what;
    EXPECT_NEAR(r.eta, k.eta, kTol) << what;
    expect_near(r.point, sq.at(k.xi, k.eta, 0.0), kTol, what);
    const double lateral = sq.h * std::hypot(k.pxi - k.xi, k.peta - k.eta);
    EXPECT_NEAR(r.distance, std::hypot(lateral, 0.3), kTol) << what;
    EXPECT_NEAR(r.gap, 0.3, kTol) << what;  // the normal part of the offset only
    expect_near(r.normal, {0, 0, 1}, kTol, what);
  }
}

TEST(ContactGeometry, SquareCorners) {
  const Square sq;
  const double cx[4] = {-1, 1, 1, -1}, cy[4] = {-1, -1, 1, 1};
  for (int k = 0; k < 4; ++k) {
    const Vec3 p = sq.at(cx[k] * 1.4, cy[k] * 1.2, -0.25);
    const auto r = project_to_segment(p, sq.nodes());
    EXPECT_EQ(r.feature, SegmentFeature::corner) << k;
    EXPECT_EQ(r.feature_index, k);
    EXPECT_EQ(r.xi, cx[k]);
    EXPECT_EQ(r.eta, cy[k]);
    expect_near(r.point, sq.nodes()[static_cast<std::size_t>(k)], kTol, "corner");
    EXPECT_NEAR(r.distance, dist(p, sq.nodes()[static_cast<std::size_t>(k)]), kTol);
    EXPECT_NEAR(r.gap, -0.25, kTol);
  }
}

// The minimum of |x(xi, eta) - p| over a 401 x 401 grid of the square, then refined three
// times on finer grids around the best sample; `coarse` gets the unrefined minimum.
double sampled_distance(const Vec3& p, const SegmentNodes& n, double* coarse) {
  int steps = 400;
  double step = 2.0 / steps, bx = 0.0, by = 0.0, best = 1e300;
  for (int i = 0; i <= steps; ++i)
    for (int j = 0; j <= steps; ++j) {
      const double xi = -1.0 + i * step, eta = -1.0 + j * step, d = dist(bilinear(n, xi, eta), p);
      if (d < best) best = d, bx = xi, by = eta;
    }
  *coarse = best;
  for (int level = 0; level < 3; ++level) {
    const double cx = bx, cy = by, span = 2.0 * step;
    steps = 100;
    step = 2.0 * span / steps;
    for (int i = 0; i <= steps; ++i)
      for (int j = 0; j <= steps; ++j) {
        const double xi = std::clamp(cx - span + i * step, -1.0, 1.0),
                     eta = std::clamp(cy - span + j * step, -1.0, 1.0);
        const double d = dist(bilinear(n, xi, eta), p);
        if (d < best) best = d, bx = xi, by = eta;
      }
  }
  return best;
}

void expect_matches_sampling(const Vec3& p, const SegmentNodes& n, const std::string& what) {
  const auto r = project_to_segment(p, n);
  double coarse = 0.0;
  const double refined = sampled_distance(p, n, &coarse);
  // A genuine point of the surface, so never below the true minimum...
  ASSERT_GE(r.xi, -1.0);
  ASSERT_LE(r.xi, 1.0);
  ASSERT_GE(r.eta, -1.0);
  ASSERT_LE(r.eta, 1.0);
  expect_near(r.point, bilinear(n, r.xi, r.eta), 1e-13, what);
  EXPECT_NEAR(r.distance, dist(p, r.point), 1e-13) << what;
  // ...no sample closer, and no more than round-off below the refined sampling.
  EXPECT_LE(r.distance, coarse + 1e-13) << what;
  EXPECT_LE(r.distance, refined + 1e-13) << what;
  EXPECT_NEAR(r.distance, refined, 1e-6) << what;
  EXPECT_GE(r.distance, refined - 1e-10) << what;
  if (r.feature == SegmentFeature::interior) {
    // At an interior minimum the offset is along the normal.
    EXPECT_NEAR(std::abs(r.gap), r.distance, 1e-9) << what;
  }
}

TEST(ContactGeometry, WarpedQuadAgainstDenseSampling) {
  const SegmentNodes warped{Vec3{0.0, 0.0, 0.0}, Vec3{2.0, 0.1, 0.8}, Vec3{2.2, 1.9, -0.5}, Vec3{-0.1, 2.1, 0.9}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 3.0), w(-1.5, 1.5);
  int n_interior = 0, n_boundary = 0;
  for (int k = 0; k < 40;) {
    const Vec3 p{u(rng), u(rng), w(rng)};
    double coarse = 0.0;
    sampled_distance(p, warped, &coarse);
    if (coarse < 0.05) continue;  // so close that the sampling's error is first order
    ++k;
    expect_matches_sampling(p, warped, "warped point " + std::to_string(k));
    (project_to_segment(p, warped).feature == SegmentFeature::interior ? n_interior : n_boundary)++;
  }
  EXPECT_GT(n_interior, 3);
  EXPECT_GT(n_boundary, 3);

  // Interior minima just inside an edge, which a Newton run only reaches by sliding along
  // the edge from a boundary sample (the first two) or by starting from the edge's own
  // minimum (the third: no sample slopes towards it).
  const std::pair<SegmentNodes, Vec3> near_edge[] = {
      {{Vec3{-0.96807532418410458, -1.372649785296634, 0.48669298302143571},
        Vec3{0.69837664515843367, -1.2150952747964916, -0.44830315701276863},
        Vec3{1.1120023727490276, 0.77976093927810153, -0.31998956844857918},
        Vec3{-1.3291555294890189, 0.68264716273474613, 0.08467070444189817}},
       Vec3{0.94103933666084538, -0.51310507214122558, -0.10051460705391335}},
      {{Vec3{-0.75823758897429283, -1.1209910034685, 1.5510122817753791},
        Vec3{0.72770620381150009, -0.68297476099273047, -0.76407149698634225},
        Vec3{0.96450049014148054, 1.1646072406157062, 2.5667218684137243},
        Vec3{-1.2109258054529304, 1.1290801152659207, -0.86401567945857982}},
       Vec3{-0.65648540292023005, 0.95012912848820985, -0.56408361607389201}},
      {{Vec3{-1.1386487819192137, -1.0502623575987755, -0.66159167706239708},
        Vec3{1.0654922145320611, -1.3557201687111751, -1.0662608582381172},
        Vec3{1.1562067160798712, 0.71371268069787086, 0.41932560253834339},
        Vec3{-1.3562523031634233, 0.92590582287945944, -0.96777158910583272}},
       Vec3{-1.9518185791031586, 0.33516390219824288, 2.1416788570385545}},
  };
  for (const auto& [quad, p] : near_edge) {
    expect_matches_sampling(p, quad, "near an edge");
    EXPECT_EQ(project_to_segment(p, quad).feature, SegmentFeature::interior);
  }

  // A saddle z = xi eta seen from (0, 0, 1.5): the centre below is a stationary point (a
  // Newton run from it stays there), the minima are off it on the diagonal, at
  // xi = eta = +-sqrt(1/2), sqrt(2) away, nearer than the centre and the corners (1.5).
  const SegmentNodes saddle{Vec3{-1, -1, 1}, Vec3{1, -1, -1}, Vec3{1, 1, 1}, Vec3{-1, 1, -1}};
  for (const Vec3& p : {Vec3{0, 0, 1.5}, Vec3{0.01, -0.02, 1.5}, Vec3{0, 0, 0.7}, Vec3{0.3, 0.1, -1.5}}) {
    expect_matches_sampling(p, saddle, "saddle");
    const auto r = project_to_segment(p, saddle);
    if (p[0] == 0.0 && p[2] == 1.5) {
      EXPECT_EQ(r.feature, SegmentFeature::interior);
      EXPECT_NEAR(r.distance, std::sqrt(2.0), 1e-12);
      EXPECT_NEAR(std::abs(r.xi), std::sqrt(0.5), 1e-9);
      EXPECT_NEAR(r.xi, r.eta, 1e-9);
    }
  }
}

TEST(ContactGeometry, Triangles) {
  // n3 == n4: the right triangle (0,0), (2,0), (0,2) in z = 0.
  const SegmentNodes tri{Vec3{0, 0, 0}, Vec3{2, 0, 0}, Vec3{0, 2, 0}, Vec3{0, 2, 0}};
  ASSERT_TRUE(is_triangle(tri));
  struct Case {
    Vec3 p, closest;
    SegmentFeature feature;
    int index;
  };
  const Case cases[] = {
      {{0.5, 0.5, 0.3}, {0.5, 0.5, 0}, SegmentFeature::interior, -1},
      {{1.0, -0.5, 0.2}, {1.0, 0.0, 0}, SegmentFeature::edge, 0},
      {{1.5, 1.5, 0.1}, {1.0, 1.0, 0}, SegmentFeature::edge, 1},
      {{-0.5, 1.0, 0.2}, {0.0, 1.0, 0}, SegmentFeature::edge, 3},
      {{-1.0, -1.0, 0.5}, {0, 0, 0}, SegmentFeature::corner, 0},
      {{3.0, -0.5, 0.5}, {2, 0, 0}, SegmentFeature::corner, 1},
      {{-0.5, 3.0, -0.2}, {0, 2, 0}, SegmentFeature::corner, 2},
  };
  for (const Case& k : cases) {
    const auto r = project_to_segment(k.p, tri);
    const std::string what = "triangle, feature index " + std::to_string(k.index);
    EXPECT_EQ(r.feature, k.feature) << what;
    EXPECT_EQ(r.feature_index, k.index) << what;
    expect_near(r.point, k.closest, kTol, what);
    EXPECT_NEAR(r.distance, dist(k.p, k.closest), kTol) << what;
    EXPECT_NEAR(r.gap, k.p[2], kTol) << what;
    expect_near(r.normal, {0, 0, 1}, kTol, what);
    expect_near(segment_point(tri, r.xi, r.eta), k.closest, kTol, what);
  }
  // The apex has one name.
  const auto apex = project_to_segment({-0.5, 3.0, -0.2}, tri);
  EXPECT_EQ(apex.xi, 1.0);
  EXPECT_EQ(apex.eta, 1.0);
  // Interior barycentric weights: (1 - 0.25 - 0.25, 0.25, 0.25) with N3 + N4 for n3.
  const auto in = project_to_segment({0.5, 0.5, 0.3}, tri);
  const auto nk = shape_functions(in.xi, in.eta);
  EXPECT_NEAR(nk[0], 0.5, kTol);
  EXPECT_NEAR(nk[1], 0.25, kTol);
  EXPECT_NEAR(nk[2] + nk[3], 0.25, kTol);

  // A tilted triangle against the sampling of its degenerate bilinear map.
  const SegmentNodes tilted{Vec3{0.2, -0.1, 0.3}, Vec3{1.9, 0.4, -0.6}, Vec3{0.5, 2.2, 1.1}, Vec3{0.5, 2.2, 1.1}};
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 3.0);
  for (int k = 0; k < 20;) {
    const Vec3 p{u(rng), u(rng), u(rng) - 1.0};
    double coarse = 0.0;
    sampled_distance(p, tilted, &coarse);
    if (coarse < 0.05) continue;
    ++k;
    expect_matches_sampling(p, tilted, "tilted triangle point " + std::to_string(k));
  }
}

TEST(ContactGeometry, NormalOrientation) {
  // A unit hexahedron numbered as LS-DYNA does (bottom 1-2-3-4, top 5-6-7-8): its faces listed
  // counter-clockwise from outside have outward normals.
  const Vec3 x[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  const Vec3 outward[6] = {{0, 0, -1}, {0, 0, 1}, {0, -1, 0}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}};
  for (int f = 0; f < 6; ++f) {
    SegmentNodes n;
    for (int k = 0; k < 4; ++k) n[static_cast<std::size_t>(k)] = x[faces[f][k]];
    const Vec3 c = bilinear(n, 0.1, -0.2);
    const Vec3 outside{c[0] + 0.3 * outward[f][0], c[1] + 0.3 * outward[f][1], c[2] + 0.3 * outward[f][2]};
    const Vec3 inside{c[0] - 0.2 * outward[f][0], c[1] - 0.2 * outward[f][1], c[2] - 0.2 * outward[f][2]};
    const auto ro = project_to_segment(outside, n), ri = project_to_segment(inside, n);
    expect_near(ro.normal, outward[f], kTol, "face " + std::to_string(f));
    EXPECT_NEAR(ro.gap, 0.3, kTol);
    EXPECT_NEAR(ri.gap, -0.2, kTol);
    // The same face listed the other way round faces inwards.
    const SegmentNodes reversed{n[0], n[3], n[2], n[1]};
    const auto rr = project_to_segment(outside, reversed);
    EXPECT_NEAR(rr.gap, -0.3, kTol);
  }
  // On a warped quad, the normal is dx/dxi x dx/deta (central differences here).
  const SegmentNodes warped{Vec3{0.0, 0.0, 0.0}, Vec3{2.0, 0.1, 0.8}, Vec3{2.2, 1.9, -0.5}, Vec3{-0.1, 2.1, 0.9}};
  const double xi = 0.3, eta = -0.45, e = 1e-6;
  Vec3 dxi, deta;
  for (int d = 0; d < 3; ++d) {
    dxi[d] = (bilinear(warped, xi + e, eta)[d] - bilinear(warped, xi - e, eta)[d]) / (2 * e);
    deta[d] = (bilinear(warped, xi, eta + e)[d] - bilinear(warped, xi, eta - e)[d]) / (2 * e);
  }
  Vec3 nrm{dxi[1] * deta[2] - dxi[2] * deta[1], dxi[2] * deta[0] - dxi[0] * deta[2],
           dxi[0] * deta[1] - dxi[1] * deta[0]};
  const double len = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
  for (double& v : nrm) v /= len;
  expect_near(segment_normal(warped, xi, eta), nrm, 1e-8, "warped normal");
  // A point off the surface along that normal projects back to (xi, eta).
  const Vec3 s = bilinear(warped, xi, eta);
  const auto r = project_to_segment({s[0] + 0.1 * nrm[0], s[1] + 0.1 * nrm[1], s[2] + 0.1 * nrm[2]}, warped);
  EXPECT_EQ(r.feature, SegmentFeature::interior);
  EXPECT_NEAR(r.xi, xi, 1e-9);
  EXPECT_NEAR(r.eta, eta, 1e-9);
  EXPECT_NEAR(r.gap, 0.1, 1e-9);
}

TEST(ContactGeometry, ShapeFunctions) {
  const double xn[4] = {-1, 1, 1, -1}, en[4] = {-1, -1, 1, 1};
  for (int j = 0; j < 4; ++j) {
    const auto nk = shape_functions(xn[j], en[j]);
    for (int k = 0; k < 4; ++k) EXPECT_EQ(nk[static_cast<std::size_t>(k)], j == k ? 1.0 : 0.0);
  }
  const SegmentNodes warped{Vec3{0.0, 0.0, 0.0}, Vec3{2.0, 0.1, 0.8}, Vec3{2.2, 1.9, -0.5}, Vec3{-0.1, 2.1, 0.9}};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0), w(-1.0, 3.0);
  for (int k = 0; k < 200; ++k) {
    const auto nk = shape_functions(u(rng), u(rng));
    EXPECT_NEAR(nk[0] + nk[1] + nk[2] + nk[3], 1.0, 1e-15);
    const Vec3 p{w(rng), w(rng), w(rng) - 1.0};
    const auto r = project_to_segment(p, warped);
    const auto m = shape_functions(r.xi, r.eta);
    for (double v : m) EXPECT_GE(v, 0.0);
    EXPECT_NEAR(m[0] + m[1] + m[2] + m[3], 1.0, 1e-15);
    Vec3 x{};
    for (std::size_t a = 0; a < 4; ++a)
      for (int d = 0; d < 3; ++d) x[d] += m[a] * warped[a][d];
    expect_near(x, r.point, 1e-14, "shape-function point");
  }
}

// Segments and slaves held for a SegmentSet / SlavePoints view.
struct Scene {
  std::vector<double> x, y, z;
  std::vector<std::int32_t> nodes;
  std::vector<double> sx, sy, sz;
  std::vector<std::uint8_t> active;

  std::int32_t node(const Vec3& p) {
    x.push_back(p[0]), y.push_back(p[1]), z.push_back(p[2]);
    return static_cast<std::int32_t>(x.size() - 1);
  }
  void segment(std::int32_t a, std::int32_t b, std::int32_t c, std::int32_t d) {
    nodes.insert(nodes.end(), {a, b, c, d});
  }
  void slave(double px, double py, double pz) { sx.push_back(px), sy.push_back(py), sz.push_back(pz); }
  SegmentSet segments() const { return {x.data(), y.data(), z.data(), x.size(), nodes.data(), nodes.size() / 4}; }
  SlavePoints slaves() const {
    return {sx.data(), sy.data(), sz.data(), active.empty() ? nullptr : active.data(), sx.size()};
  }
};

// Random warped quads and triangles of assorted sizes in [0, 10]^3, one huge segment across
// it all, slaves around them.
Scene random_scene(unsigned seed, std::size_t n_segments, std::size_t n_slaves, bool flat_slaves) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> pos(0.0, 10.0), size(0.1, 1.5), jitter(-0.3, 0.3), spot(-1.0, 11.0);
  Scene s;
  for (std::size_t k = 0; k < n_segments; ++k) {
    const Vec3 c{pos(rng), pos(rng), pos(rng)};
    const double h = size(rng);
    std::int32_t id[4];
    const double cx[4] = {-1, 1, 1, -1}, cy[4] = {-1, -1, 1, 1};
    for (int i = 0; i < 4; ++i)
      id[i] = s.node({c[0] + h * (cx[i] + jitter(rng)), c[1] + h * (cy[i] + jitter(rng)), c[2] + h * jitter(rng)});
    s.segment(id[0], id[1], id[2], k % 5 == 0 ? id[2] : id[3]);
  }
  const auto a = s.node({-5, -5, 4}), b = s.node({15, -5, 5}), c = s.node({15, 15, 6}), d = s.node({-5, 15, 5});
  s.segment(a, b, c, d);
  for (std::size_t i = 0; i < n_slaves; ++i) s.slave(spot(rng), spot(rng), flat_slaves ? 5.0 : spot(rng));
  return s;
}

// A lattice of unit faces z = 0 over [0, 8]^2 and slaves on lattice points and half-points,
// so that slaves sit exactly on inflated box bounds.
Scene lattice_scene() {
  Scene s;
  const int n = 8;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) s.node({double(i), double(j), 0.0});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto v = static_cast<std::int32_t>(i + (n + 1) * j);
      s.segment(v, v + 1, v + n + 2, v + n + 1);
    }
  for (int j = -2; j <= 2 * n + 2; ++j)
    for (int i = -2; i <= 2 * n + 2; ++i)
      for (double z : {0.0, 0.5, 1.0}) s.slave(0.5 * i, 0.5 * j, z);
  return s;
}

std::string difference(const CandidateList& a, const CandidateList& b) {
  if (a.offset.size() != b.offset.size()) return "row counts differ";
  for (std::size_t i = 0; i + 1 < a.offset.size(); ++i) {
    const std::vector<std::int32_t> ra(a.index.begin() + a.offset[i], a.index.begin() + a.offset[i + 1]);
    const std::vector<std::int32_t> rb(b.index.begin() + b.offset[i], b.index.begin() + b.offset[i + 1]);
    if (ra != rb)
      return "row " + std::to_string(i) + ": " + std::to_string(ra.size()) + " vs " + std::to_string(rb.size());
  }
  return a.index == b.index ? "" : "index arrays differ";
}

// Runs f with t threads, restoring the old count.
template <class F>
void with_threads(int t, F&& f) {
  const int old = omp_get_max_threads();
  omp_set_num_threads(t);
  f();
  omp_set_num_threads(old);
}

void expect_buckets_match(const Scene& s, double r, const std::string& what) {
  CandidateList brute, reference;
  with_threads(1, [&] { brute_force_candidates(s.segments(), s.slaves(), r, brute); });
  std::size_t total = 0;
  for (int t : {1, 2}) {
    CandidateList buckets;
    with_threads(t, [&] { find_candidates(s.segments(), s.slaves(), r, buckets); });
    EXPECT_EQ(difference(buckets, brute), "") << what << ", " << t << " thread(s)";
    total = buckets.index.size();
    for (std::size_t i = 0; i < s.sx.size(); ++i)
      for (auto k = buckets.offset[i] + 1; k < buckets.offset[i + 1]; ++k)
        ASSERT_LT(buckets.index[k - 1], buckets.index[k]) << what;
  }
  EXPECT_GT(total, 0u) << what;  // the comparison is not vacuous
}

TEST(ContactGeometry, BucketsEqualBruteForce) {
  for (double r : {0.0, 0.3, 2.0}) {
    const std::string rs = "r = " + std::to_string(r);
    expect_buckets_match(random_scene(1, 400, 3000, false), r, "random, " + rs);
    expect_buckets_match(random_scene(2, 300, 2000, true), r, "flat slaves, " + rs);
    Scene inactive = random_scene(3, 200, 1500, false);
    inactive.active.resize(inactive.sx.size());
    for (std::size_t i = 0; i < inactive.active.size(); ++i) inactive.active[i] = i % 3 != 0;
    inactive.sx[0] = std::nan("");  // inactive: never read
    expect_buckets_match(inactive, r, "inactive slaves, " + rs);
  }
  for (double r : {0.0, 0.5, 1.0}) expect_buckets_match(lattice_scene(), r, "lattice, r = " + std::to_string(r));

  // Degenerate inputs: no segments, no slaves, a single slave.
  Scene one = random_scene(4, 50, 1, false);
  expect_buckets_match(one, 100.0, "one slave");
  CandidateList out;
  Scene none = random_scene(5, 0, 10, false);
  none.nodes.clear();
  find_candidates(none.segments(), none.slaves(), 1.0, out);
  EXPECT_EQ(out.offset.size(), 11u);
  EXPECT_TRUE(out.index.empty());
  Scene no_slaves = random_scene(6, 10, 0, false);
  find_candidates(no_slaves.segments(), no_slaves.slaves(), 1.0, out);
  EXPECT_EQ(out.offset.size(), 1u);
}

TEST(ContactGeometry, BadInputsThrow) {
  Scene s = random_scene(8, 10, 10, false);
  CandidateList out;
  EXPECT_THROW(find_candidates(s.segments(), s.slaves(), -1.0, out), std::invalid_argument);
  EXPECT_THROW(find_candidates(s.segments(), s.slaves(), std::nan(""), out), std::invalid_argument);
  Scene bad_node = s;
  bad_node.nodes[5] = static_cast<std::int32_t>(bad_node.x.size());
  EXPECT_THROW(find_candidates(bad_node.segments(), bad_node.slaves(), 1.0, out), std::runtime_error);
  Scene bad_slave = s;
  bad_slave.sy[3] = std::nan("");
  try {
    find_candidates(bad_slave.segments(), bad_slave.slaves(), 1.0, out);
    ADD_FAILURE() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("slave 3"), std::string::npos) << e.what();
  }
}

// The reference: every segment projected, the nearest within r kept, ties to the lowest index.
std::vector<std::optional<NearestSegment>> brute_force_nearest(const Scene& s, double r) {
  const SegmentSet m = s.segments();
  std::vector<std::optional<NearestSegment>> out(s.sx.size());
  for (std::size_t i = 0; i < s.sx.size(); ++i) {
    if (!s.active.empty() && !s.active[i]) continue;
    for (std::size_t k = 0; k < m.n_segments; ++k) {
      const auto p = project_to_segment({s.sx[i], s.sy[i], s.sz[i]}, m.segment(k));
      if (p.distance <= r && (!out[i] || p.distance < out[i]->projection.distance))
        out[i] = NearestSegment{static_cast<std::int32_t>(k), p};
    }
  }
  return out;
}

void expect_nearest_match(const Scene& s, double r, const std::string& what) {
  const auto brute = brute_force_nearest(s, r);
  std::size_t found = 0;
  for (int t : {1, 2}) {
    std::vector<std::optional<NearestSegment>> near;
    with_threads(t, [&] { near = nearest_segment(s.segments(), s.slaves(), r); });
    ASSERT_EQ(near.size(), brute.size());
    found = 0;
    for (std::size_t i = 0; i < near.size(); ++i) {
      ASSERT_EQ(near[i].has_value(), brute[i].has_value()) << what << ", slave " << i << ", " << t << " thread(s)";
      if (!near[i]) continue;
      ++found;
      EXPECT_EQ(near[i]->segment, brute[i]->segment) << what << ", slave " << i;
      EXPECT_EQ(near[i]->projection.distance, brute[i]->projection.distance) << what << ", slave " << i;
      EXPECT_EQ(near[i]->projection.xi, brute[i]->projection.xi) << what << ", slave " << i;
      EXPECT_EQ(near[i]->projection.eta, brute[i]->projection.eta) << what << ", slave " << i;
    }
  }
  EXPECT_GT(found, 0u) << what;
  EXPECT_LT(found, brute.size()) << what;  // some slaves are out of reach
}

TEST(ContactGeometry, NearestSegmentEqualsBruteForce) {
  for (double r : {0.2, 1.0})
    expect_nearest_match(random_scene(21, 300, 1500, false), r, "random, r = " + std::to_string(r));
  // Within 1 of the huge segment every flat slave is in reach: smaller distances here.
  for (double r : {0.05, 0.2})
    expect_nearest_match(random_scene(22, 200, 1000, true), r, "flat slaves, r = " + std::to_string(r));
  expect_nearest_match(lattice_scene(), 0.6, "lattice");

  // Exact ties: every segment listed twice, the copy after the original; the original wins.
  Scene twice = random_scene(23, 150, 800, false);
  const std::size_t n = twice.nodes.size();
  for (std::size_t k = 0; k < n; ++k) twice.nodes.push_back(twice.nodes[k]);
  expect_nearest_match(twice, 0.5, "duplicated segments");
  const auto near = nearest_segment(twice.segments(), twice.slaves(), 0.5);
  std::size_t found = 0;
  for (const auto& ns : near) {
    if (!ns) continue;
    EXPECT_LT(static_cast<std::size_t>(ns->segment), n / 4);
    ++found;
  }
  EXPECT_GT(found, 0u);

  // A slave exactly at distance r is found; one just beyond is not.
  Scene edge = lattice_scene();
  edge.sx = {4.3}, edge.sy = {4.6}, edge.sz = {0.75};
  EXPECT_TRUE(nearest_segment(edge.segments(), edge.slaves(), 0.75)[0].has_value());
  EXPECT_FALSE(nearest_segment(edge.segments(), edge.slaves(), 0.7499999)[0].has_value());
}

}  // namespace
}  // namespace crater::contact
