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

#include <omp.h>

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
// (cx-1 .. cx+1, cy, cz) are one contiguous run of slots. build() reuses the storage of the
// last build: the neighbour search keeps one grid from call to call.
class CellGrid {
 public:
  CellGrid() = default;
  CellGrid(const double* x, const double* y, const double* z, const double* h, const std::vector<Index>& members,
           double min_edge, double max_cells) {
    build(x, y, z, h, members, min_edge, max_cells, 0);
  }

  // `members` ascending, all below n_points; `h` may be null (nearest_distances needs none).
  // The edge is at least min_edge and is enlarged until the grid has at most max_cells
  // cells, which bounds the memory of sparse clouds in huge boxes. n_points > 0 also maps
  // each member to its slot (slot_of), for searches that go through the points by index.
  void build(const double* x, const double* y, const double* z, const double* h, const std::vector<Index>& members,
             double min_edge, double max_cells, std::size_t n_points) {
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
    cell_.resize(m);
    start_.assign(static_cast<std::size_t>(n_[0] * n_[1] * n_[2]) + 1, 0);
    for (std::size_t k = 0; k < m; ++k) {
      const Index i = members[k];
      cell_[k] = linear(cell_coords(x[i], y[i], z[i]));
      ++start_[static_cast<std::size_t>(cell_[k]) + 1];
    }
    std::partial_sum(start_.begin(), start_.end(), start_.begin());
    fill_.assign(start_.begin(), start_.end() - 1);
    px_.resize(m);
    py_.resize(m);
    pz_.resize(m);
    id_.resize(m);
    ph_.resize(h ? m : 0);
    slot_of_.resize(n_points);
    slot_cell_.resize(m);
    for (std::size_t k = 0; k < m; ++k) {
      const auto c = static_cast<std::size_t>(cell_[k]);
      const std::size_t s = static_cast<std::size_t>(fill_[c]++);
      const Index i = members[k];
      px_[s] = x[i];
      py_[s] = y[i];
      pz_[s] = z[i];
      id_[s] = i;
      slot_cell_[s] = cell_[k];
      if (h) ph_[s] = h[i];
      if (n_points) slot_of_[static_cast<std::size_t>(i)] = static_cast<Index>(s);
    }
  }

  double edge() const { return edge_; }
  double lo(int d) const { return lo_[d]; }
  Cell n(int d) const { return n_[d]; }
  Cell cells() const { return n_[0] * n_[1] * n_[2]; }
  std::array<Cell, 3> coords_of(Cell c) const { return {c % n_[0], (c / n_[0]) % n_[1], c / (n_[0] * n_[1])}; }
  Cell cell_of_slot(std::size_t s) const { return slot_cell_[s]; }
  Index slot_of(std::size_t i) const { return slot_of_[i]; }
  std::size_t cell_end(Cell c) const { return static_cast<std::size_t>(start_[static_cast<std::size_t>(c) + 1]); }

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
  std::vector<std::int64_t> start_, fill_;
  std::vector<Cell> cell_, slot_cell_;
  std::vector<double> px_, py_, pz_, ph_;
  std::vector<Index> id_, slot_of_;
};

// A few cells per point: enough that a dense cloud is never coarsened, few enough that a
// sparse one in a huge box costs memory in proportion to its points.
double cell_cap(std::size_t points) { return 4.0 * static_cast<double>(points) + 64.0; }

// Queries are taken in groups of at most this many consecutive slots of one cell, which share
// one gathered, sorted set of candidates: the points within reach of the group's bounding
// box, which on a lattice spans less than the cell. Smaller groups would have fewer
// candidates a query but gather and sort more often: on a lattice of 16 points a cell, whole
// cells cost the fewest instructions (groups of 4, 8, 16: +45 %, +23 %, +8 %). The cap is for
// cells crowded by a few large h, whose queries then need not share one huge bounding box.
constexpr std::size_t kGroup = 64;

// What one thread needs to search a chunk of queries, kept from build to build (thread_local:
// OpenMP keeps its threads) so that a rebuild every cycle allocates and faults in nothing new.
struct Scratch {
  std::vector<Index> queries;       // the chunk's query slots, ascending (so by cell)
  std::vector<std::uint64_t> key;   // candidates: index << 32 | slot, sorted by index
  std::vector<double> x, y, z, h;   // candidates, copied in index order
  std::vector<Index> id;
  std::vector<double> hit;          // the pair test's outcome, per candidate: 1 or 0
  std::vector<std::size_t> self;    // where each query of the group is among the candidates
  std::vector<Index> rows;          // the chunk's rows, in the order they were found
  std::vector<std::size_t> row_at;  // by query (i - first of chunk): where its row starts
  std::vector<std::size_t> row_len;
};

