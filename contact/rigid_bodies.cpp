#include "contact/rigid_bodies.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace crater::contact {

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

namespace {

Vector3d node_x(const solver::Nodes& nd, std::size_t i) { return {nd.x[i], nd.y[i], nd.z[i]}; }
Vector3d node_v(const solver::Nodes& nd, std::size_t i) { return {nd.vx[i], nd.vy[i], nd.vz[i]}; }

// The world inertia tensor of a body now: R diag(I) R^T.
Matrix3d world_inertia(const RigidBody& b) {
  const Matrix3d r = b.state.q.toRotationMatrix();
  return r * b.inertia.asDiagonal() * r.transpose();
}

}  // namespace

RigidBodies::RigidBodies(const model::Model& m, const solver::Setup& setup, solver::State& s) {
  auto& nd = s.nodes;
  body_of_part_.assign(m.parts.size(), -1);
  nd.owner.resize(nd.n, solver::Nodes::kFree);
  std::vector<std::vector<fem::HexNodes>> elements(m.parts.size());
  std::vector<std::vector<double>> density(m.parts.size());
  std::vector<std::vector<std::int32_t>> nodes(m.parts.size());
  for (std::size_t p = 0; p < m.parts.size(); ++p) {
    if (!setup.parts[p].material->rigid()) continue;
    const auto& part = m.parts[p];
    if (part.is_sph())
      throw std::runtime_error("part " + std::to_string(part.id) +
                               ": *MAT_RIGID on SPH particles is not built (rigid parts are hexahedra)");
    body_of_part_[p] = static_cast<int>(bodies_.size());
    Body b;
    b.part = p;
    b.part_id = part.id;
    const auto& mat = m.materials[static_cast<std::size_t>(part.material)];
    if (mat.param.count("CMO") && mat.param.at("CMO") == 1) {
      b.fixed_translation = model::direction_bits(static_cast<unsigned>(mat.param.at("CON1")));
      b.fixed_rotation = model::direction_bits(static_cast<unsigned>(mat.param.at("CON2")));
    }
    bodies_.push_back(std::move(b));
  }
  if (bodies_.empty()) return;
  const auto& h = s.hexes;
  for (std::size_t e = 0; e < h.n; ++e) {
    const auto p = static_cast<std::size_t>(h.part[e]);
    if (body_of_part_[p] < 0) continue;
    fem::HexNodes x;
    for (std::size_t a = 0; a < 8; ++a) {
      const auto i = static_cast<std::size_t>(h.conn[8 * e + a]);
      x[a] = {nd.x[i], nd.y[i], nd.z[i]};
      nodes[p].push_back(h.conn[8 * e + a]);
    }
    elements[p].push_back(x);
    density[p].push_back(setup.parts[p].material->reference_density());
  }
  std::vector<int> owner_body(nd.n, -1);
  for (auto& b : bodies_) {
    const auto& part = m.parts[b.part];
    auto& ns = nodes[b.part];
    std::sort(ns.begin(), ns.end());
    ns.erase(std::unique(ns.begin(), ns.end()), ns.end());
    if (ns.empty()) throw std::runtime_error("rigid part " + std::to_string(part.id) + " has no elements");
    const int me = static_cast<int>(&b - bodies_.data());
    for (auto i : ns) {
      const auto ui = static_cast<std::size_t>(i);
      const long long nid = m.nodes.id[static_cast<std::size_t>(setup.order.model_of_node[ui])];
      if (owner_body[ui] >= 0)
        throw std::runtime_error("node " + std::to_string(nid) + " belongs to rigid parts " +
                                 std::to_string(bodies_[static_cast<std::size_t>(owner_body[ui])].part_id) + " and " +
                                 std::to_string(part.id) + ": rigid parts that share nodes are not built (merge them)");
      if (nd.fixed[ui])
        throw std::runtime_error("node " + std::to_string(nid) + " of rigid part " + std::to_string(part.id) +
                                 " has a *BOUNDARY_SPC or *NODE constraint: constrain the body with *MAT_RIGID "
                                 "CMO/CON1/CON2 or *BOUNDARY_PRESCRIBED_MOTION_RIGID instead (a projectile from crater mesh projectile: --spc no)");
      owner_body[ui] = me;
    }
    b.nodes = ns;
    RigidProperties props = rigid_properties_of_hexes(elements[b.part], density[b.part]);
    if (part.inertia) {
      const auto& pi = *part.inertia;
      props.mass = pi.mass;
      props.centre = {pi.centre[0], pi.centre[1], pi.centre[2]};
      if (pi.nodeid > 0) {
        auto it = m.nodes.index.find(pi.nodeid);
        if (it == m.nodes.index.end())
          throw std::runtime_error("*PART_INERTIA of part " + std::to_string(part.id) + ": NODEID " +
                                   std::to_string(pi.nodeid) + " is not a node");
        const auto mi = static_cast<std::size_t>(it->second);
        props.centre = {m.nodes.x[mi], m.nodes.y[mi], m.nodes.z[mi]};
      }
      const auto& t = pi.inertia;  // IXX IXY IXZ IYY IYZ IZZ
      props.inertia << t[0], t[1], t[2], t[1], t[3], t[4], t[2], t[4], t[5];
    }
    // The initial motion, fitted to the nodes' initial velocities.
    double mass = 0;
    Vector3d mom = Vector3d::Zero(), centre = Vector3d::Zero();
    for (auto i : ns) {
      const auto ui = static_cast<std::size_t>(i);
      mass += nd.mass[ui];
      mom += nd.mass[ui] * node_v(nd, ui);
      centre += nd.mass[ui] * node_x(nd, ui);
    }
    centre /= mass;
    const Vector3d v0 = mom / mass;
    Matrix3d j = Matrix3d::Zero();
    Vector3d l = Vector3d::Zero();
    bool moving = v0.squaredNorm() > 0;
    for (auto i : ns) {
      const auto ui = static_cast<std::size_t>(i);
      const Vector3d r = node_x(nd, ui) - centre, dv = node_v(nd, ui) - v0;
      moving = moving || dv.squaredNorm() > 0;
      j += nd.mass[ui] * (r.squaredNorm() * Matrix3d::Identity() - r * r.transpose());
      l += nd.mass[ui] * r.cross(dv);
    }
    // A body whose nodes all lie on a line has a singular J: the solve gives the least-norm
    // spin, the one a line can carry.
    Vector3d w0 = moving ? Vector3d(j.completeOrthogonalDecomposition().solve(l)) : Vector3d::Zero();
    Vector3d vb = v0 + w0.cross(props.centre - centre);  // the centre of mass's own velocity
    if (!moving && part.inertia) {
      vb = {part.inertia->v0[0], part.inertia->v0[1], part.inertia->v0[2]};
      w0 = {part.inertia->omega0[0], part.inertia->omega0[1], part.inertia->omega0[2]};
    }
    if (!(props.mass > 0)) throw std::runtime_error("rigid part " + std::to_string(part.id) + " has no mass");
    b.body = make_rigid_body(props, vb, w0);
    if ((b.body.inertia.array() <= 0).any())
      throw std::runtime_error("rigid part " + std::to_string(part.id) +
                               ": its inertia tensor is not positive definite (check *PART_INERTIA)");
    b.x0 = b.body.state.x;
    b.q0 = b.body.state.q;
    b.v_prev = b.body.state.v;
    b.L_prev = b.body.state.L;
    for (auto i : ns) {
      const auto ui = static_cast<std::size_t>(i);
      b.offset.push_back(body_offset(b.body, node_x(nd, ui)));
      nd.owner[ui] = solver::Nodes::kRigid;
      // The nodes start with the body's motion (a deck's non-rigid velocity field is fitted).
      const auto pm = point_motion(b.body, b.offset.back());
      nd.vx[ui] = pm.v.x(), nd.vy[ui] = pm.v.y(), nd.vz[ui] = pm.v.z();
    }
  }
  for (const auto& pr : m.prescribed_rigid) {
    const int bi = body_of_part_[static_cast<std::size_t>(pr.part)];
    if (bi < 0)
      throw std::runtime_error("*BOUNDARY_PRESCRIBED_MOTION_RIGID: part " + std::to_string(pr.pid) +
                               " is not a *MAT_RIGID part");
    Constraint c;
    c.dof = pr.dof;
    c.vad = pr.vad;
    c.curve = &m.curves[static_cast<std::size_t>(pr.curve)];
    c.sf = pr.sf;
    c.birth = pr.birth;
    c.death = pr.death;
    bodies_[static_cast<std::size_t>(bi)].prescribed.push_back(c);
  }
}

