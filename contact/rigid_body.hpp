#pragma once
// Six-degree-of-freedom rigid body for *MAT_RIGID parts: mass properties integrated from the
// part's hexahedra, and a translation/rotation update that slots into the central-difference
// loop (forces at t(n), velocities at half steps, positions and orientation at whole steps).
//
// The rotation keeps the world angular momentum L at half steps (it is what a torque kicks)
// and the orientation as a unit quaternion from the principal body axes to the world at whole
// steps. Between kicks the body is a free rotor, advanced by the implicit midpoint rule on the
// body-frame Euler equations with the Cayley transform rebuilding the orientation (Austin,
// Krishnaprasad & Wang 1993; the Lie-Poisson form of Simo & Wong 1991). Why this scheme:
//  - the free-rotor step maps the body momentum pi(n) to pi(n+1) = cay(h Omega)^T pi(n) and
//    the orientation R(n) to R(n) cay(h Omega), so R pi = L is unchanged to round-off for any
//    step size;
//  - implicit midpoint conserves every quadratic invariant of the Euler equations, so the
//    kinetic energy pi . I^-1 pi / 2 (and |pi|) are also kept to round-off once the midpoint
//    equation is solved to round-off, which a few fixed-point iterations do at explicit step
//    sizes; a splitting such as NO_SQUISH would keep L exactly but the energy only to O(dt^2);
//  - it is second order, symmetric, and the orientation never leaves SO(3) (no Euler angles,
//    no gimbal lock).
// With a constant torque the update is the rotational leapfrog: L(n+1/2) = L(n-1/2) + T dt.
#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <span>

#include "fem/hex_geometry.hpp"

namespace crater::contact {

struct RigidProperties {
  double mass = 0;
  double volume = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the centre of mass, global axes
};

// Mass, centre of mass and inertia tensor of hexahedra (LS-DYNA node order), each of its own
// density, exact for trilinear elements of any shape. Throws std::invalid_argument when the
// sizes differ, or an element has a non-positive volume or a negative density.
RigidProperties rigid_properties_of_hexes(std::span<const fem::HexNodes> elements, std::span<const double> density);

// Principal moments (ascending) and axes (columns, a right-handed rotation: det = +1).
struct PrincipalFrame {
  Eigen::Vector3d moments = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
};
PrincipalFrame principal_frame(const Eigen::Matrix3d& inertia);

struct RigidBodyState {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();            // centre of mass, t(n)
  Eigen::Vector3d v = Eigen::Vector3d::Zero();            // centre velocity, t(n-1/2)
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // principal body axes -> world, t(n)
  Eigen::Vector3d L = Eigen::Vector3d::Zero();            // angular momentum about the centre, world, t(n-1/2)
  // World angular velocity of the last step (the midpoint value that turned q(n-1) into q(n));
  // the initial angular velocity before the first step. It is what the nodes move with.
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();
};

struct RigidBody {
  double mass = 0;
  Eigen::Vector3d inertia = Eigen::Vector3d::Ones();  // principal moments, body axes
  RigidBodyState state;
};

// A body centred at `props.centre` with its principal axes as body axes, moving with centre
// velocity v0 and world angular velocity omega0.
RigidBody make_rigid_body(const RigidProperties& props, const Eigen::Vector3d& v0, const Eigen::Vector3d& omega0);
// A body given directly by its principal moments and orientation (q: body -> world).
RigidBody make_rigid_body(double mass, const Eigen::Vector3d& principal_moments, const Eigen::Quaterniond& q,
                          const Eigen::Vector3d& x0, const Eigen::Vector3d& v0, const Eigen::Vector3d& omega0);

// One central-difference step with force F and torque T about the centre (world axes) at t(n):
// v and L kick over dt_kick (= (dt(n-1/2) + dt(n+1/2))/2, half the step on the first cycle,
// as LS-DYNA starts), x and q drift over dt_drift (= dt(n+1/2)). Returns the fixed-point
// iterations the free-rotor step took (summed over its sub-steps).
int advance(RigidBody& body, const Eigen::Vector3d& force, const Eigen::Vector3d& torque, double dt_kick,
            double dt_drift);

// The free-rotor step alone: orientation q (body -> world) and world momentum L over h. Gives
// the rotation increment in body axes (q(n+1) = q * dq) and the step's world angular velocity.
struct RotorStep {
  Eigen::Quaterniond dq = Eigen::Quaterniond::Identity();
  Eigen::Vector3d omega_world = Eigen::Vector3d::Zero();
  int iterations = 0;
};
RotorStep free_rotor_step(const Eigen::Vector3d& principal_moments, const Eigen::Quaterniond& q,
                          const Eigen::Vector3d& L, double h);

// Angular velocity in body axes, I^-1 R(q)^T L, at the current orientation.
Eigen::Vector3d body_angular_velocity(const RigidBody& body);
double translational_energy(const RigidBody& body);
double rotational_energy(const RigidBody& body);  // pi . I^-1 pi / 2 with pi = R(q)^T L

// A point fixed in the body: its body-axes offset from the centre (taken in the current
// configuration, normally once at set-up), and its world position and velocity now. The
// velocity is v + omega x r with the step's v and omega (half-step values) and r at t(n).
Eigen::Vector3d body_offset(const RigidBody& body, const Eigen::Vector3d& x_world);
struct PointMotion {
  Eigen::Vector3d x;
  Eigen::Vector3d v;
};
PointMotion point_motion(const RigidBody& body, const Eigen::Vector3d& offset);

}  // namespace crater::contact
