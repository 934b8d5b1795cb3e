#pragma once
// Neighbour lists for particles of variable smoothing length: a cell list with cells of the
// largest support, queried in parallel, each query independent, so the lists are the same
// whatever the thread count. A pair (i, j) are neighbours when
//   |x_i - x_j| < kSupport (h_i + h_j) / 2 + skin;
// the skin lets a list serve several steps (the caller rebuilds it when a particle has moved,
// or its h has grown, by more than the skin allows).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace crater::sph {

// Compressed rows: the neighbours of query i are index[offset[i] .. offset[i+1]), in ascending
// order of j, i itself excluded.
struct NeighbourList {
  std::vector<std::int64_t> offset;
  std::vector<std::int32_t> index;
  std::size_t count(std::size_t i) const { return static_cast<std::size_t>(offset[i + 1] - offset[i]); }
};

// Points 0..n_points-1 at (x, y, z) with smoothing lengths h. The first n_query points are
// queried (the rest, e.g. symmetry ghosts, appear only as neighbours). active (may be null):
// points with active[j] == 0 are neither queried (their row is empty) nor found.
struct PointCloud {
  const double* x = nullptr;
  const double* y = nullptr;
  const double* z = nullptr;
  const double* h = nullptr;
  const std::uint8_t* active = nullptr;
  std::size_t n_points = 0;
  std::size_t n_query = 0;
};

// Throws std::runtime_error naming the point for an active point with a non-finite coordinate
// or smoothing length (or h < 0), std::invalid_argument for n_query > n_points, skin < 0 or
// non-finite, or null arrays. Inactive points' coordinates are never read. out's index array
// is reused: keeping one list from build to build spares its allocation.
void build_neighbours(const PointCloud& cloud, double skin, NeighbourList& out);

// The O(N^2) reference the cell list is tested against.
void brute_force_neighbours(const PointCloud& cloud, double skin, NeighbourList& out);

// For each point, the distance to the nearest other point of the same group (group[i] equal),
// or +infinity if it has none: LS-DYNA's initial smoothing length is CSLH x the largest of
// these over a part. group may be null: all points in one group. A non-finite coordinate
// throws std::runtime_error naming the point.
std::vector<double> nearest_distances(const double* x, const double* y, const double* z, const std::int32_t* group,
                                      std::size_t n);

}  // namespace crater::sph