double RigidBodies::advance(solver::State& s, double dt_kick, double dt_drift) {
  auto& nd = s.nodes;
  double work = 0;
  const double t_half = s.time + 0.5 * dt_drift, t_next = s.time + dt_drift;
  for (auto& b : bodies_) {
    RigidBodyState& st = b.body.state;
    // Force and torque about the centre at t(n), summed in node order.
    Vector3d f = Vector3d::Zero(), torque = Vector3d::Zero();
    for (auto i : b.nodes) {
      const auto ui = static_cast<std::size_t>(i);
      const Vector3d fi(nd.fx[ui], nd.fy[ui], nd.fz[ui]);
      f += fi;
      torque += (node_x(nd, ui) - st.x).cross(fi);
    }
    b.v_prev = st.v;
    b.L_prev = st.L;
    b.stepped = true;
    // Kick, then the constraints on the half-step motion.
    Vector3d v = st.v + (dt_kick / b.body.mass) * f;
    Vector3d L = st.L + dt_kick * torque;
    const Vector3d v_free = v, L_free = L;
    unsigned held_rot = b.fixed_rotation;
    Vector3d omega_target = Vector3d::Zero();
    for (int d = 0; d < 3; ++d)
      if (b.fixed_translation & (1u << d)) v[d] = 0;
    for (const auto& c : b.prescribed) {
      if (t_half < c.birth || t_half > c.death) continue;
      const bool rot = c.dof >= 5;
      const int d = rot ? c.dof - 5 : c.dof - 1;
      double target;
      if (c.vad == 0) target = c.sf * c.curve->value(t_half);
      else if (c.vad == 1) {
        const double before = rot ? (world_inertia(b.body).inverse() * b.L_prev)[d] : b.v_prev[d];
        target = before + c.sf * c.curve->value(s.time) * dt_kick;
      } else {
        // Displacement: of the centre for translations; for rotations, the angle turned about
        // the global axis (small-angle reading of the rotation vector from the start).
        double now;
        if (rot) {
          const Eigen::AngleAxisd aa(st.q * b.q0.conjugate());
          now = (aa.angle() * aa.axis())[d];
        } else {
          now = st.x[d] - b.x0[d];
        }
        target = (c.sf * c.curve->value(t_next) - now) / dt_drift;
      }
      if (rot) {
        held_rot |= 1u << d;
        omega_target[d] = target;
      } else {
        v[d] = target;
      }
    }
    // Rotational constraints: the world angular velocity's held components take their values;
    // the free ones follow from L with the constraint torque acting on the held axes only.
    Vector3d omega = Vector3d::Zero();
    const Matrix3d iw = world_inertia(b.body);
    if (held_rot) {
      // Unknowns: the free components of omega and the constraint torque impulses on the held
      // axes; I omega = L + sum_held lambda_d e_d.
      Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Zero();
      Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero();
      // Rows 0-2: I omega - lambda = L; rows 3-5: omega_d = target (held) or lambda_d = 0 (free).
      a.block<3, 3>(0, 0) = iw;
      a.block<3, 3>(0, 3) = -Matrix3d::Identity();
      rhs.head<3>() = L;
      for (int d = 0; d < 3; ++d) {
        if (held_rot & (1u << d)) {
          a(3 + d, d) = 1;
          rhs[3 + d] = omega_target[d];
        } else {
          a(3 + d, 3 + d) = 1;
        }
      }
      const Eigen::Matrix<double, 6, 1> sol = a.partialPivLu().solve(rhs);
      omega = sol.head<3>();
      L = iw * omega;
    }
    // The constraints' work over the last full step: their forces (impulse / dt_kick) at t(n-1)
    // and t(n), trapezoidal, with the mid-step motion v(n-1/2): the same rule as the nodal
    // reactions and the contact forces, so that a body driven into contact books the
    // interface's work in the same step as the interface does (and the kinetic energy at t(n),
    // averaged from the half steps, agrees with both).
    const Vector3d reaction = dt_kick > 0 ? Vector3d(b.body.mass * (v - v_free) / dt_kick) : Vector3d::Zero();
    const Vector3d constraint_torque = held_rot && dt_kick > 0 ? Vector3d((L - L_free) / dt_kick) : Vector3d::Zero();
    if (s.cycle > 0) {
      work += 0.5 * s.dt * (b.reaction_prev + reaction).dot(b.v_prev);
      const Vector3d w_prev = iw.inverse() * b.L_prev;
      work += 0.5 * s.dt * (b.torque_prev + constraint_torque).dot(w_prev);
    }
    b.reaction_prev = reaction;
    b.torque_prev = constraint_torque;
    st.v = v;
    b.x_next = st.x + dt_drift * v;
    if (held_rot) {
      // A constrained spin turns the body at the constrained rate (not as a free rotor).
      const Vector3d w_body = st.q.conjugate() * omega;
      const double ang = w_body.norm() * dt_drift;
      const Quaterniond dq = ang > 0 ? Quaterniond(Eigen::AngleAxisd(ang, w_body.normalized())) : Quaterniond::Identity();
      b.q_next = (st.q * dq).normalized();
      st.omega = omega;
      st.L = L;
    } else {
      const RotorStep r = free_rotor_step(b.body.inertia, st.q, L, dt_drift);
      b.q_next = (st.q * r.dq).normalized();
      st.omega = r.omega_world;
      st.L = L;
    }
    // Nodes: the chord velocity to where the body puts them at t(n+1).
    for (std::size_t k = 0; k < b.nodes.size(); ++k) {
      const auto ui = static_cast<std::size_t>(b.nodes[k]);
      const Vector3d target = b.x_next + b.q_next * b.offset[k];
      const Vector3d vn = (target - node_x(nd, ui)) / dt_drift;
      nd.ax[ui] = dt_kick > 0 ? (vn.x() - nd.vx[ui]) / dt_kick : 0;
      nd.ay[ui] = dt_kick > 0 ? (vn.y() - nd.vy[ui]) / dt_kick : 0;
      nd.az[ui] = dt_kick > 0 ? (vn.z() - nd.vz[ui]) / dt_kick : 0;
      nd.vx[ui] = vn.x(), nd.vy[ui] = vn.y(), nd.vz[ui] = vn.z();
    }
  }
  return work;
}

