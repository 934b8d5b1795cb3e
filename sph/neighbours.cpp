// One cell grid serves both searches: build_neighbours bins the active points in cells of the
// largest support, nearest_distances bins each group in cells sized to its density. Queries
// only read the grid and write their own rows, so any thread count gives the same result.
#include "sph/neighbours.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

#include "sph/kernel.hpp"

namespace crater::sph {
namespace {

using Index = std::int32_t;
using Cell = std::int64_t;

// The one pair criterion, shared by the cell list and the brute-force reference so that the
// two decide every pair, ties at the cutoff included, with the same floating-point operations.
// It is symmetric in (i, j): the sums are commutative and d is squared.
inline bool within_cutoff(double dx, double dy, double dz, double hi, double hj, double skin) {
  // (kSupport * 0.5) folds to 1: no multiply is spent on it in the innermost loop.
  const double cutoff = kSupport * 0.5 * (hi + hj) + skin;
  return dx * dx + dy * dy + dz * dz < cutoff * cutoff;
}

std::string format_point(const char* what, std::size_t i, double x, double y, double z) {
  std::ostringstream s;
  s << "SPH neighbour search: point " << i << ' ' << what << " (" << x << ", " << y << ", " << z << ')';
  return s.str();
}

void check_size(std::size_t n) {
  if (n > static_cast<std::size_t>(std::numeric_limits<Index>::max()))
    throw std::invalid_argument("SPH neighbour search: " + std::to_string(n) +
                                " points exceed the 32-bit indices of a neighbour list");
}

void check_coordinates(const double* x, const double* y, const double* z, std::size_t i) {
  if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(z[i]))
    throw std::runtime_error(format_point("has a non-finite coordinate", i, x[i], y[i], z[i]));
}

// The points a search sees: the active ones, ascending. Checked here once, so that the grid
// and the brute force can trust every coordinate and smoothing length they read.
std::vector<Index> validated_active_points(const PointCloud& c, double skin) {
  if (c.n_query > c.n_points)
    throw std::invalid_argument("SPH neighbour search: n_query (" + std::to_string(c.n_query) + ") exceeds n_points (" +
                                std::to_string(c.n_points) + ")");
  if (c.n_points > 0 && (!c.x || !c.y || !c.z || !c.h))
    throw std::invalid_argument("SPH neighbour search: null coordinate or smoothing-length array");
  if (!std::isfinite(skin) || skin < 0.0)
    throw std::invalid_argument("SPH neighbour search: the skin must be finite and >= 0, got " + std::to_string(skin));
  check_size(c.n_points);
  std::vector<Index> active;
  active.reserve(c.n_points);
  for (std::size_t i = 0; i < c.n_points; ++i) {
    if (c.active && !c.active[i]) continue;
    check_coordinates(c.x, c.y, c.z, i);
    if (!std::isfinite(c.h[i]) || c.h[i] < 0.0)
      throw std::runtime_error("SPH neighbour search: point " + std::to_string(i) + " has smoothing length " +
                               std::to_string(c.h[i]) + " (must be finite and >= 0)");
    active.push_back(static_cast<Index>(i));
  }
  return active;
}

// Cell edges are widened by this fraction over the distance they must cover. A point's cell
// is floor((x - origin) / edge), and the rounding of that quotient, at most a few ulps of the
// number of cells along an axis (capped at a few times the number of points), could otherwise
// put two points closer than the edge two cells apart, and the pair would be missed.
constexpr double kEdgeMargin = 1e-6;

// Points binned in a box of cubic cells by a counting sort: the points of cell c are slots
// start[c] .. start[c+1] in ascending index order, their coordinates copied contiguously so
// that a query sweeps memory linearly. Cells are numbered x fastest, so the three cells
// (cx-1 .. cx+1, cy, cz) are one contiguous run of slots.
class CellGrid {
 public:
  // `members` ascending; `h` may be null (nearest_distances needs none). The edge is at least
  // min_edge and is enlarged until the grid has at most max_cells cells, which bounds the
  // memory of sparse clouds in huge boxes.
  CellGrid(const double* x, const double* y, const double* z, const double* h, const std::vector<Index>& members,
           double min_edge, double max_cells) {
    const std::array<const double*, 3> coord{x, y, z};
    for (int d = 0; d < 3; ++d) {
      lo_[d] = std::numeric_limits<double>::infinity();
      double hi = -lo_[d];
      for (Index i : members) {
        lo_[d] = std::min(lo_[d], coord[d][i]);
        hi = std::max(hi, coord[d][i]);
      }
      extent_[d] = members.empty() ? 0.0 : hi - lo_[d];
      if (!std::isfinite(extent_[d]))
        throw std::runtime_error("SPH neighbour search: the points span more than the range of a double");
    }
    edge_ = min_edge * (1.0 + kEdgeMargin);
    if (!(edge_ > 0.0) || !std::isfinite(edge_)) edge_ = std::max({extent_[0], extent_[1], extent_[2], 1.0});
    for (;;) {
      double cells = 1.0;
      for (int d = 0; d < 3; ++d) cells *= std::floor(extent_[d] / edge_) + 1.0;
      if (cells <= std::max(max_cells, 1.0)) break;
      // Not a pure cube-root step: a flat or thin cloud loses cells in fewer than 3 directions.
      edge_ *= std::max(std::cbrt(cells / max_cells), 1.01);
    }
    inv_edge_ = 1.0 / edge_;
    for (int d = 0; d < 3; ++d) n_[d] = static_cast<Cell>(std::floor(extent_[d] * inv_edge_)) + 1;

    const std::size_t m = members.size();
    std::vector<Cell> cell_of(m);
    start_.assign(static_cast<std::size_t>(n_[0] * n_[1] * n_[2]) + 1, 0);
    for (std::size_t k = 0; k < m; ++k) {
      const Index i = members[k];
      cell_of[k] = linear(cell_coords(x[i], y[i], z[i]));
      ++start_[static_cast<std::size_t>(cell_of[k]) + 1];
    }
    std::partial_sum(start_.begin(), start_.end(), start_.begin());
    std::vector<std::int64_t> fill(start_.begin(), start_.end() - 1);
    px_.resize(m);
    py_.resize(m);
    pz_.resize(m);
    id_.resize(m);
    if (h) ph_.resize(m);
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t s = static_cast<std::size_t>(fill[static_cast<std::size_t>(cell_of[k])]++);
      const Index i = members[k];
      px_[s] = x[i];
      py_[s] = y[i];
      pz_[s] = z[i];
      id_[s] = i;
      if (h) ph_[s] = h[i];
    }
  }

