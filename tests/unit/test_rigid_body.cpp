// Rigid-body mass properties against closed forms (boxes, parallel-axis sums), and the
// six-degree-of-freedom update against the invariants and the analytic solutions of the Euler
// equations: conservation of L and energy, axisymmetric precession, constant-force motion.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "contact/rigid_body.hpp"

namespace crater::contact {
namespace {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

// A box [0,a]x[0,b]x[0,c] + origin meshed nx x ny x nz; `jitter` moves every node by up to
// that fraction of the cell size along the directions in which it is not on the boundary, so
// the elements are general trilinear hexahedra whose union is still exactly the box.
std::vector<fem::HexNodes> box_mesh(Vector3d size, int nx, int ny, int nz, double jitter, const Vector3d& origin,
                                    unsigned seed = 7) {
  const int n[3] = {nx, ny, nz};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto id = [&](int i, int j, int k) { return static_cast<std::size_t>((k * (ny + 1) + j) * (nx + 1) + i); };
  std::vector<Vector3d> nodes((nx + 1) * (ny + 1) * (nz + 1));
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const int ijk[3] = {i, j, k};
        Vector3d p;
        for (int d = 0; d < 3; ++d) {
          const double h = size[d] / n[d];
          const bool inside = ijk[d] > 0 && ijk[d] < n[d];
          p[d] = origin[d] + h * (ijk[d] + (inside ? jitter * u(rng) : 0.0));
        }
        nodes[id(i, j, k)] = p;
      }
  std::vector<fem::HexNodes> elements;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const std::size_t c[8] = {id(i, j, k),     id(i + 1, j, k),     id(i + 1, j + 1, k),     id(i, j + 1, k),
                                  id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
        fem::HexNodes e;
        for (std::size_t a = 0; a < 8; ++a) e[a] = {nodes[c[a]].x(), nodes[c[a]].y(), nodes[c[a]].z()};
        elements.push_back(e);
      }
  return elements;
}

Matrix3d box_inertia(double m, const Vector3d& s) {
  return (m / 12.0 *
          Vector3d(s.y() * s.y() + s.z() * s.z(), s.x() * s.x() + s.z() * s.z(), s.x() * s.x() + s.y() * s.y()))
      .asDiagonal();
}

// Inertia of a point mass m at offset d: what the parallel-axis theorem adds.
Matrix3d steiner(double m, const Vector3d& d) {
  return m * (d.squaredNorm() * Matrix3d::Identity() - d * d.transpose());
}

double rel_diff(const Matrix3d& a, const Matrix3d& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

TEST(RigidBody, BoxInertiaRegularAndDistortedMeshes) {
  const Vector3d size(2, 3, 4);
  const double rho = 7.85e-6;
  const double m = rho * 24;
  for (const double jitter : {0.0, 0.3}) {
    const auto mesh = box_mesh(size, 2, 3, 4, jitter, Vector3d::Zero());
    const std::vector<double> density(mesh.size(), rho);
    const RigidProperties p = rigid_properties_of_hexes(mesh, density);
    EXPECT_NEAR(p.volume, 24.0, 24.0 * 1e-13) << "jitter " << jitter;
    EXPECT_NEAR(p.mass / m, 1.0, 1e-13);
    EXPECT_LE((p.centre - Vector3d(1, 1.5, 2)).norm(), 1e-13);
    EXPECT_LE(rel_diff(p.inertia, box_inertia(m, size)), 1e-12) << "jitter " << jitter;
  }
}

// A mesh of one distorted element cut in two (its trilinear map restricted to two halves) must
// give the same tensor as the whole: both are exact integrals over the same region.
TEST(RigidBody, SingleDistortedHexMatchesItsHalves) {
  const fem::HexNodes whole = {{{0, 0, 0},
                                {2.2, 0.1, -0.2},
                                {1.9, 1.7, 0.3},
                                {-0.1, 1.2, 0.1},
                                {0.2, -0.1, 1.4},
                                {2.4, 0.3, 1.1},
                                {2.0, 2.1, 1.9},
                                {0.1, 1.5, 1.2}}};
  auto lerp = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::array<double, 3>{0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2])};
  };
  // Split at r = 0: the midpoints of the four r-edges (1-2, 4-3, 5-6, 8-7).
  const auto m12 = lerp(whole[0], whole[1]), m43 = lerp(whole[3], whole[2]);
  const auto m56 = lerp(whole[4], whole[5]), m87 = lerp(whole[7], whole[6]);
  const std::vector<fem::HexNodes> halves = {{whole[0], m12, m43, whole[3], whole[4], m56, m87, whole[7]},
                                             {m12, whole[1], whole[2], m43, m56, whole[5], whole[6], m87}};
  const std::vector<fem::HexNodes> one = {whole};
  const RigidProperties a = rigid_properties_of_hexes(one, std::vector<double>{3.0});
  const RigidProperties b = rigid_properties_of_hexes(halves, std::vector<double>{3.0, 3.0});
  EXPECT_NEAR(a.mass, b.mass, 1e-13 * a.mass);
  EXPECT_LE((a.centre - b.centre).norm(), 1e-13);
  EXPECT_LE(rel_diff(b.inertia, a.inertia), 1e-12);
}