void RigidBodies::move() {
  for (auto& b : bodies_) {
    if (!b.stepped) continue;
    b.body.state.x = b.x_next;
    b.body.state.q = b.q_next;
  }
}

// A body's motion at t(n): the half-step motions either side averaged (at t = 0, before its
// first step, the initial motion; after advance() v and L are v(n+1/2), L(n+1/2), and the ones
// before them v(n-1/2), L(n-1/2)); its kinetic energy with the orientation at t(n).
RigidBodies::MotionAtStep RigidBodies::motion_at_step(const Body& b) {
  const auto& st = b.body.state;
  MotionAtStep m;
  m.v = b.stepped ? Vector3d(0.5 * (st.v + b.v_prev)) : st.v;
  const Vector3d L = b.stepped ? Vector3d(0.5 * (st.L + b.L_prev)) : st.L;
  const Vector3d pi = st.q.conjugate() * L;  // in body axes at t(n)
  m.kinetic = 0.5 * b.body.mass * m.v.squaredNorm() + 0.5 * pi.dot(pi.cwiseQuotient(b.body.inertia));
  return m;
}

double RigidBodies::kinetic_energy() const {
  double e = 0;
  for (const auto& b : bodies_) e += motion_at_step(b).kinetic;
  return e;
}

std::vector<RigidBodies::Report> RigidBodies::reports() const {
  std::vector<Report> out;
  for (const auto& b : bodies_) {
    const auto& st = b.body.state;
    Report r;
    r.part_id = b.part_id;
    r.mass = b.body.mass;
    r.x = st.x;
    r.dx = st.x - b.x0;
    r.v = st.v;
    r.omega = st.omega;
    r.rotation = (st.q * b.q0.conjugate()).toRotationMatrix();
    const MotionAtStep mt = motion_at_step(b);
    r.kinetic = mt.kinetic;
    r.momentum = b.body.mass * mt.v;
    out.push_back(r);
  }
  return out;
}

