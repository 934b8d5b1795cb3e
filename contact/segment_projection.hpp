#pragma once
// The closest point of a point to a master segment of a nodes-to-surface contact: a 4-node
// bilinear quadrilateral, possibly warped, or a triangle given LS-DYNA's way as n3 == n4.
// Penalty contact needs the gap along the normal at that point; tied contact needs the shape
// functions there, which spread a slave's mass and force to the face nodes and interpolate
// their motion back.
#include <array>
#include <cmath>
#include <cstdint>

namespace crater::contact {

using Vec3 = std::array<double, 3>;

inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 mul(double s, const Vec3& a) { return {s * a[0], s * a[1], s * a[2]}; }
inline Vec3 normalized(const Vec3& a) { return mul(1.0 / norm(a), a); }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Nodes n1..n4 in the segment's order. The outward normal follows the right-hand rule over
// n1 -> n2 -> n3 -> n4 (counter-clockwise seen from outside), as LS-DYNA orients segments. A
// segment whose n3 and n4 have the same coordinates is a triangle: the map below then
// degenerates along eta = 1, which becomes the corner n3.
using SegmentNodes = std::array<Vec3, 4>;

enum class SegmentFeature : std::uint8_t { interior, edge, corner };

struct SegmentProjection {
  // Local coordinates in [-1, 1]^2 of the closest point; node k sits at (xi_k, eta_k) =
  // (-1,-1), (1,-1), (1,1), (-1,1). On a triangle's corner n3 they are (1, 1).
  double xi = 0.0;
  double eta = 0.0;
  Vec3 point{};
  double distance = 0.0;
  // Unit outward normal of the surface at `point`; zero only for a segment with no area.
  Vec3 normal{};
  // (p - point) . normal: positive outside. It is +-distance when the closest point is
  // interior; off an edge or a corner it is the normal part of the offset only, the
  // penetration a penalty force acts on (a point beside the segment does not penetrate it).
  double gap = 0.0;
  SegmentFeature feature = SegmentFeature::interior;
  // Edge k joins nodes k and k+1 (mod 4): edge 0 is eta = -1, 1 is xi = 1, 2 is eta = 1, 3 is
  // xi = -1. Corner k is node k (0-based). -1 for the interior. A triangle has edges 0, 1, 3
  // and corners 0, 1, 2.
  int feature_index = -1;
};

// N_k(xi, eta) = (1 + xi_k xi)(1 + eta_k eta) / 4. They sum to 1; on a triangle N3 + N4 is
// the weight of the shared node.
std::array<double, 4> shape_functions(double xi, double eta);

// sum_k N_k(xi, eta) x_k.
Vec3 segment_point(const SegmentNodes& nodes, double xi, double eta);

// The unit normal dx/dxi x dx/deta at (xi, eta). On a triangle (where it vanishes at the
// apex), and where it vanishes on a quad (at a collapsed edge), the segment's mean normal
// (x3 - x1) x (x4 - x2) stands in; the zero vector for a segment with no area.
Vec3 segment_normal(const SegmentNodes& nodes, double xi, double eta);

bool is_triangle(const SegmentNodes& nodes);

// The point of the segment closest to p (ties between equally distant points go to the edge
// of lowest index, then the interior). Never throws; the nodes and p must be finite.
SegmentProjection project_to_segment(const Vec3& p, const SegmentNodes& nodes);

}  // namespace crater::contact
