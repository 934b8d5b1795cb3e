// The grid spans the active slaves' bounding box only: a segment outside it cannot be any
// slave's candidate and is never binned. A cell coordinate is floor((v - lo) / edge), clamped
// to the grid, computed by the one function for slaves and for box bounds: every operation
// in it is monotonic in v, so lo_d - r <= p_d <= hi_d + r puts p's cell inside the box's
// range of cells exactly, with no margin. Segments are binned in ascending order by a
// counting sort, so each cell's list, and every row filtered from it, is ascending.
#include "contact/segment_buckets.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace crater::contact {
namespace {

using Cell = std::int64_t;

struct Box {
  double lo[3];
  double hi[3];
};

// The one candidate test, shared by the buckets and the brute force.
inline bool contains(const Box& b, double x, double y, double z) {
  return x >= b.lo[0] && x <= b.hi[0] && y >= b.lo[1] && y <= b.hi[1] && z >= b.lo[2] && z <= b.hi[2];
}

bool is_active(const SlavePoints& s, std::size_t i) { return !s.active || s.active[i]; }

void check_arguments(const SegmentSet& m, const SlavePoints& s, double r) {
  if (!std::isfinite(r) || r < 0.0)
    throw std::invalid_argument("contact search: the search distance must be finite and >= 0, got " +
                                std::to_string(r));
  if (m.n_segments > 0 && (!m.nodes || !m.x || !m.y || !m.z))
    throw std::invalid_argument("contact search: null segment node or coordinate array");
  if (s.n > 0 && (!s.x || !s.y || !s.z)) throw std::invalid_argument("contact search: null slave coordinate array");
  if (m.n_segments > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw std::invalid_argument("contact search: " + std::to_string(m.n_segments) +
                                " segments exceed the 32-bit indices of a candidate list");
}

// Each segment's box inflated by r, checked once so that no later loop meets a bad node.
// `magnitude` gets the largest |coordinate| of any segment node.
std::vector<Box> inflated_boxes(const SegmentSet& m, double r, double* magnitude) {
  std::vector<Box> boxes(m.n_segments);
  double big = 0.0;
  for (std::size_t s = 0; s < m.n_segments; ++s) {
    Box& b = boxes[s];
    for (int d = 0; d < 3; ++d) b.lo[d] = std::numeric_limits<double>::infinity(), b.hi[d] = -b.lo[d];
    for (std::size_t k = 0; k < 4; ++k) {
      const std::int32_t node = m.nodes[4 * s + k];
      if (node < 0 || static_cast<std::size_t>(node) >= m.n_nodes)
        throw std::runtime_error("contact search: segment " + std::to_string(s) + " has node index " +
                                 std::to_string(node) + " outside 0.." + std::to_string(m.n_nodes) + "-1");
      const double c[3] = {m.x[node], m.y[node], m.z[node]};
      for (int d = 0; d < 3; ++d) {
        if (!std::isfinite(c[d])) {
          std::ostringstream msg;
          msg << "contact search: segment " << s << ", node index " << node << " has a non-finite coordinate (" << c[0]
              << ", " << c[1] << ", " << c[2] << ')';
          throw std::runtime_error(msg.str());
        }
        b.lo[d] = std::min(b.lo[d], c[d]);
        b.hi[d] = std::max(b.hi[d], c[d]);
        big = std::max(big, std::abs(c[d]));
      }
    }
    for (int d = 0; d < 3; ++d) b.lo[d] -= r, b.hi[d] += r;
  }
  if (magnitude) *magnitude = big;
  return boxes;
}

void check_slaves(const SlavePoints& s) {
  for (std::size_t i = 0; i < s.n; ++i)
    if (is_active(s, i) && (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]) || !std::isfinite(s.z[i]))) {
      std::ostringstream msg;
      msg << "contact search: slave " << i << " has a non-finite coordinate (" << s.x[i] << ", " << s.y[i] << ", "
          << s.z[i] << ')';
      throw std::runtime_error(msg.str());
    }
}