// Per body: x(3), v(3), q(4: w x y z), L(3), omega(3), v_prev(3), L_prev(3), x_next(3),
// q_next(4), stepped(1), reaction_prev(3), torque_prev(3).
std::vector<double> RigidBodies::restart_state() const {
  std::vector<double> out;
  for (const auto& b : bodies_) {
    const auto& st = b.body.state;
    for (int d = 0; d < 3; ++d) out.push_back(st.x[d]);
    for (int d = 0; d < 3; ++d) out.push_back(st.v[d]);
    out.push_back(st.q.w()), out.push_back(st.q.x()), out.push_back(st.q.y()), out.push_back(st.q.z());
    for (int d = 0; d < 3; ++d) out.push_back(st.L[d]);
    for (int d = 0; d < 3; ++d) out.push_back(st.omega[d]);
    for (int d = 0; d < 3; ++d) out.push_back(b.v_prev[d]);
    for (int d = 0; d < 3; ++d) out.push_back(b.L_prev[d]);
    for (int d = 0; d < 3; ++d) out.push_back(b.x_next[d]);
    out.push_back(b.q_next.w()), out.push_back(b.q_next.x()), out.push_back(b.q_next.y()), out.push_back(b.q_next.z());
    out.push_back(b.stepped ? 1 : 0);
    for (int d = 0; d < 3; ++d) out.push_back(b.reaction_prev[d]);
    for (int d = 0; d < 3; ++d) out.push_back(b.torque_prev[d]);
  }
  return out;
}