  double edge() const { return edge_; }
  double lo(int d) const { return lo_[d]; }
  Cell n(int d) const { return n_[d]; }
  Cell cells() const { return n_[0] * n_[1] * n_[2]; }
  std::array<Cell, 3> coords_of(Cell c) const { return {c % n_[0], (c / n_[0]) % n_[1], c / (n_[0] * n_[1])}; }
  std::pair<std::size_t, std::size_t> slots(Cell c) const {
    return {static_cast<std::size_t>(start_[static_cast<std::size_t>(c)]),
            static_cast<std::size_t>(start_[static_cast<std::size_t>(c) + 1])};
  }

  // Clamped, so that a point on the far face, or one rounded past it, lands in the last cell.
  std::array<Cell, 3> cell_coords(double x, double y, double z) const {
    const double p[3] = {x, y, z};
    std::array<Cell, 3> c{};
    for (int d = 0; d < 3; ++d)
      c[d] = std::clamp(static_cast<Cell>(std::floor((p[d] - lo_[d]) * inv_edge_)), Cell{0}, n_[d] - 1);
    return c;
  }

  // Slots of the cells (x0 .. x1, cy, cz), x0 <= x1 inside the grid.
  std::pair<std::size_t, std::size_t> run(Cell x0, Cell x1, Cell cy, Cell cz) const {
    const Cell row = n_[0] * (cy + n_[1] * cz);
    return {static_cast<std::size_t>(start_[static_cast<std::size_t>(row + x0)]),
            static_cast<std::size_t>(start_[static_cast<std::size_t>(row + x1 + 1)])};
  }