class Buckets {
 public:
  Buckets(const std::vector<Box>& boxes, const SlavePoints& s) {
    std::size_t n_active = 0;
    double hi[3];
    for (int d = 0; d < 3; ++d) lo_[d] = std::numeric_limits<double>::infinity(), hi[d] = -lo_[d];
    const double* coord[3] = {s.x, s.y, s.z};
    for (std::size_t i = 0; i < s.n; ++i) {
      if (!is_active(s, i)) continue;
      ++n_active;
      for (int d = 0; d < 3; ++d) lo_[d] = std::min(lo_[d], coord[d][i]), hi[d] = std::max(hi[d], coord[d][i]);
    }
    if (n_active == 0) return;  // one empty cell

    // Segments that overlap the slaves' box: only they are binned.
    std::vector<std::int32_t> kept;
    double size_sum = 0.0;
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      const Box& b = boxes[k];
      bool overlaps = true;
      for (int d = 0; d < 3; ++d) overlaps = overlaps && b.hi[d] >= lo_[d] && b.lo[d] <= hi[d];
      if (!overlaps) continue;
      kept.push_back(static_cast<std::int32_t>(k));
      // The part of the box inside the slaves' box: a huge far-field face must not make every
      // cell huge.
      double size = 0.0;
      for (int d = 0; d < 3; ++d) size = std::max(size, std::min(b.hi[d], hi[d]) - std::max(b.lo[d], lo_[d]));
      size_sum += size;
    }

    double extent[3];
    for (int d = 0; d < 3; ++d) {
      extent[d] = hi[d] - lo_[d];
      if (!std::isfinite(extent[d]))
        throw std::runtime_error("contact search: the slaves span more than the range of a double");
    }
    // Cells about the size of a segment's inflated box: a segment then lands in a few cells
    // and a cell holds a few segments. Capped in number, which bounds the memory when
    // segments are tiny next to the slaves' spread.
    edge_ = kept.empty() ? 0.0 : size_sum / static_cast<double>(kept.size());
    if (!(edge_ > 0.0) || !std::isfinite(edge_)) edge_ = std::max({extent[0], extent[1], extent[2], 1.0});
    const double max_cells = 4.0 * static_cast<double>(n_active + kept.size()) + 64.0;
    for (;;) {
      double cells = 1.0;
      for (int d = 0; d < 3; ++d) cells *= std::floor(extent[d] / edge_) + 1.0;
      if (cells <= max_cells) break;
      edge_ *= std::max(std::cbrt(cells / max_cells), 1.01);
    }
    inv_edge_ = 1.0 / edge_;
    for (int d = 0; d < 3; ++d) n_[d] = static_cast<Cell>(std::floor(extent[d] * inv_edge_)) + 1;

    start_.assign(static_cast<std::size_t>(n_[0] * n_[1] * n_[2]) + 1, 0);
    const auto for_cells = [&](const Box& b, auto&& f) {
      Cell c0[3], c1[3];
      for (int d = 0; d < 3; ++d) c0[d] = coord_of(b.lo[d], d), c1[d] = coord_of(b.hi[d], d);
      for (Cell cz = c0[2]; cz <= c1[2]; ++cz)
        for (Cell cy = c0[1]; cy <= c1[1]; ++cy)
          for (Cell cx = c0[0]; cx <= c1[0]; ++cx) f(static_cast<std::size_t>(cx + n_[0] * (cy + n_[1] * cz)));
    };
    for (std::int32_t k : kept) for_cells(boxes[static_cast<std::size_t>(k)], [&](std::size_t c) { ++start_[c + 1]; });
    std::partial_sum(start_.begin(), start_.end(), start_.begin());
    std::vector<std::int64_t> fill(start_.begin(), start_.end() - 1);
    list_.resize(static_cast<std::size_t>(start_.back()));
    for (std::int32_t k : kept)
      for_cells(boxes[static_cast<std::size_t>(k)],
                [&](std::size_t c) { list_[static_cast<std::size_t>(fill[c]++)] = k; });
  }

  // The segments binned in the cell of (x, y, z), ascending.
  std::pair<const std::int32_t*, const std::int32_t*> cell_list(double x, double y, double z) const {
    if (list_.empty()) return {nullptr, nullptr};
    const auto c = static_cast<std::size_t>(coord_of(x, 0) + n_[0] * (coord_of(y, 1) + n_[1] * coord_of(z, 2)));
    return {list_.data() + start_[c], list_.data() + start_[c + 1]};
  }

 private:
  // Clamped in floating point, before the conversion: a box bound far outside the grid would
  // overflow the integer. Monotonic in v, which the exactness of the search rests on.
  Cell coord_of(double v, int d) const {
    const double q = std::floor((v - lo_[d]) * inv_edge_);
    return static_cast<Cell>(std::clamp(q, 0.0, static_cast<double>(n_[d] - 1)));
  }

  double lo_[3] = {0, 0, 0};
  double edge_ = 1.0;
  double inv_edge_ = 1.0;
  Cell n_[3] = {1, 1, 1};
  std::vector<std::int64_t> start_;
  std::vector<std::int32_t> list_;
};

