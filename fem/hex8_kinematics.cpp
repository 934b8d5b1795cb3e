#include "fem/hex8_kinematics.hpp"

#include "fem/hex8_lanes.hpp"

namespace crater::fem {

const double kHourglassBase[4][8] = {{1, 1, -1, -1, -1, -1, 1, 1},
                                     {1, -1, -1, 1, -1, 1, 1, -1},
                                     {1, -1, 1, -1, 1, -1, 1, -1},
                                     {-1, 1, -1, 1, 1, -1, 1, -1}};

void hex_kinematics(const double x[3][8], HexKinematics& k, bool gamma) {
  if (gamma)
    lanes::kinematics<1, true>(&x[0][0], kHourglassBase, &k.b[0][0], &k.gamma[0][0], &k.volume, &k.max_face_area);
  else
    lanes::kinematics<1, false>(&x[0][0], kHourglassBase, &k.b[0][0], nullptr, &k.volume, &k.max_face_area);
}

}  // namespace crater::fem