TEST(RigidBody, ParallelAxisForTwoOffCentreBoxesOfDifferentDensity) {
  const Vector3d sa(2, 3, 4), sb(1, 1, 2), oa(100, -50, 30), ob(104, -47, 31);
  const double ra = 2.0, rb = 5.0;
  auto mesh = box_mesh(sa, 2, 3, 4, 0.25, oa, 11);
  const auto mb = box_mesh(sb, 2, 2, 3, 0.25, ob, 13);
  std::vector<double> density(mesh.size(), ra);
  mesh.insert(mesh.end(), mb.begin(), mb.end());
  density.resize(mesh.size(), rb);
  const RigidProperties p = rigid_properties_of_hexes(mesh, density);

  const double ma = ra * sa.prod(), mbm = rb * sb.prod();
  const Vector3d ca = oa + sa / 2, cb = ob + sb / 2;
  const Vector3d c = (ma * ca + mbm * cb) / (ma + mbm);
  const Matrix3d expected = box_inertia(ma, sa) + steiner(ma, ca - c) + box_inertia(mbm, sb) + steiner(mbm, cb - c);
  EXPECT_NEAR(p.mass, ma + mbm, 1e-13 * (ma + mbm));
  EXPECT_LE((p.centre - c).norm(), 1e-12 * c.norm());
  EXPECT_LE(rel_diff(p.inertia, expected), 1e-12);
  EXPECT_GT(std::abs(expected(0, 1)), 1.0);  // the sum has products of inertia to get right
}