// The rows of every slave from `cell_of` (the candidates to filter), in two parallel passes:
// count, then fill at the prefix sums. Each row is written by one iteration: the same list
// for any thread count and schedule.
template <class CellOf>
void fill_rows(const std::vector<Box>& boxes, const SlavePoints& s, CellOf cell_of, CandidateList& out) {
  out.offset.assign(s.n + 1, 0);
  const auto n = static_cast<std::int64_t>(s.n);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (!is_active(s, i)) continue;
    const auto [b, e] = cell_of(i);
    std::int64_t count = 0;
    for (const std::int32_t* k = b; k != e; ++k)
      count += contains(boxes[static_cast<std::size_t>(*k)], s.x[i], s.y[i], s.z[i]) ? 1 : 0;
    out.offset[i + 1] = count;
  }
  std::partial_sum(out.offset.begin(), out.offset.end(), out.offset.begin());
  out.index.resize(static_cast<std::size_t>(out.offset.back()));
#pragma omp parallel for schedule(dynamic, 256)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (!is_active(s, i)) continue;
    const auto [b, e] = cell_of(i);
    std::int32_t* row = out.index.data() + out.offset[i];
    for (const std::int32_t* k = b; k != e; ++k)
      if (contains(boxes[static_cast<std::size_t>(*k)], s.x[i], s.y[i], s.z[i])) *row++ = *k;
  }
}

void search(const SegmentSet& m, const SlavePoints& s, double r, CandidateList& out) {
  const std::vector<Box> boxes = inflated_boxes(m, r, nullptr);
  check_slaves(s);
  const Buckets buckets(boxes, s);
  fill_rows(
      boxes, s, [&](std::size_t i) { return buckets.cell_list(s.x[i], s.y[i], s.z[i]); }, out);
}

}  // namespace

SegmentNodes SegmentSet::segment(std::size_t s) const {
  SegmentNodes n;
  for (std::size_t k = 0; k < 4; ++k) {
    const auto node = static_cast<std::size_t>(nodes[4 * s + k]);
    n[k] = {x[node], y[node], z[node]};
  }
  return n;
}

void find_candidates(const SegmentSet& segments, const SlavePoints& slaves, double search_distance,
                     CandidateList& out) {
  check_arguments(segments, slaves, search_distance);
  search(segments, slaves, search_distance, out);
}

void brute_force_candidates(const SegmentSet& segments, const SlavePoints& slaves, double search_distance,
                            CandidateList& out) {
  check_arguments(segments, slaves, search_distance);
  const std::vector<Box> boxes = inflated_boxes(segments, search_distance, nullptr);
  check_slaves(slaves);
  std::vector<std::int32_t> all(boxes.size());
  std::iota(all.begin(), all.end(), std::int32_t{0});
  const std::pair<const std::int32_t*, const std::int32_t*> every{all.data(), all.data() + all.size()};
  fill_rows(
      boxes, slaves, [&](std::size_t) { return every; }, out);
}

std::vector<std::optional<NearestSegment>> nearest_segment(const SegmentSet& segments, const SlavePoints& slaves,
                                                           double search_distance) {
  check_arguments(segments, slaves, search_distance);
  // The boxes are widened past r by far more than the round-off of a projected distance (a
  // few ulps of the coordinates), so that no segment the distance test below accepts is
  // filtered out by the boxes first: the answer is then the one of a search over all segments.
  double magnitude = 0.0;
  inflated_boxes(segments, 0.0, &magnitude);
  const double widened = search_distance * (1.0 + 1e-9) + 1e-12 * magnitude;
  CandidateList candidates;
  search(segments, slaves, widened, candidates);

  std::vector<std::optional<NearestSegment>> out(slaves.n);
  const auto n = static_cast<std::int64_t>(slaves.n);
#pragma omp parallel for schedule(dynamic, 64)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (candidates.count(i) == 0) continue;  // an inactive slave's coordinates are never read
    const Vec3 p{slaves.x[i], slaves.y[i], slaves.z[i]};
    for (auto k = candidates.offset[i]; k < candidates.offset[i + 1]; ++k) {
      const std::int32_t seg = candidates.index[static_cast<std::size_t>(k)];
      const SegmentProjection proj = project_to_segment(p, segments.segment(static_cast<std::size_t>(seg)));
      // Ascending candidates and a strict comparison: ties go to the lowest index.
      if (proj.distance <= search_distance && (!out[i] || proj.distance < out[i]->projection.distance))
        out[i] = NearestSegment{seg, proj};
    }
  }
  return out;
}

}  // namespace crater::contact