void RigidBodies::restore(const std::vector<double>& v) {
  constexpr std::size_t kPer = 36;
  if (v.size() != kPer * bodies_.size())
    throw std::runtime_error("the restart file's rigid bodies do not match the deck's *MAT_RIGID parts");
  std::size_t k = 0;
  for (auto& b : bodies_) {
    auto& st = b.body.state;
    for (int d = 0; d < 3; ++d) st.x[d] = v[k++];
    for (int d = 0; d < 3; ++d) st.v[d] = v[k++];
    st.q.w() = v[k], st.q.x() = v[k + 1], st.q.y() = v[k + 2], st.q.z() = v[k + 3];
    k += 4;
    for (int d = 0; d < 3; ++d) st.L[d] = v[k++];
    for (int d = 0; d < 3; ++d) st.omega[d] = v[k++];
    for (int d = 0; d < 3; ++d) b.v_prev[d] = v[k++];
    for (int d = 0; d < 3; ++d) b.L_prev[d] = v[k++];
    for (int d = 0; d < 3; ++d) b.x_next[d] = v[k++];
    b.q_next.w() = v[k], b.q_next.x() = v[k + 1], b.q_next.y() = v[k + 2], b.q_next.z() = v[k + 3];
    k += 4;
    b.stepped = v[k++] != 0;
    for (int d = 0; d < 3; ++d) b.reaction_prev[d] = v[k++];
    for (int d = 0; d < 3; ++d) b.torque_prev[d] = v[k++];
  }
}

}  // namespace crater::contact
