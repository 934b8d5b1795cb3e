#include "contact/rigid_body.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace crater::contact {

namespace {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double kXi[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                              {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};

// 3-point Gauss-Legendre, exact for polynomials up to degree 5 in each reference coordinate.
// A trilinear map x(r,s,t) has degree 1 in each coordinate and det J degree 2, so the volume
// and first-moment integrands (det J, x det J: degree <= 3) are already exact with 2 points,
// but the second moments x_i x_j det J reach degree 4 in each coordinate: 2 points (exact to
// degree 3) miss them on a distorted element, 3 points integrate them exactly.
constexpr double kGaussPoint[3] = {-0.77459666924148337704, 0.0, 0.77459666924148337704};  // sqrt(3/5)
constexpr double kGaussWeight[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};

struct MapPoint {
  Vector3d x;
  double det_j;
};

MapPoint map_point(const fem::HexNodes& nodes, double r, double s, double t) {
  Matrix3d j = Matrix3d::Zero();  // j(k, i) = d x_i / d xi_k
  Vector3d x = Vector3d::Zero();
  for (std::size_t a = 0; a < 8; ++a) {
    const double xr = kXi[a][0], xs = kXi[a][1], xt = kXi[a][2];
    const double n = 0.125 * (1 + xr * r) * (1 + xs * s) * (1 + xt * t);
    const double dn[3] = {0.125 * xr * (1 + xs * s) * (1 + xt * t), 0.125 * xs * (1 + xr * r) * (1 + xt * t),
                          0.125 * xt * (1 + xr * r) * (1 + xs * s)};
    const Vector3d p(nodes[a][0], nodes[a][1], nodes[a][2]);
    x += n * p;
    for (int k = 0; k < 3; ++k) j.row(k) += dn[k] * p.transpose();
  }
  return {x, j.determinant()};
}

// Applies the Cayley rotation cay(w) = (I - [w]/2)^-1 (I + [w]/2), the closed form of which is
// a rotation by 2 atan(|w|/2) about w.
Vector3d cayley_apply(const Vector3d& w, const Vector3d& r) {
  const Vector3d wr = w.cross(r);
  return r + (4.0 / (4.0 + w.squaredNorm())) * (wr + 0.5 * w.cross(wr));
}

Quaterniond cayley_quaternion(const Vector3d& w) {
  Quaterniond q(1.0, 0.5 * w.x(), 0.5 * w.y(), 0.5 * w.z());
  q.normalize();
  return q;
}

// One implicit-midpoint step of pi' = pi x I^-1 pi over h, in body axes. The midpoint equation
// Omega = I^-1 (pi + cay(-h Omega) pi) / 2 is a contraction of ratio about h |pi| / (2 I_min);
// the caller keeps that below 1/4, so each iteration gains more than two bits and the loop ends
// on round-off, not on a count.
Vector3d midpoint_omega(const Vector3d& inertia, const Vector3d& pi, double h, int& iterations) {
  Vector3d omega = pi.cwiseQuotient(inertia);
  const double tol = 4 * std::numeric_limits<double>::epsilon() * omega.norm();
  for (int it = 0; it < 100; ++it) {
    ++iterations;
    const Vector3d next = (0.5 * (pi + cayley_apply(-h * omega, pi))).cwiseQuotient(inertia);
    const double change = (next - omega).norm();
    omega = next;
    if (change <= tol) break;
  }
  return omega;
}

}  // namespace

RigidProperties rigid_properties_of_hexes(std::span<const fem::HexNodes> elements, std::span<const double> density) {
  if (elements.size() != density.size())
    throw std::invalid_argument("rigid body: " + std::to_string(elements.size()) + " elements but " +
                                std::to_string(density.size()) + " densities");
  RigidProperties p;
  // Two passes, the second moments taken about the centre found by the first: moments about a
  // far origin would cancel digits when shifted back (a 1 mm fragment 1 m from the origin loses
  // six of them).
  for (std::size_t e = 0; e < elements.size(); ++e) {
    if (!(density[e] >= 0))
      throw std::invalid_argument("rigid body: element " + std::to_string(e) + " has a negative density");
    double v = 0;
    Vector3d first = Vector3d::Zero();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) {
          const MapPoint m = map_point(elements[e], kGaussPoint[i], kGaussPoint[j], kGaussPoint[k]);
          const double w = kGaussWeight[i] * kGaussWeight[j] * kGaussWeight[k] * m.det_j;
          v += w;
          first += w * m.x;
        }
    if (!(v > 0))
      throw std::invalid_argument("rigid body: element " + std::to_string(e) +
                                  " has a non-positive volume (inverted or degenerate)");
    p.volume += v;
    p.mass += density[e] * v;
    p.centre += density[e] * first;
  }
  if (!(p.mass > 0)) throw std::invalid_argument("rigid body: the elements have no mass");
  p.centre /= p.mass;

