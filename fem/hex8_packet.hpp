#pragma once
// A packet of kLanes hexahedra side by side: gathered nodes, kinematics and forces with the
// lane as the innermost index, so that one loop over the lanes runs each expression of
// hex8_lanes.hpp in vector registers (OpenRadioss's element groups; LULESH's loops). The
// element pass gathers a packet, runs the kinematics here, the material point by point, and
// the forces here again. Lanes are independent: a packet's results are those of its elements
// one by one (hex_kinematics, the reference path), bit for bit where no FMA contracts them.
#include "fem/hex8_kinematics.hpp"

namespace crater::fem {

constexpr int kLanes = 4;  // two SSE2 or one AVX2 register of doubles

struct HexPacket {
  // Gathered: coordinates x^{n+1} and velocities v^{n+1/2}, [direction][node][lane].
  double x[3][8][kLanes], v[3][8][kLanes];
  // Kinematics: uniform gradient, hourglass shape vectors (gamma, or the base vectors in a
  // lane whose form projects on them), volume, largest face area.
  double b[3][8][kLanes], shape[4][8][kLanes];
  double volume[kLanes], max_face_area[kLanes];
  double l[3][3][kLanes];   // velocity gradient dv_i/dx_j
  double hv[4][3][kLanes];  // hourglass velocities per mode and direction
  // Set point by point: the stress the forces use (Voigt, bulk viscosity included) and the
  // generalised hourglass forces.
  double t[6][kLanes], hf[4][3][kLanes];
  double f[8][3][kLanes];  // nodal forces [node][direction]
};

// Volume, gradient, face area and velocity gradient of every lane; with `gamma`, also
// Flanagan-Belytschko's gamma in `shape` (the projected forms, IHQ 2-5).
void packet_kinematics(HexPacket& q, bool gamma);

// Hourglass velocities: on `shape` (after packet_kinematics with gamma, and the base vectors
// copied into the lanes that project on those) or, without `gamma`, on the base vectors.
void packet_hourglass_velocities(HexPacket& q, bool gamma);

// Nodal forces from t and hf, on the same shape vectors as the hourglass velocities.
void packet_forces(HexPacket& q, bool gamma);

// Puts the base vectors into lane p of `shape` (a lane of a projected packet whose form is IHQ 1).
void use_base_vectors(HexPacket& q, int p);

// Zero stress and hourglass forces in lane p: a lane whose forces are computed and not kept.
void clear_lane(HexPacket& q, int p);

}  // namespace crater::fem
