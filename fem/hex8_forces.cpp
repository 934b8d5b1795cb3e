#include "fem/hex8_forces.hpp"

#include <algorithm>
#include <cmath>

#include "fem/hex8_packet.hpp"

namespace crater::fem {

double hourglass_viscous_coefficient(double qm, double rho, double c, double volume_two_thirds) {
  return qm * rho * c * volume_two_thirds / 4;
}

double hourglass_stiffness(double qm, double plane_wave_modulus, double volume, double bb) {
  return qm * plane_wave_modulus * volume * bb / 3;
}

namespace {

// Zero force, no step, no work: a lane that exerts nothing (eroded, rigid, inverted).
void idle(solver::Hexes& h, std::size_t e) {
  double* f = &h.force[24 * e];
  for (int k = 0; k < 24; ++k) f[k] = 0;
  h.dt[e] = INFINITY;
  h.de_internal[e] = 0;
  h.de_hourglass[e] = 0;
}

// Lane p of q from element e: the stress update, bulk viscosity, hourglass force, energies
// and the stable step; leaves q.t and q.hf for the packet's forces. The lane's kinematics
// and hourglass velocities are set.
void material_point(const solver::PartSetup& part, solver::Hexes& h, std::size_t e, HexPacket& q, int p, double dt,
                    double dt_avg) {
  double l[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) l[i][j] = q.l[i][j][p];
  const double volume = q.volume[p];
  materials::PointInput in;
  const double trd = materials::fill_rates(l, part.uses_rate, in);
  in.dt = dt;
  in.density = h.mass[e] / volume;
  const double length = one_point_length(volume, q.max_face_area[p]);  // the time step's length
  const double lq = std::cbrt(volume);  // V^(1/3): the viscosity length; its square scales the hourglass
  // Fracture-energy regularisation takes the cube root of the volume (MAT_159's element length).
  in.length = lq;
  // Material: rotate (Jaumann, once, here), then the model's increment.
  double* sig = &h.stress[6 * e];
  materials::jaumann_rotate(sig, in.w, dt);
  double old[6];
  for (int k = 0; k < 6; ++k) old[k] = sig[k];
  materials::PointState ps{{sig[0], sig[1], sig[2], sig[3], sig[4], sig[5]}, h.plastic_strain[e],
                           h.history.data() + h.history_offset[e]};
  materials::PointResult res;
  if (dt > 0) {
    part.material->update(in, ps, res);
    for (int k = 0; k < 6; ++k) sig[k] = ps.stress[k];
    h.plastic_strain[e] = ps.plastic_strain;
  } else {
    res.sound_speed = std::sqrt(part.material->plane_wave_modulus() / in.density);
  }
  h.failed[e] = res.failed ? 1 : 0;
  const double cs = res.sound_speed;
  // Bulk viscosity (LS-DYNA): q = rho l (Q1 l trD^2 - Q2 c trD) in compression, l = V^(1/3).
  double qv = 0;
  if (trd < 0) qv = in.density * lq * (part.q1 * lq * trd * trd - part.q2 * cs * trd);
  // The forces act with (sigma - q I); the work over the step uses the midpoint stress.
  for (int k = 0; k < 6; ++k) q.t[k][p] = sig[k];
  for (int k = 0; k < 3; ++k) q.t[k][p] -= qv;
  h.de_internal[e] = materials::midpoint_stress_power(old, sig, in.d, qv) * volume * dt;
  // The viscosity's work heats the point's own energy too (an EOS's E), per reference volume.
  if (qv != 0 && dt > 0)
    part.material->add_heat(h.history.data() + h.history_offset[e], -qv * trd * dt * volume / h.volume0[e]);
  // Hourglass control.
  double* stored_f = &h.hg_force[12 * e];
  double* stored_v = &h.hg_velocity[12 * e];
  double hg_work = 0;
  if (part.ihq >= 4) {
    double bb = 0;
    for (int i = 0; i < 3; ++i)
      for (int a = 0; a < 8; ++a) bb += q.b[i][a][p] * q.b[i][a][p];
    const double kh = hourglass_stiffness(part.qm, part.material->plane_wave_modulus(), volume, bb);
    for (int m = 0; m < 4; ++m)
      for (int i = 0; i < 3; ++i) {
        const double hv = q.hv[m][i][p], before = stored_f[3 * m + i];
        stored_f[3 * m + i] += kh * hv * dt;
        q.hf[m][i][p] = stored_f[3 * m + i];
        // The spring's energy over the step: the mean force times the displacement (exact).
        hg_work += 0.5 * (before + q.hf[m][i][p]) * hv * dt;
      }
  } else {
    // The viscous force of the last pass acted from half a step before it to half a step
    // after: its work uses the mean of the hourglass velocities either side, over dt_avg.
    const double ah = hourglass_viscous_coefficient(part.qm, in.density, cs, lq * lq);
    for (int m = 0; m < 4; ++m)
      for (int i = 0; i < 3; ++i) {
        const int k = 3 * m + i;
        const double hv = q.hv[m][i][p];
        hg_work += stored_f[k] * 0.5 * (stored_v[k] + hv) * dt_avg;
        q.hf[m][i][p] = ah * hv;
        stored_f[k] = q.hf[m][i][p];
      }
  }
  for (int m = 0; m < 4; ++m)
    for (int i = 0; i < 3; ++i) stored_v[3 * m + i] = q.hv[m][i][p];
  h.de_hourglass[e] = hg_work;
  h.internal_energy[e] += h.de_internal[e];
  h.hourglass_energy[e] += hg_work;
  // Stable time step with bulk viscosity (LS-DYNA): L / (Q + sqrt(Q^2 + c^2)),
  // Q = Q2 c + Q1 L |trD| in compression, 0 otherwise.
  const double qq = trd < 0 ? part.q2 * cs + part.q1 * length * std::fabs(trd) : 0.0;
  h.dt[e] = qq > 0 ? length / (qq + std::sqrt(qq * qq + cs * cs)) : length / cs;
  if (h.dt[e] < part.erosion_dt) h.failed[e] = 1;  // *MAT_ADD_EROSION DTMIN
  h.volume[e] = volume;
}

}  // namespace

HexPassReport hex_element_pass(const std::vector<solver::PartSetup>& parts, solver::State& s, double dt, double dt_avg) {
  auto& h = s.hexes;
  const auto& nd = s.nodes;
  HexPassReport report;
  const long n = static_cast<long>(h.n);
  const long packets = (n + kLanes - 1) / kLanes;
  long inverted = -1;
  // Packets are fixed runs of kLanes elements in internal order, whatever the thread count.
#pragma omp parallel for schedule(static) reduction(max : inverted)
  for (long k = 0; k < packets; ++k) {
    const long first = k * kLanes;
    const int count = static_cast<int>(std::min<long>(kLanes, n - first));
    std::size_t el[kLanes];
    bool live[kLanes] = {};
    bool any = false, projected = false;
    for (int p = 0; p < kLanes; ++p) {
      // A short last packet repeats its last element in the spare lanes (computed, not kept).
      el[p] = static_cast<std::size_t>(first + std::min(p, count - 1));
      if (p >= count) continue;
      const auto& part = parts[static_cast<std::size_t>(h.part[el[p]])];
      // Eroded elements and a rigid body's elements exert no force and set no step.
      live[p] = !h.eroded[el[p]] && !part.rigid;
      any = any || live[p];
      projected = projected || (live[p] && part.ihq >= 2);
    }
    if (!any) {
      for (int p = 0; p < count; ++p) idle(h, el[p]);
      continue;
    }
    // Gather.
    HexPacket q;
    for (int p = 0; p < kLanes; ++p) {
      const std::int32_t* c = &h.conn[8 * el[p]];
      for (int a = 0; a < 8; ++a) {
        const auto i = static_cast<std::size_t>(c[a]);
        q.x[0][a][p] = nd.x[i];
        q.x[1][a][p] = nd.y[i];
        q.x[2][a][p] = nd.z[i];
        q.v[0][a][p] = nd.vx[i];
        q.v[1][a][p] = nd.vy[i];
        q.v[2][a][p] = nd.vz[i];
      }
    }
    // Kinematics.
    packet_kinematics(q, projected);
    if (projected)
      for (int p = 0; p < kLanes; ++p)
        if (parts[static_cast<std::size_t>(h.part[el[p]])].ihq < 2) use_base_vectors(q, p);
    packet_hourglass_velocities(q, projected);
    // Material, point by point.
    for (int p = 0; p < count; ++p) {
      const std::size_t e = el[p];
      if (live[p] && !(q.volume[p] > 0)) {
        inverted = std::max(inverted, static_cast<long>(e));
        live[p] = false;
      }
      if (!live[p]) {
        idle(h, e);
        clear_lane(q, p);
        continue;
      }
      material_point(parts[static_cast<std::size_t>(h.part[e])], h, e, q, p, dt, dt_avg);
    }
    for (int p = count; p < kLanes; ++p) clear_lane(q, p);
    // Forces, and scatter into the element's own slots (assembly gathers them in node order).
    packet_forces(q, projected);
    for (int p = 0; p < count; ++p) {
      if (!live[p]) continue;
      double* f = &h.force[24 * el[p]];
      for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 3; ++i) f[3 * a + i] = q.f[a][i][p];
    }
  }
  report.inverted = inverted;
  return report;
}

}  // namespace crater::fem
