#include "meshes/projectile_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

namespace crater::meshes {
namespace {

constexpr double kPi = std::numbers::pi;
double rad(double deg) { return deg * kPi / 180; }

// Moments of a body {x^2 + y^2 <= r^2, z0(x) <= z <= L}: the integrals in y and z are closed
// forms; the one in x is taken in x = r sin(theta), where the integrand is smooth, by Simpson's
// rule on each side of the FSP's ridge lines |x| = W/2 (1e-12 relative at 2000 intervals).
struct StripMoments {
  double v = 0, z1 = 0, x2 = 0, y2 = 0, z2 = 0;
};

StripMoments strip_moments(const Body& b) {
  const double r = b.radius(), l = b.length;
  const double a = b.shape == BodyShape::fsp ? std::min(b.land / 2, r) : r;
  const double t = b.shape == BodyShape::fsp ? std::tan(rad(b.bevel)) : 1.0;
  auto z0 = [&](double x) { return std::fabs(x) <= a ? 0.0 : std::min((std::fabs(x) - a) / t, l); };
  StripMoments m;
  auto add = [&](double th0, double th1) {
    constexpr int n = 2000;
    const double h = (th1 - th0) / n;
    for (int i = 0; i <= n; ++i) {
      const double th = th0 + i * h, wgt = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      const double x = r * std::sin(th), w = r * std::cos(th), dx = r * std::cos(th) * h / 3 * wgt;
      const double lo = z0(x);
      m.v += 2 * w * (l - lo) * dx;
      m.z1 += 2 * w * (l * l - lo * lo) / 2 * dx;
      m.z2 += 2 * w * (l * l * l - lo * lo * lo) / 3 * dx;
      m.x2 += x * x * 2 * w * (l - lo) * dx;
      m.y2 += 2 * w * w * w / 3 * (l - lo) * dx;
    }
  };
  const double ta = std::asin(a / r);
  if (ta < kPi / 2) {
    add(-kPi / 2, -ta);
    add(ta, kPi / 2);
  }
  if (ta > 0) add(-ta, ta);
  return m;
}

}  // namespace

double fsp_removed_volume(double r, double land, double bevel_degrees) {
  const double a = land / 2;
  if (a >= r) return 0;
  const double t = std::tan(rad(bevel_degrees)), s = std::sqrt(r * r - a * a);
  // Per bevel: integral over a <= x <= r of 2 sqrt(r^2 - x^2) (x - a) / t.
  const double side = (2.0 / 3.0 * s * s * s - a * (kPi * r * r / 2 - a * s - r * r * std::asin(a / r))) / t;
  return 2 * side;
}

std::optional<double> fsp_land_for_mass(double mass, double d, double l, double bevel_degrees, double rho) {
  const double r = d / 2, want = kPi * r * r * l - mass / rho;  // the volume the bevels must take
  if (!(want >= 0) || want > fsp_removed_volume(r, 0, bevel_degrees)) return std::nullopt;
  double lo = 0, hi = d;
  for (int i = 0; i < 200 && hi - lo > 1e-13 * d; ++i) {
    const double mid = 0.5 * (lo + hi);
    (fsp_removed_volume(r, mid, bevel_degrees) > want ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double Body::bevel_depth() const {
  if (shape != BodyShape::fsp) return 0;
  return std::max(0.0, (radius() - land / 2) / std::tan(rad(bevel)));
}

bool Body::inside(double x, double y, double z) const {
  const double r = radius();
  if (shape == BodyShape::sphere) return x * x + y * y + (z - r) * (z - r) <= r * r;
  if (x * x + y * y > r * r || z < 0 || z > length) return false;
  if (shape == BodyShape::rcc) return true;
  const double ax = std::fabs(x);
  return ax <= land / 2 || z >= (ax - land / 2) / std::tan(rad(bevel));
}

double Body::volume() const {
  const double r = radius();
  switch (shape) {
    case BodyShape::sphere: return 4.0 / 3.0 * kPi * r * r * r;
    case BodyShape::rcc: return kPi * r * r * length;
    case BodyShape::fsp: return kPi * r * r * length - fsp_removed_volume(r, land, bevel);
  }
  return 0;
}

double Body::centroid_z() const {
  switch (shape) {
    case BodyShape::sphere: return radius();
    case BodyShape::rcc: return length / 2;
    case BodyShape::fsp: {
      const auto m = strip_moments(*this);
      return m.z1 / m.v;
    }
  }
  return 0;
}

std::optional<Mat3> Body::inertia(double rho) const {
  const double r = radius();
  Mat3 out{};
  if (shape == BodyShape::sphere) {
    const double i = 0.4 * rho * volume() * r * r;
    out[0][0] = out[1][1] = out[2][2] = i;
    return out;
  }
  if (shape == BodyShape::rcc) {
    const double m = rho * volume();
    out[0][0] = out[1][1] = m * (3 * r * r + length * length) / 12;
    out[2][2] = m * r * r / 2;
    return out;
  }
  // The FSP: its moments by strip integration (x -> -x and y -> -y leave it unchanged, so the
  // products of inertia vanish). Not a closed form, but exact to the quadrature's 1e-12.
  const auto m = strip_moments(*this);
  const double zc = m.z1 / m.v, szz = m.z2 - m.v * zc * zc;
  out[0][0] = rho * (m.y2 + szz);
  out[1][1] = rho * (m.x2 + szz);
  out[2][2] = rho * (m.x2 + m.y2);
  return out;
}

double Body::lowest_after_yaw(double yaw_degrees) const {
  const double r = radius(), zc = centroid_z();
  if (shape == BodyShape::sphere) return -r;
  const double s = std::sin(rad(yaw_degrees)), c = std::cos(rad(yaw_degrees));
  // The lowest point of a convex body is a vertex of its outline in the xz plane: the rectangle
  // of the cylinder, or the FSP's hexagon (land edges, bevel bottoms, top rim).
  std::vector<std::array<double, 2>> outline = {{-r, length}, {r, length}};
  if (shape == BodyShape::rcc) {
    outline.push_back({-r, 0});
    outline.push_back({r, 0});
  } else {
    const double a = std::min(land / 2, r), d = bevel_depth();
    outline.insert(outline.end(), {{-a, 0}, {a, 0}, {-r, d}, {r, d}});
  }
  double low = 0;
  bool first = true;
  for (const auto& p : outline) {
    const double z = -p[0] * s + (p[1] - zc) * c;
    if (first || z < low) low = z, first = false;
  }
  return low;
}

std::string Body::describe() const {
  char b[160];
  switch (shape) {
    case BodyShape::sphere: std::snprintf(b, sizeof b, "sphere D %g mm", diameter); break;
    case BodyShape::rcc: std::snprintf(b, sizeof b, "RCC D %g mm L %g mm", diameter, length); break;
    case BodyShape::fsp:
      std::snprintf(b, sizeof b, "FSP D %g mm L %g mm, bevels %g deg to the axis, land W %.4f mm (bevel depth %.4f mm)", diameter,
                    length, bevel, land, bevel_depth());
      break;
  }
  return b;
}

Mat3 rotate_about_y(const Mat3& in, double yaw_degrees) {
  const double s = std::sin(rad(yaw_degrees)), c = std::cos(rad(yaw_degrees));
  const Mat3 q = {{{c, 0, s}, {0, 1, 0}, {-s, 0, c}}};
  Mat3 t{}, out{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t k = 0; k < 3; ++k) t[i][j] += q[i][k] * in[k][j];
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      for (std::size_t k = 0; k < 3; ++k) out[i][j] += t[i][k] * q[j][k];
  return out;
}

std::array<double, 3> rotate_point_about_y(const std::array<double, 3>& x, double yaw_degrees) {
  const double s = std::sin(rad(yaw_degrees)), c = std::cos(rad(yaw_degrees));
  return {c * x[0] + s * x[2], x[1], -s * x[0] + c * x[2]};
}

}  // namespace crater::meshes
