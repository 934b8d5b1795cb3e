#pragma once
// Pointwise kinematics of the one-point hexahedron (Flanagan & Belytschko 1981): the uniform
// gradient b_a = (1/V) dV/dx_a, which makes the volume rate exactly V tr(D) on any shape, and
// the hourglass shape vectors gamma, orthogonal to every linear velocity field.
namespace crater::fem {

struct HexKinematics {
  double volume;
  double b[3][8];      // uniform gradient, b[i][a] = (1/V) dV/dx_ai
  double gamma[4][8];  // hourglass shape vectors
  double max_face_area;
};

// x[i][a]: coordinate i of node a (LS-DYNA order). The hourglass vectors cost a third of the
// work and only the projected forms (IHQ 2-5) use them: `gamma` false leaves them unset.
void hex_kinematics(const double x[3][8], HexKinematics& k, bool gamma = true);

// LS-DYNA's characteristic length of a one-point solid: volume over the largest face area.
inline double one_point_length(double volume, double max_face_area) {
  return max_face_area > 0 ? volume / max_face_area : 0.0;
}
inline double one_point_length(const HexKinematics& k) { return one_point_length(k.volume, k.max_face_area); }

// The four hourglass base vectors (Gamma), +-1 per node.
extern const double kHourglassBase[4][8];

}  // namespace crater::fem