// The rows of the queries in slots g0 .. g1 (one cell's) appended to s.rows at `used`.
// Candidates are the points within reach of the group's bounding box, R = the largest cutoff
// a query of the group can have; the per-axis gaps to the box round no larger than the
// query's own |dx| (subtraction rounds monotonically) and the cutoffs no larger than R, so no
// pair within_cutoff accepts is dropped; the margin covers a compiler fusing operations.
std::size_t search_group(const CellGrid& g, std::size_t g0, std::size_t g1, double h_max, double skin,
                         std::size_t first, Scratch& s, std::size_t used) {
  const double *px = g.px(), *py = g.py(), *pz = g.pz(), *ph = g.ph();
  const Index* pid = g.id();
  double lo[3] = {px[g0], py[g0], pz[g0]}, hi[3] = {lo[0], lo[1], lo[2]}, hq = ph[g0];
  for (std::size_t q = g0 + 1; q < g1; ++q) {
    lo[0] = std::min(lo[0], px[q]), hi[0] = std::max(hi[0], px[q]);
    lo[1] = std::min(lo[1], py[q]), hi[1] = std::max(hi[1], py[q]);
    lo[2] = std::min(lo[2], pz[q]), hi[2] = std::max(hi[2], pz[q]);
    hq = std::max(hq, ph[q]);
  }
  const double reach = (kSupport * 0.5 * (hq + h_max) + skin) * (1.0 + kEdgeMargin);
  const double reach2 = reach * reach;

  // The 27 cells around the group's: its points are in its cell, and the cell edge is at
  // least the largest cutoff.
  const auto c = g.coords_of(g.cell_of_slot(g0));
  const Cell x0 = std::max<Cell>(c[0] - 1, 0), x1 = std::min<Cell>(c[0] + 1, g.n(0) - 1);
  const Cell y0 = std::max<Cell>(c[1] - 1, 0), y1 = std::min<Cell>(c[1] + 1, g.n(1) - 1);
  const Cell z0 = std::max<Cell>(c[2] - 1, 0), z1 = std::min<Cell>(c[2] + 1, g.n(2) - 1);
  std::size_t total = 0;
  for (Cell cz = z0; cz <= z1; ++cz)
    for (Cell cy = y0; cy <= y1; ++cy) {
      const auto [s0, s1] = g.run(x0, x1, cy, cz);
      total += s1 - s0;
    }
  if (s.key.size() < total) s.key.resize(total);
  std::uint64_t* key = s.key.data();
  std::size_t m = 0;
  for (Cell cz = z0; cz <= z1; ++cz)
    for (Cell cy = y0; cy <= y1; ++cy) {
      const auto [s0, s1] = g.run(x0, x1, cy, cz);
      // Written whether kept or not, the cursor moving on a keep: no branch to mispredict.
      for (std::size_t t = s0; t < s1; ++t) {
        const double dx = std::max({lo[0] - px[t], 0.0, px[t] - hi[0]});
        const double dy = std::max({lo[1] - py[t], 0.0, py[t] - hi[1]});
        const double dz = std::max({lo[2] - pz[t], 0.0, pz[t] - hi[2]});
        key[m] = static_cast<std::uint64_t>(pid[t]) << 32 | t;
        m += static_cast<std::size_t>(dx * dx + dy * dy + dz * dz < reach2);
      }
    }
  // In index order, a query's hits come out ascending: one sort a group replaces one a row.
  std::sort(key, key + m);
  if (s.x.size() < m) s.x.resize(m), s.y.resize(m), s.z.resize(m), s.h.resize(m), s.id.resize(m);
  if (s.hit.size() < m + 1) s.hit.resize(m + 1);
  const std::size_t nq = g1 - g0;
  // A query whose reach underflows to 0 is not its own candidate: its "self" is then the
  // spare entry past the candidates, whose clearing touches nothing.
  s.self.assign(nq, m);
  double *cx = s.x.data(), *cy = s.y.data(), *cz = s.z.data(), *ch = s.h.data();
  Index* cid = s.id.data();
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t t = key[k] & 0xffffffffu;
    cx[k] = px[t], cy[k] = py[t], cz[k] = pz[t], ch[k] = ph[t], cid[k] = pid[t];
    if (t - g0 < nq) s.self[t - g0] = k;  // a query is its own candidate: its gap is 0
  }

  double* hit = s.hit.data();
  for (std::size_t q = g0; q < g1; ++q) {
    const double xi = px[q], yi = py[q], zi = pz[q], hi_ = ph[q];
    // The one pair test, over contiguous arrays with no branch: it vectorises. The outcome is
    // a double since SSE2 (the baseline x86-64 target) has no vectorised double-to-integer
    // mask conversion, which leaves an integer outcome scalar.
#pragma omp simd
    for (std::size_t k = 0; k < m; ++k)
      hit[k] = within_cutoff(xi - cx[k], yi - cy[k], zi - cz[k], hi_, ch[k], skin) ? 1.0 : 0.0;
    hit[s.self[q - g0]] = 0;
    if (s.rows.size() < used + m) s.rows.resize(std::max(used + m, 2 * s.rows.size()));
    // Compacted branch-free: every candidate is written, the cursor moves on a hit (about one
    // candidate in two or three is one, too unpredictable a branch).
    Index* out = s.rows.data() + used;
    std::size_t n = 0;
#pragma GCC unroll 4
    for (std::size_t k = 0; k < m; ++k) {
      out[n] = cid[k];
      n += static_cast<std::size_t>(static_cast<std::int64_t>(hit[k]));  // signed: one instruction
    }
    const auto r = static_cast<std::size_t>(pid[q]) - first;
    s.row_at[r] = used;
    s.row_len[r] = n;
    used += n;
  }
  return used;
}

