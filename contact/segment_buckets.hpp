#pragma once
// The contact search of nodes-to-surface contact: which master segments each slave point
// (an SPH particle, a hex node) may touch. A bucket (cell) grid over the slaves holds each
// segment in the cells its inflated bounding box overlaps; a slave looks in its own cell only.
// Queries are independent and write their own rows, so the lists are the same whatever the
// thread count.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "contact/segment_projection.hpp"

namespace crater::contact {

// Master segments over shared nodes: segment s is nodes[4s .. 4s+3] (0-based indices into
// x, y, z), in LS-DYNA's order; n3 == n4 makes a triangle.
struct SegmentSet {
  const double* x = nullptr;
  const double* y = nullptr;
  const double* z = nullptr;
  std::size_t n_nodes = 0;
  const std::int32_t* nodes = nullptr;
  std::size_t n_segments = 0;

  SegmentNodes segment(std::size_t s) const;
};

// active (may be null): slaves with active[i] == 0 get an empty row (eroded particles, say)
// and their coordinates are never read.
struct SlavePoints {
  const double* x = nullptr;
  const double* y = nullptr;
  const double* z = nullptr;
  const std::uint8_t* active = nullptr;
  std::size_t n = 0;
};

// Compressed rows: the candidates of slave i are index[offset[i] .. offset[i+1]), ascending.
struct CandidateList {
  std::vector<std::int64_t> offset;
  std::vector<std::int32_t> index;
  std::size_t count(std::size_t i) const { return static_cast<std::size_t>(offset[i + 1] - offset[i]); }
};

// Segment s is a candidate of slave p when lo_d - r <= p_d <= hi_d + r on every axis, lo and
// hi the bounds of its four nodes and r the search distance: every point within r of the
// segment passes (the bilinear surface lies in its nodes' box). Throws std::invalid_argument
// for r < 0 or non-finite, null arrays, or more than 2^31 - 1 segments; std::runtime_error
// naming the segment or slave for a node index out of range or a non-finite coordinate.
void find_candidates(const SegmentSet& segments, const SlavePoints& slaves, double search_distance, CandidateList& out);

// The O(N M) reference the buckets are tested against: the same test on every pair.
void brute_force_candidates(const SegmentSet& segments, const SlavePoints& slaves, double search_distance,
                            CandidateList& out);

struct NearestSegment {
  std::int32_t segment = -1;
  SegmentProjection projection;
};

// Per slave, the segment at the smallest distance (project_to_segment), ties to the lowest
// index, if that distance is <= search_distance; std::nullopt otherwise or for an inactive
// slave. Throws as find_candidates.
std::vector<std::optional<NearestSegment>> nearest_segment(const SegmentSet& segments, const SlavePoints& slaves,
                                                           double search_distance);

}  // namespace crater::contact
