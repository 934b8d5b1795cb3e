#pragma once
// The analytic projectile bodies: a sphere, a right circular cylinder (RCC) and the chisel-nosed
// fragment-simulating projectile (FSP, MIL-DTL-46593). Each is described in its own body frame:
// the axis along z, the nose (the end that strikes first) on z = 0, the body above it. What the
// generators ask of a body: is a point inside, its exact volume, centre of mass and inertia
// (where there is a closed form), and its lowest point once tilted by a yaw about y.
#include <array>
#include <optional>
#include <string>

namespace crater::meshes {

using Mat3 = std::array<std::array<double, 3>, 3>;

enum class BodyShape { sphere, rcc, fsp };

struct Body {
  BodyShape shape = BodyShape::sphere;
  double diameter = 0;  // mm
  double length = 0;    // mm along the axis (the sphere: its diameter)
  double land = 0;      // FSP: width W of the flat across the chisel tip, mm
  double bevel = 0;     // FSP: angle of each bevel to the axis, degrees

  double radius() const { return diameter / 2; }
  // FSP: where the bevels meet the cylinder's side, measured up the axis from the land.
  double bevel_depth() const;
  bool inside(double x, double y, double z) const;
  double volume() const;
  double centroid_z() const;
  // Inertia of the body of density rho about its centre of mass, in the body frame; none where
  // there is no closed form (the FSP).
  std::optional<Mat3> inertia(double rho) const;
  // The lowest z of the body rotated by `yaw` degrees about the y axis through its centre of
  // mass, relative to that centre.
  double lowest_after_yaw(double yaw_degrees) const;
  std::string describe() const;  // "sphere D 8 mm", for titles and headers
};

// The volume the two bevels of an FSP take from its cylinder (exact: the integral over the
// cross-section of the removed height).
double fsp_removed_volume(double radius, double land, double bevel_degrees);

// The land width W that gives an FSP of diameter d and length l the mass `mass` at density rho
// (bisection; W in [0, d]); none when no width does.
std::optional<double> fsp_land_for_mass(double mass, double d, double l, double bevel_degrees, double rho);

// R I R^T for R the rotation by `yaw` degrees about y (the axis tipped from +z toward +x).
Mat3 rotate_about_y(const Mat3& inertia, double yaw_degrees);
std::array<double, 3> rotate_point_about_y(const std::array<double, 3>& x, double yaw_degrees);

}  // namespace crater::meshes