TEST(RigidBody, RotatedBoxPrincipalFrame) {
  const Vector3d size(2, 3, 4);
  const Matrix3d q = Eigen::AngleAxisd(0.7, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  auto mesh = box_mesh(size, 2, 3, 4, 0.2, Vector3d(-1, -1.5, -2));
  for (auto& e : mesh)
    for (auto& n : e) {
      const Vector3d x = q * Vector3d(n[0], n[1], n[2]) + Vector3d(10, 20, 30);
      n = {x.x(), x.y(), x.z()};
    }
  const RigidProperties p = rigid_properties_of_hexes(mesh, std::vector<double>(mesh.size(), 1.0));
  const Matrix3d ib = box_inertia(24, size);
  EXPECT_LE(rel_diff(p.inertia, q * ib * q.transpose()), 1e-12);
  EXPECT_LE((p.centre - Vector3d(10, 20, 30)).norm(), 1e-12);
  const PrincipalFrame f = principal_frame(p.inertia);
  EXPECT_NEAR(f.axes.determinant(), 1.0, 1e-12);
  // Ascending moments: z (13), y (20), x (25) of the unrotated box.
  EXPECT_NEAR(f.moments[0], ib(2, 2), 1e-11);
  EXPECT_NEAR(f.moments[1], ib(1, 1), 1e-11);
  EXPECT_NEAR(f.moments[2], ib(0, 0), 1e-11);
  EXPECT_NEAR(std::abs(f.axes.col(0).dot(q.col(2))), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(f.axes.col(2).dot(q.col(0))), 1.0, 1e-12);
  // The body built from it reproduces the world tensor.
  const RigidBody b = make_rigid_body(p, Vector3d::Zero(), Vector3d(0.3, -0.2, 0.5));
  const Matrix3d r = b.state.q.toRotationMatrix();
  EXPECT_LE(rel_diff(r * b.inertia.asDiagonal() * r.transpose(), p.inertia), 1e-12);
  EXPECT_LE((b.state.L - p.inertia * Vector3d(0.3, -0.2, 0.5)).norm(), 1e-12 * b.state.L.norm());
}

TEST(RigidBody, RejectsInvertedElementsAndSizeMismatch) {
  auto mesh = box_mesh(Vector3d(1, 1, 1), 1, 1, 1, 0.0, Vector3d::Zero());
  EXPECT_THROW(rigid_properties_of_hexes(mesh, std::vector<double>{}), std::invalid_argument);
  std::swap(mesh[0][1], mesh[0][3]);
  std::swap(mesh[0][5], mesh[0][7]);
  EXPECT_THROW(rigid_properties_of_hexes(mesh, std::vector<double>{1.0}), std::invalid_argument);
}

struct Drift {
  double momentum = 0, energy = 0;
  double iterations = 0;  // fixed-point iterations per step
};

// Largest relative drift of world L and rotational energy over `steps` torque-free steps.
Drift torque_free_drift(RigidBody& b, double dt, int steps) {
  const Vector3d l0 = b.state.L;
  const double e0 = rotational_energy(b);
  Drift d;
  for (int n = 0; n < steps; ++n) {
    // L is what the kick changes and the kick is zero, so also measure it through the body
    // frame, R(q) pi with pi from the orientation: that is where the rotor step could lose it.
    d.iterations +=
        advance(b, Vector3d::Zero(), Vector3d::Zero(), n == 0 ? dt / 2 : dt, dt) / static_cast<double>(steps);
    const Vector3d pi = b.inertia.cwiseProduct(body_angular_velocity(b));
    d.momentum = std::max(d.momentum, (b.state.q * pi - l0).norm() / l0.norm());
    d.energy = std::max(d.energy, std::abs(rotational_energy(b) - e0) / e0);
  }
  return d;
}

TEST(RigidBody, TorqueFreeAsymmetricBodyConservesMomentumAndEnergy) {
  const Vector3d inertia(1, 2, 3);
  const Quaterniond q0(Eigen::AngleAxisd(1.1, Vector3d(0.3, -0.5, 0.8).normalized()));
  // Near the unstable middle axis: within t = 10 the body flips (the tennis-racket effect), so
  // the body-frame momentum sweeps far from where it started.
  const Vector3d w0_body(0.05, 1.0, 0.04);
  RigidBody b = make_rigid_body(1.0, inertia, q0, Vector3d::Zero(), Vector3d::Zero(), q0 * w0_body);
  const Drift d = torque_free_drift(b, 0.01, 1000);
  std::printf("asymmetric, dt = 0.01: |dL|/|L| = %.2e, |dE|/E = %.2e, %.1f iterations a step\n", d.momentum, d.energy,
              d.iterations);
  EXPECT_LE(d.momentum, 1e-12);
  EXPECT_LE(d.energy, 1e-12);
  EXPECT_LT(body_angular_velocity(b).y(), 0.0);  // it has flipped: the middle-axis spin reversed

  // Off-axis spin with a step of a fifth of a radian: sub-stepped, still exact.
  RigidBody c = make_rigid_body(1.0, inertia, q0, Vector3d::Zero(), Vector3d::Zero(), q0 * Vector3d(0.6, 0.5, 0.7));
  const Drift dc = torque_free_drift(c, 0.2, 1000);
  std::printf("off-axis, dt = 0.2: |dL|/|L| = %.2e, |dE|/E = %.2e, %.1f iterations a step\n", dc.momentum, dc.energy,
              dc.iterations);
  EXPECT_LE(dc.momentum, 1e-12);
  EXPECT_LE(dc.energy, 1e-12);
}

// Independent reference: RK4 on the body-frame Euler equations and q' = q (0, omega) / 2.
Quaterniond rk4_reference(const Vector3d& inertia, Quaterniond q, Vector3d w, double t, int steps) {
  const double h = t / steps;
  auto rate = [&](const Eigen::Vector4d& qv, const Vector3d& om, Eigen::Vector4d& dq, Vector3d& dw) {
    const Quaterniond qq(qv[0], qv[1], qv[2], qv[3]);
    const Quaterniond r = qq * Quaterniond(0, om.x(), om.y(), om.z());
    dq = 0.5 * Eigen::Vector4d(r.w(), r.x(), r.y(), r.z());
    dw = (inertia.cwiseProduct(om)).cross(om).cwiseQuotient(inertia);
  };
  Eigen::Vector4d qv(q.w(), q.x(), q.y(), q.z());
  for (int n = 0; n < steps; ++n) {
    Eigen::Vector4d k1q, k2q, k3q, k4q;
    Vector3d k1w, k2w, k3w, k4w;
    rate(qv, w, k1q, k1w);
    rate(qv + h / 2 * k1q, w + h / 2 * k1w, k2q, k2w);
    rate(qv + h / 2 * k2q, w + h / 2 * k2w, k3q, k3w);
    rate(qv + h * k3q, w + h * k3w, k4q, k4w);
    qv += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
    w += h / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
  }
  return Quaterniond(qv[0], qv[1], qv[2], qv[3]).normalized();
}

// Conservation alone is met by a body that never turns: the orientation must also follow the
// Euler equations, to second order in dt.
TEST(RigidBody, AsymmetricOrientationConvergesAtSecondOrder) {
  const Vector3d inertia(1, 2, 3), w0(0.4, 1.0, 0.3);
  const Quaterniond q0(Eigen::AngleAxisd(0.4, Vector3d(1, 1, 0).normalized()));
  const double t = 5.0;
  const Matrix3d ref = rk4_reference(inertia, q0, w0, t, 50000).toRotationMatrix();
  double err[3];
  for (int k = 0; k < 3; ++k) {
    const int steps = 250 << k;
    RigidBody b = make_rigid_body(1.0, inertia, q0, Vector3d::Zero(), Vector3d::Zero(), q0 * w0);
    for (int n = 0; n < steps; ++n) advance(b, Vector3d::Zero(), Vector3d::Zero(), 0.0, t / steps);
    err[k] = (b.state.q.toRotationMatrix() - ref).norm();
  }
  std::printf("orientation error at dt = %.4f, %.4f, %.4f: %.3e %.3e %.3e\n", t / 250, t / 500, t / 1000, err[0],
              err[1], err[2]);
  EXPECT_LT(err[0], 1e-2);
  EXPECT_NEAR(err[0] / err[1], 4.0, 0.3);
  EXPECT_NEAR(err[1] / err[2], 4.0, 0.3);
}

// Axisymmetric body I1 = I2 != I3: omega3 is constant and (omega1, omega2) turns about the
// symmetry axis at Omega = (I3 - I1) / I1 omega3. The scheme is implicit midpoint on that
// linear rotation, which turns by 2 atan(Omega dt / 2) per step instead of Omega dt: a phase
// lag of N (Omega dt)^3 / 12 = Omega t (Omega dt)^2 / 12 after N steps, the second-order
// error of the scheme. The test holds the phase to that bound (with 1% slack for the
// higher-order terms) and checks the error falls fourfold when dt halves.
TEST(RigidBody, AxisymmetricPrecessionFollowsEuler) {
  const double i1 = 2.0, i3 = 3.0, w3 = 1.0;
  const Vector3d inertia(i1, i1, i3), w0(0.3, 0.0, w3);
  const double rate = (i3 - i1) / i1 * w3;
  const Quaterniond q0(Eigen::AngleAxisd(0.9, Vector3d(-0.2, 1.0, 0.4).normalized()));
  const double t = 10.0;
  double lag[2];
  for (int k = 0; k < 2; ++k) {
    const int steps = 1000 << k;
    const double dt = t / steps;
    RigidBody b = make_rigid_body(1.0, inertia, q0, Vector3d::Zero(), Vector3d::Zero(), q0 * w0);
    const Vector3d l = b.state.L;
    const double cone = std::acos(b.state.L.normalized().dot(b.state.q * Vector3d::UnitZ()));
    double phase = 0;
    Vector3d w = body_angular_velocity(b);
    for (int n = 0; n < steps; ++n) {
      advance(b, Vector3d::Zero(), Vector3d::Zero(), 0.0, dt);
      const Vector3d wn = body_angular_velocity(b);
      phase += std::atan2(w.x() * wn.y() - w.y() * wn.x(), w.x() * wn.x() + w.y() * wn.y());
      w = wn;
      ASSERT_NEAR(wn.z(), w3, 1e-12);
      // The symmetry axis keeps its angle to L: it precesses on a cone.
      ASSERT_NEAR(std::acos(l.normalized().dot(b.state.q * Vector3d::UnitZ())), cone, 1e-12);
    }
    const double exact = rate * t;
    const double bound = exact * (rate * dt) * (rate * dt) / 12.0;
    lag[k] = exact - phase;
    std::printf("precession dt = %.4f: phase %.12f, analytic %.12f, lag %.3e (bound %.3e)\n", dt, phase, exact, lag[k],
                bound);
    EXPECT_GT(lag[k], 0.0);
    EXPECT_LE(lag[k], 1.01 * bound);
    EXPECT_NEAR(std::abs(w.head<2>().norm() - 0.3), 0.0, 1e-12);
  }
  EXPECT_NEAR(lag[0] / lag[1], 4.0, 0.05);
}

TEST(RigidBody, ConstantForceAndTorqueAreIntegratedExactly) {
  const Vector3d x0(1, -2, 3), v0(10, 0.5, -3), f(0.3, -1.2, 2.0), torque(0.02, 0.01, -0.03);
  const double m = 2.5;
  RigidBody b = make_rigid_body(m, Vector3d(1, 2, 3), Quaterniond::Identity(), x0, v0, Vector3d::Zero());
  // Varying steps too: the staggered velocity is the mean over each step, which is exact for a
  // constant acceleration whatever the step sequence.
  double t = 0, dt_old = 0, kicks = 0;
  for (int n = 0; n < 1000; ++n) {
    const double dt = 1e-3 * (1.0 + 0.5 * std::sin(0.1 * n));
    const double kick = n == 0 ? dt / 2 : (dt_old + dt) / 2;
    advance(b, f, torque, kick, dt);
    t += dt;
    kicks += kick;
    dt_old = dt;
    const Vector3d x = x0 + v0 * t + f * (t * t / (2 * m));
    ASSERT_LE((b.state.x - x).norm(), 1e-13 * x.norm()) << "step " << n;
  }
  EXPECT_LE((b.state.v - (v0 + f / m * (t - dt_old / 2))).norm(), 1e-13 * b.state.v.norm());
  EXPECT_LE((b.state.L - torque * kicks).norm(), 1e-15);
}

TEST(RigidBody, BodyPointMovesRigidlyWithVelocityVPlusOmegaCrossR) {
  const auto mesh = box_mesh(Vector3d(2, 3, 4), 1, 1, 1, 0.0, Vector3d(5, 6, 7));
  const RigidProperties p = rigid_properties_of_hexes(mesh, std::vector<double>{1.0});
  RigidBody b = make_rigid_body(p, Vector3d(1, -2, 0.5), Vector3d(0.4, 0.9, -0.3));
  std::vector<Vector3d> offsets;
  for (const auto& n : mesh[0]) offsets.push_back(body_offset(b, Vector3d(n[0], n[1], n[2])));
  for (std::size_t a = 0; a < 8; ++a) {
    const PointMotion pm = point_motion(b, offsets[a]);
    EXPECT_LE((pm.x - Vector3d(mesh[0][a][0], mesh[0][a][1], mesh[0][a][2])).norm(), 1e-13);
    const Vector3d expected = Vector3d(1, -2, 0.5) + Vector3d(0.4, 0.9, -0.3).cross(pm.x - p.centre);
    EXPECT_LE((pm.v - expected).norm(), 1e-14);
  }
  const double dt = 1e-3;
  for (int n = 0; n < 200; ++n) {
    std::vector<Vector3d> before;
    for (const auto& o : offsets) before.push_back(point_motion(b, o).x);
    advance(b, Vector3d(0.1, 0, 0), Vector3d(0, 0.05, 0.02), n == 0 ? dt / 2 : dt, dt);
    for (std::size_t a = 0; a < 8; ++a) {
      const PointMotion pm = point_motion(b, offsets[a]);
      const Vector3d r = pm.x - b.state.x;
      ASSERT_LE((pm.v - (b.state.v + b.state.omega.cross(r))).norm(), 1e-14);
      // The node's chord over the step agrees with that velocity to O(|omega| dt) relative.
      const double scale = b.state.omega.norm() * r.norm();
      ASSERT_LE(((pm.x - before[a]) / dt - pm.v).norm(), 2 * b.state.omega.norm() * dt * scale + 1e-9);
      // Rigid: the distance to node 1 never changes.
      ASSERT_NEAR((pm.x - point_motion(b, offsets[0]).x).norm(), (offsets[a] - offsets[0]).norm(), 1e-12);
    }
  }
}

}  // namespace
}  // namespace crater::contact