  const double* px() const { return px_.data(); }
  const double* py() const { return py_.data(); }
  const double* pz() const { return pz_.data(); }
  const double* ph() const { return ph_.data(); }
  const Index* id() const { return id_.data(); }

 private:
  Cell linear(const std::array<Cell, 3>& c) const { return c[0] + n_[0] * (c[1] + n_[1] * c[2]); }

  double lo_[3] = {0, 0, 0};
  double extent_[3] = {0, 0, 0};
  double edge_ = 1.0;
  double inv_edge_ = 1.0;
  Cell n_[3] = {1, 1, 1};
  std::vector<std::int64_t> start_;
  std::vector<double> px_, py_, pz_, ph_;
  std::vector<Index> id_;
};

// A few cells per point: enough that a dense cloud is never coarsened, few enough that a
// sparse one in a huge box costs memory in proportion to its points.
double cell_cap(std::size_t points) { return 4.0 * static_cast<double>(points) + 64.0; }

// A query point, read from the grid's copy, which lies in cell order: reading the cloud's own
// arrays at the point's index would miss the cache when indices are not in space order.
struct Query {
  double x, y, z, h;
  Index i;
};

// The candidates of one cell's queries: the points of the (up to) 27 cells around it, copied
// into one contiguous buffer that the cell's queries sweep. Sorted by index when the rows are
// filled, so that a query's hits, taken in this order, come out ascending: one sort a cell
// replaces a sort a row. Counting does not care about the order and skips the sort.
class Candidates {
 public:
  // Points farther than an edge from the cell's box (widened by the margin, for queries that
  // rounding put in it from just outside) cannot be any query's neighbours: dropping them
  // leaves the box's neighbourhood, about 20.6 cells' worth of the 27 cells' points.
  void gather(const CellGrid& g, Cell cell, bool by_index) {
    const auto c = g.coords_of(cell);
    const double e = g.edge(), widen = kEdgeMargin * e;
    double box_lo[3], box_hi[3];
    for (int d = 0; d < 3; ++d) {
      box_lo[d] = g.lo(d) + static_cast<double>(c[d]) * e - widen;
      box_hi[d] = box_lo[d] + e + 2.0 * widen;
    }
    const double *px = g.px(), *py = g.py(), *pz = g.pz();
    const Cell x0 = std::max<Cell>(c[0] - 1, 0), x1 = std::min<Cell>(c[0] + 1, g.n(0) - 1);
    key_.clear();
    for (Cell cz = std::max<Cell>(c[2] - 1, 0); cz <= std::min<Cell>(c[2] + 1, g.n(2) - 1); ++cz)
      for (Cell cy = std::max<Cell>(c[1] - 1, 0); cy <= std::min<Cell>(c[1] + 1, g.n(1) - 1); ++cy) {
        const auto [s0, s1] = g.run(x0, x1, cy, cz);
        for (std::size_t s = s0; s < s1; ++s) {
          const double dx = std::max({box_lo[0] - px[s], 0.0, px[s] - box_hi[0]});
          const double dy = std::max({box_lo[1] - py[s], 0.0, py[s] - box_hi[1]});
          const double dz = std::max({box_lo[2] - pz[s], 0.0, pz[s] - box_hi[2]});
          if (dx * dx + dy * dy + dz * dz < e * e) key_.push_back(static_cast<std::uint64_t>(g.id()[s]) << 32 | s);
        }
      }
    if (by_index) std::sort(key_.begin(), key_.end());
    const std::size_t m = key_.size();
    x_.resize(m);
    y_.resize(m);
    z_.resize(m);
    h_.resize(m);
    id_.resize(m);
    for (std::size_t k = 0; k < m; ++k) {
      const std::size_t s = key_[k] & 0xffffffffu;
      x_[k] = g.px()[s];
      y_[k] = g.py()[s];
      z_[k] = g.pz()[s];
      h_[k] = g.ph()[s];
      id_[k] = g.id()[s];
    }
  }

  std::size_t size() const { return id_.size(); }