Scratch& thread_scratch() {
  thread_local Scratch s;
  return s;
}

// The grid is kept too, from the calling thread's last build.
CellGrid& thread_grid() {
  thread_local CellGrid g;
  return g;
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
  CellGrid& grid = thread_grid();
  grid.build(cloud.x, cloud.y, cloud.z, cloud.h, active, support, cell_cap(active.size()), cloud.n_points);

  // One sweep over chunks of consecutive queries, each thread finding a chunk's rows into its
  // own buffer (grouped by cell inside the chunk), then appending them to the list in chunk
  // order: the list comes out the same for any thread count, each pair is tested once, and
  // no buffer holds more than a chunk. The index array is grown, never cleared: a list
  // rebuilt at about its old size costs no fill of zeros (the caller keeps one list from step
  // to step). Chunks are large, since a cell cut by a chunk boundary is gathered twice, yet
  // several a thread, for the balance of a dynamic schedule.
  out.offset.resize(nq + 1);
  out.offset[0] = 0;
  const int threads = omp_get_max_threads();
  const std::size_t chunk =
      std::clamp<std::size_t>((nq + 4 * static_cast<std::size_t>(threads) - 1) / (4 * static_cast<std::size_t>(threads)),
                              std::size_t{1024}, std::size_t{16384});
  const auto n_chunks = static_cast<std::int64_t>((nq + chunk - 1) / chunk);
  std::size_t filled = 0;
#pragma omp parallel
  {
    Scratch& s = thread_scratch();
#pragma omp for ordered schedule(dynamic, 1)
    for (std::int64_t b = 0; b < n_chunks; ++b) {
      const std::size_t first = static_cast<std::size_t>(b) * chunk, last = std::min(first + chunk, nq);
      s.queries.clear();
      for (std::size_t i = first; i < last; ++i)
        if (is_query(cloud, i)) s.queries.push_back(grid.slot_of(i));
      std::sort(s.queries.begin(), s.queries.end());
      s.row_at.assign(last - first, 0);
      s.row_len.assign(last - first, 0);
      std::size_t used = 0;
      // The chunk's queries of one cell are consecutive slots (in index order within a cell).
      for (std::size_t k = 0; k < s.queries.size();) {
        const auto g0 = static_cast<std::size_t>(s.queries[k]);
        const std::size_t cell_end = grid.cell_end(grid.cell_of_slot(g0));
        std::size_t e = k + 1;
        while (e < s.queries.size() && e - k < kGroup && static_cast<std::size_t>(s.queries[e]) < cell_end) ++e;
        used = search_group(grid, g0, g0 + (e - k), h_max, skin, first, s, used);
        k = e;
      }
#pragma omp ordered
      {
        if (out.index.size() < filled + used) out.index.resize(std::max(filled + used, out.index.size() / 4 * 5));
        for (std::size_t i = first; i < last; ++i) {
          const std::size_t r = i - first, n = s.row_len[r];
          std::copy_n(s.rows.data() + s.row_at[r], n, out.index.data() + filled);
          filled += n;
          out.offset[i + 1] = static_cast<std::int64_t>(filled);
        }
      }
    }
  }
  out.index.resize(filled);
  // Growing the list in the ordered appends may have doubled its capacity (the vector's own
  // policy): keep a sixteenth of slack for the next rebuilds, not a whole list.
  if (out.index.capacity() > filled + filled / 8) {
    std::vector<std::int32_t> kept;
    kept.reserve(filled + filled / 16);
    kept.assign(out.index.begin(), out.index.end());
    out.index.swap(kept);
  }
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