  Matrix3d second = Matrix3d::Zero();  // integral of rho r r^T, r from the centre
  for (std::size_t e = 0; e < elements.size(); ++e) {
    Matrix3d s = Matrix3d::Zero();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) {
          const MapPoint m = map_point(elements[e], kGaussPoint[i], kGaussPoint[j], kGaussPoint[k]);
          const double w = kGaussWeight[i] * kGaussWeight[j] * kGaussWeight[k] * m.det_j;
          const Vector3d r = m.x - p.centre;
          s += w * r * r.transpose();
        }
    second += density[e] * s;
  }
  p.inertia = second.trace() * Matrix3d::Identity() - second;
  return p;
}

PrincipalFrame principal_frame(const Matrix3d& inertia) {
  const Eigen::SelfAdjointEigenSolver<Matrix3d> eig(0.5 * (inertia + inertia.transpose()));
  PrincipalFrame f;
  f.moments = eig.eigenvalues();  // ascending
  f.axes = eig.eigenvectors();
  if (f.axes.determinant() < 0) f.axes.col(2) = -f.axes.col(2);
  return f;
}

RigidBody make_rigid_body(double mass, const Vector3d& principal_moments, const Quaterniond& q, const Vector3d& x0,
                          const Vector3d& v0, const Vector3d& omega0) {
  RigidBody b;
  b.mass = mass;
  b.inertia = principal_moments;
  b.state.q = q.normalized();
  b.state.x = x0;
  b.state.v = v0;
  const Matrix3d r = b.state.q.toRotationMatrix();
  b.state.L = r * principal_moments.cwiseProduct(r.transpose() * omega0);
  b.state.omega = omega0;
  return b;
}

RigidBody make_rigid_body(const RigidProperties& props, const Vector3d& v0, const Vector3d& omega0) {
  const PrincipalFrame f = principal_frame(props.inertia);
  return make_rigid_body(props.mass, f.moments, Quaterniond(f.axes), props.centre, v0, omega0);
}

RotorStep free_rotor_step(const Vector3d& principal_moments, const Quaterniond& q, const Vector3d& L, double h) {
  RotorStep out;
  const double i_min = principal_moments.minCoeff();
  const double stiffness = h * L.norm() / i_min;  // |h pi / I_min|, invariant over the step
  // Sub-steps only where the midpoint iteration would contract slowly (a rotation of tenths of
  // a radian per step, far beyond explicit step sizes); each conserves L and energy by itself.
  // The cap only keeps the conversion defined for a non-finite or absurd step.
  const int n = std::max(1, static_cast<int>(std::min(std::ceil(stiffness / 0.5), 1e6)));
  const double hs = h / n;
  Quaterniond qs = q;
  for (int s = 0; s < n; ++s) {
    const Vector3d pi = qs.conjugate() * L;
    const Vector3d omega = midpoint_omega(principal_moments, pi, hs, out.iterations);
    // The increment turns about omega itself, so omega has the same world image before and after.
    out.omega_world += (qs * omega) / n;
    qs = (qs * cayley_quaternion(hs * omega)).normalized();
  }
  out.dq = (q.conjugate() * qs).normalized();
  return out;
}

int advance(RigidBody& body, const Vector3d& force, const Vector3d& torque, double dt_kick, double dt_drift) {
  RigidBodyState& s = body.state;
  s.v += (dt_kick / body.mass) * force;
  s.L += dt_kick * torque;
  s.x += dt_drift * s.v;
  const RotorStep r = free_rotor_step(body.inertia, s.q, s.L, dt_drift);
  // Renormalising only removes the quaternion's round-off drift from unit length.
  s.q = (s.q * r.dq).normalized();
  s.omega = r.omega_world;
  return r.iterations;
}

Vector3d body_angular_velocity(const RigidBody& body) {
  return (body.state.q.conjugate() * body.state.L).cwiseQuotient(body.inertia);
}

double translational_energy(const RigidBody& body) { return 0.5 * body.mass * body.state.v.squaredNorm(); }

double rotational_energy(const RigidBody& body) {
  const Vector3d pi = body.state.q.conjugate() * body.state.L;
  return 0.5 * pi.dot(pi.cwiseQuotient(body.inertia));
}

Vector3d body_offset(const RigidBody& body, const Vector3d& x_world) {
  return body.state.q.conjugate() * (x_world - body.state.x);
}

PointMotion point_motion(const RigidBody& body, const Vector3d& offset) {
  const Vector3d r = body.state.q * offset;
  return {body.state.x + r, body.state.v + body.state.omega.cross(r)};
}

}  // namespace crater::contact