  // The number of neighbours of point i. Point i is one of its own cell's candidates and
  // passes the test against itself unless its cutoff is 0, so it is taken off at the end
  // rather than tested for in the loop, which then vectorises.
  std::size_t count(const Query& q, double skin) const {
    const double xi = q.x, yi = q.y, zi = q.z, hi = q.h;
    const double *x = x_.data(), *y = y_.data(), *z = z_.data(), *h = h_.data();
    const std::size_t m = id_.size();
    std::size_t n = 0;
    // An integer sum is exact in any order, so letting it vectorise changes nothing.
#pragma omp simd reduction(+ : n)
    for (std::size_t k = 0; k < m; ++k)
      n += static_cast<std::size_t>(within_cutoff(xi - x[k], yi - y[k], zi - z[k], hi, h[k], skin));
    return n - static_cast<std::size_t>(within_cutoff(0.0, 0.0, 0.0, hi, hi, skin));
  }

  // The neighbours of point i, ascending, into row[0 .. room); returns their number, which
  // is room unless the counting sweep decided some pair differently. Compacted branch-free
  // into a scratch row first (every candidate is written, the cursor moves on a hit): about
  // one candidate in six is a neighbour, too unpredictable a branch, and writing so into the
  // list itself would spill one past the row, into another thread's.
  std::size_t fill(const Query& q, double skin, Index* row, std::size_t room) {
    const double xi = q.x, yi = q.y, zi = q.z, hi = q.h;
    const Index i = q.i;
    const double *x = x_.data(), *y = y_.data(), *z = z_.data(), *h = h_.data();
    const Index* id = id_.data();
    const std::size_t m = id_.size();
    scratch_.resize(m);
    Index* out = scratch_.data();
    std::size_t n = 0;
    for (std::size_t k = 0; k < m; ++k) {
      out[n] = id[k];
      n += static_cast<std::size_t>(within_cutoff(xi - x[k], yi - y[k], zi - z[k], hi, h[k], skin) & (id[k] != i));
    }
    std::copy_n(out, std::min(n, room), row);
    return n;
  }

 private:
  std::vector<std::uint64_t> key_;  // index << 32 | slot: sorting it sorts by index
  std::vector<double> x_, y_, z_, h_;
  std::vector<Index> id_;
  std::vector<Index> scratch_;
};

// Calls visit(candidates, query) once for every query i (active, i < n_query), with the
// candidates of i's cell (by index if asked), from the threads of one parallel sweep over
// the cells; which thread handles a row never changes its content.
template <typename Visit>
void sweep_queries(const CellGrid& g, std::size_t n_query, bool by_index, Visit&& visit) {
  const auto nq = static_cast<Index>(n_query);
#pragma omp parallel
  {
    Candidates cand;
#pragma omp for schedule(dynamic, 16)
    for (Cell cell = 0; cell < g.cells(); ++cell) {
      const auto [s0, s1] = g.slots(cell);
      if (s0 == s1 || g.id()[s0] >= nq) continue;  // ascending: the first is the smallest
      cand.gather(g, cell, by_index);
      for (std::size_t s = s0; s < s1 && g.id()[s] < nq; ++s)
        visit(cand, Query{g.px()[s], g.py()[s], g.pz()[s], g.ph()[s], g.id()[s]});
    }
  }
}

bool is_query(const PointCloud& c, std::size_t i) { return !c.active || c.active[i]; }

void empty_list(std::size_t n_query, NeighbourList& out) {
  out.offset.assign(n_query + 1, 0);
  out.index.clear();
}

}  // namespace

