#include "fem/hex8_packet.hpp"

#include "fem/hex8_lanes.hpp"

namespace crater::fem {

// Each kernel also in an AVX2 version, chosen at load time on a CPU that has it: a packet is
// one register of four doubles there, two SSE2 registers elsewhere. Without FMA (which AVX2
// does not imply) every lane does the same IEEE operations either way: the same bits on any
// x86-64, so a run and its restart may land on different machines.
#define CRATER_PACKET_KERNEL [[gnu::target_clones("avx2", "default")]]

CRATER_PACKET_KERNEL void packet_kinematics(HexPacket& q, bool gamma) {
  if (gamma)
    lanes::kinematics<kLanes, true>(&q.x[0][0][0], kHourglassBase, &q.b[0][0][0], &q.shape[0][0][0], q.volume,
                                    q.max_face_area);
  else
    lanes::kinematics<kLanes, false>(&q.x[0][0][0], kHourglassBase, &q.b[0][0][0], nullptr, q.volume,
                                     q.max_face_area);
  lanes::velocity_gradient<kLanes>(&q.v[0][0][0], &q.b[0][0][0], &q.l[0][0][0]);
}

CRATER_PACKET_KERNEL void packet_hourglass_velocities(HexPacket& q, bool gamma) {
  if (gamma) lanes::hourglass_velocities<kLanes, false>(&q.v[0][0][0], &q.shape[0][0][0], &q.hv[0][0][0]);
  else lanes::hourglass_velocities<kLanes, true>(&q.v[0][0][0], &kHourglassBase[0][0], &q.hv[0][0][0]);
}

CRATER_PACKET_KERNEL void packet_forces(HexPacket& q, bool gamma) {
  if (gamma)
    lanes::nodal_forces<kLanes, false>(q.volume, &q.t[0][0], &q.b[0][0][0], &q.hf[0][0][0], &q.shape[0][0][0],
                                       &q.f[0][0][0]);
  else
    lanes::nodal_forces<kLanes, true>(q.volume, &q.t[0][0], &q.b[0][0][0], &q.hf[0][0][0], &kHourglassBase[0][0],
                                      &q.f[0][0][0]);
}

void use_base_vectors(HexPacket& q, int p) {
  for (int m = 0; m < 4; ++m)
    for (int a = 0; a < 8; ++a) q.shape[m][a][p] = kHourglassBase[m][a];
}

void clear_lane(HexPacket& q, int p) {
  for (int k = 0; k < 6; ++k) q.t[k][p] = 0;
  for (int m = 0; m < 4; ++m)
    for (int i = 0; i < 3; ++i) q.hf[m][i][p] = 0;
}

}  // namespace crater::fem
