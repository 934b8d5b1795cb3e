#pragma once
// A spatial order for particles: sorted along a Morton (Z-order) curve of their positions, so
// that particles close in space are close in memory and a neighbour loop streams through them.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace crater::sph {

// order[k] = the index of the k-th point along the curve (ties broken by index, so the order
// is a pure function of the positions).
std::vector<std::int32_t> morton_order(const double* x, const double* y, const double* z, std::size_t n);

}  // namespace crater::sph