void build_neighbours(const PointCloud& cloud, double skin, NeighbourList& out) {
  const std::vector<Index> active = validated_active_points(cloud, skin);
  const std::size_t nq = cloud.n_query;
  double h_max = 0.0;
  for (Index i : active) h_max = std::max(h_max, cloud.h[i]);
  // Every pair cutoff kSupport (h_i + h_j)/2 + skin rounds to at most this, so the 27 cells
  // around a query hold all its neighbours.
  const double support = kSupport * h_max + skin;
  // A zero support: the strict criterion admits no pair, not even coincident points.
  if (active.empty() || nq == 0 || support == 0.0) {
    empty_list(nq, out);
    return;
  }
  // The index array is not cleared: every entry is overwritten, and a list rebuilt at about
  // its old size then costs no fill of zeros (the caller keeps one list from step to step).
  out.offset.assign(nq + 1, 0);
  const CellGrid grid(cloud.x, cloud.y, cloud.z, cloud.h, active, support, cell_cap(active.size()));

  // Counting in a first sweep and filling in place in a second evaluates every pair twice,
  // but needs no buffer beyond the list itself, which the caller keeps from one build to the
  // next: per-thread buffers of the rows, freed and faulted in again at every build, cost more.
  sweep_queries(grid, nq, false, [&](const Candidates& cand, const Query& q) {
    out.offset[static_cast<std::size_t>(q.i) + 1] = static_cast<std::int64_t>(cand.count(q, skin));
  });
  std::partial_sum(out.offset.begin(), out.offset.end(), out.offset.begin());  // counts to offsets
  out.index.resize(static_cast<std::size_t>(out.offset[nq]));
  // The two sweeps run the same predicate on the same values, so they agree; a compiler that
  // fused the multiply-adds differently in the vectorised count (-march=native) could break
  // that, and a row that does not match its count is caught rather than overrun.
  bool agree = true;
  sweep_queries(grid, nq, true, [&](Candidates& cand, const Query& q) {
    const auto i = static_cast<std::size_t>(q.i);
    if (cand.fill(q, skin, out.index.data() + out.offset[i], out.count(i)) != out.count(i)) {
#pragma omp atomic write
      agree = false;
    }
  });
  if (!agree) throw std::logic_error("SPH neighbour search: the counting and filling sweeps disagree");
}

void brute_force_neighbours(const PointCloud& cloud, double skin, NeighbourList& out) {
  const std::vector<Index> active = validated_active_points(cloud, skin);
  const std::size_t nq = cloud.n_query;
  empty_list(nq, out);
  for (std::size_t i = 0; i < nq; ++i) {
    if (is_query(cloud, i))
      for (Index j : active)
        if (j != static_cast<Index>(i) && within_cutoff(cloud.x[i] - cloud.x[j], cloud.y[i] - cloud.y[j],
                                                        cloud.z[i] - cloud.z[j], cloud.h[i], cloud.h[j], skin))
          out.index.push_back(j);
    out.offset[i + 1] = static_cast<std::int64_t>(out.index.size());
  }
}

namespace {

// A cell edge giving about `per_cell` points a cell for m points spread evenly over a box of
// these extents. A flat cloud (a layer of particles) or a line would get cells far thinner
// than its spacing from a volume estimate, so directions thinner than the edge drop out of it.
double density_edge(std::array<double, 3> extent, std::size_t m, double per_cell) {
  std::sort(extent.begin(), extent.end(), std::greater<>());
  const double cells = std::max(static_cast<double>(m) / per_cell, 1.0);
  double edge = std::cbrt(extent[0] * extent[1] * extent[2] / cells);
  if (edge < extent[2]) return edge;
  edge = std::sqrt(extent[0] * extent[1] / cells);
  if (edge < extent[1]) return edge;
  edge = extent[0] / cells;
  return edge > 0.0 ? edge : 1.0;  // all points at one place: any edge, one cell
}

std::array<double, 3> extents(const double* x, const double* y, const double* z, const std::vector<Index>& members) {
  std::array<double, 3> e{};
  const std::array<const double*, 3> coord{x, y, z};
  for (int d = 0; d < 3; ++d) {
    const auto [lo, hi] = std::minmax_element(members.begin(), members.end(),
                                              [&](Index a, Index b) { return coord[d][a] < coord[d][b]; });
    e[d] = coord[d][*hi] - coord[d][*lo];
  }
  return e;
}

// Squared distance from point i to the nearest other member, searching rings of cells of
// growing Chebyshev radius r around i's cell. Every point beyond ring r is at least r edges
// away (i lies inside its own cell), so the search stops once the best found is closer.
double nearest_squared(const CellGrid& g, const double* x, const double* y, const double* z, Index i) {
  const double xi = x[i], yi = y[i], zi = z[i];
  const auto c = g.cell_coords(xi, yi, zi);
  const double *px = g.px(), *py = g.py(), *pz = g.pz();
  const Index* id = g.id();
  double best = std::numeric_limits<double>::infinity();
  // Returns true on finding a duplicate, which ends the search at once: without that, m
  // points at one place (one cell) would cost m^2.
  auto scan = [&](Cell x0, Cell x1, Cell cy, Cell cz) {
    const auto [s0, s1] = g.run(x0, x1, cy, cz);
    for (std::size_t s = s0; s < s1; ++s) {
      const double dx = xi - px[s], dy = yi - py[s], dz = zi - pz[s];
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (d2 < best && id[s] != i) {
        best = d2;
        if (d2 == 0.0) return true;
      }
    }
    return false;
  };
  const Cell widest = std::max({g.n(0), g.n(1), g.n(2)});
  for (Cell r = 0; r < widest; ++r) {
    const Cell x0 = std::max<Cell>(c[0] - r, 0), x1 = std::min<Cell>(c[0] + r, g.n(0) - 1);
    for (Cell cz = std::max<Cell>(c[2] - r, 0); cz <= std::min<Cell>(c[2] + r, g.n(2) - 1); ++cz)
      for (Cell cy = std::max<Cell>(c[1] - r, 0); cy <= std::min<Cell>(c[1] + r, g.n(1) - 1); ++cy) {
        bool duplicate;
        if (std::abs(cz - c[2]) == r || std::abs(cy - c[1]) == r)
          duplicate = scan(x0, x1, cy, cz);  // a face of the ring's cube: the whole row
        else                                 // inside the cube: only the row's two ends
          duplicate = (c[0] - r >= 0 && scan(c[0] - r, c[0] - r, cy, cz)) ||
                      (c[0] + r < g.n(0) && scan(c[0] + r, c[0] + r, cy, cz));
        if (duplicate) return 0.0;
      }
    const double reach = (static_cast<double>(r) - kEdgeMargin) * g.edge();
    if (reach > 0.0 && best < reach * reach) break;
  }
  return best;
}

}  // namespace

std::vector<double> nearest_distances(const double* x, const double* y, const double* z, const std::int32_t* group,
                                      std::size_t n) {
  check_size(n);
  if (n > 0 && (!x || !y || !z)) throw std::invalid_argument("SPH nearest distances: null coordinate array");
  for (std::size_t i = 0; i < n; ++i) check_coordinates(x, y, z, i);
  std::vector<double> out(n, std::numeric_limits<double>::infinity());

  // Each group gets its own grid: a small part next to a large one is then neither searched
  // through the other's points nor given cells sized for them.
  std::vector<Index> order(n);
  std::iota(order.begin(), order.end(), Index{0});
  if (group) std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) { return group[a] < group[b]; });
  for (std::size_t b = 0; b < n;) {
    std::size_t e = b + 1;
    while (e < n && (!group || group[order[e]] == group[order[b]])) ++e;
    const std::vector<Index> members(order.begin() + static_cast<std::ptrdiff_t>(b),
                                     order.begin() + static_cast<std::ptrdiff_t>(e));
    b = e;
    if (members.size() < 2) continue;
    // About 8 points a cell: a lattice point's nearest neighbour is then inside ring 1.
    const double edge = density_edge(extents(x, y, z, members), members.size(), 8.0);
    const CellGrid grid(x, y, z, nullptr, members, edge, cell_cap(members.size()));
    const auto m = static_cast<std::int64_t>(members.size());
#pragma omp parallel for schedule(dynamic, 256)
    for (std::int64_t k = 0; k < m; ++k) {
      const Index i = members[static_cast<std::size_t>(k)];
      out[static_cast<std::size_t>(i)] = std::sqrt(nearest_squared(grid, x, y, z, i));
    }
  }
  return out;
}

}  // namespace crater::sph
