#pragma once
// The one-point hexahedron's arithmetic, written once for L elements side by side: arrays are
// [..][8][L], the lane innermost, and every statement is a loop over the lanes. L = 1 is one
// element (x[3][8]: hex_kinematics, the reference path); L = kLanes is a packet
// (hex8_packet.hpp), whose lane loops run in vector registers. The same expressions in the
// same order give each lane the bits of the one-element path (where no FMA contracts them).
#include <cmath>

// Forced inline: the lane loops vectorise only inside the caller that fixes L.
#define CRATER_LANE [[gnu::always_inline]] inline

namespace crater::fem::lanes {

// dV/dx of one node from six of its neighbours: the closed form of Flanagan & Belytschko's
// uniform gradient, in the arrangement LULESH uses (one call per node with the nodes permuted).
// x, y, z: [8][L]; d*: this node's [L].
template <int L, int N0, int N1, int N2, int N3, int N4, int N5>
CRATER_LANE void volume_derivative(const double* x, const double* y, const double* z, double* dx, double* dy,
                                   double* dz) {
#pragma omp simd
  for (int p = 0; p < L; ++p) {
    const double x0 = x[N0 * L + p], x1 = x[N1 * L + p], x2 = x[N2 * L + p], x3 = x[N3 * L + p],
                 x4 = x[N4 * L + p], x5 = x[N5 * L + p];
    const double y0 = y[N0 * L + p], y1 = y[N1 * L + p], y2 = y[N2 * L + p], y3 = y[N3 * L + p],
                 y4 = y[N4 * L + p], y5 = y[N5 * L + p];
    const double z0 = z[N0 * L + p], z1 = z[N1 * L + p], z2 = z[N2 * L + p], z3 = z[N3 * L + p],
                 z4 = z[N4 * L + p], z5 = z[N5 * L + p];
    dx[p] = ((y1 + y2) * (z0 + z1) - (y0 + y1) * (z1 + z2) + (y0 + y4) * (z3 + z4) - (y3 + y4) * (z0 + z4) -
             (y2 + y5) * (z3 + z5) + (y3 + y5) * (z2 + z5)) /
            12;
    dy[p] = (-(x1 + x2) * (z0 + z1) + (x0 + x1) * (z1 + z2) - (x0 + x4) * (z3 + z4) + (x3 + x4) * (z0 + z4) +
             (x2 + x5) * (z3 + z5) - (x3 + x5) * (z2 + z5)) /
            12;
    dz[p] = (-(y1 + y2) * (x0 + x1) + (y0 + y1) * (x1 + x2) - (y0 + y4) * (x3 + x4) + (y3 + y4) * (x0 + x4) +
             (y2 + y5) * (x3 + x5) - (y3 + y5) * (x2 + x5)) /
            12;
  }
}

// Four times the squared area of face (A B C D) in lane p: |d1 x d2|^2 of its diagonals
// (exact for a planar quadrilateral). x: [3][8][L].
template <int L, int A, int B, int C, int D>
CRATER_LANE double area4sq(const double* x, int p) {
  const double* y = x + 8 * L;
  const double* z = x + 16 * L;
  const double d1x = x[C * L + p] - x[A * L + p], d1y = y[C * L + p] - y[A * L + p], d1z = z[C * L + p] - z[A * L + p];
  const double d2x = x[D * L + p] - x[B * L + p], d2y = y[D * L + p] - y[B * L + p], d2z = z[D * L + p] - z[B * L + p];
  const double cx = d1y * d2z - d1z * d2y, cy = d1z * d2x - d1x * d2z, cz = d1x * d2y - d1y * d2x;
  return cx * cx + cy * cy + cz * cz;
}

// The larger of two, as fmax for numbers (a NaN area comes with a NaN volume, caught
// anyway); a comparison, which vectorises where fmax's NaN rules may not.
CRATER_LANE double larger(double a, double b) { return a > b ? a : b; }

// Volume, uniform gradient b[i][a] = (1/V) dV/dx_ai, the largest face area and, when
// `Gamma`, the hourglass vectors gamma = Gamma - (Gamma . x_i) b_i (every linear field
// removed). x, b: [3][8][L]; gamma: [4][8][L]; volume, max_face_area: [L]. base: Gamma[4][8].
template <int L, bool Gamma>
CRATER_LANE void kinematics(const double* x, const double (*base)[8], double* b, double* gamma, double* volume,
                            double* max_face_area) {
  const double* y = x + 8 * L;
  const double* z = x + 16 * L;
  double dv[3][8][L];
  // For node a, the six nodes its derivative is built from.
  volume_derivative<L, 1, 2, 3, 4, 5, 7>(x, y, z, dv[0][0], dv[1][0], dv[2][0]);
  volume_derivative<L, 2, 3, 0, 5, 6, 4>(x, y, z, dv[0][1], dv[1][1], dv[2][1]);
  volume_derivative<L, 3, 0, 1, 6, 7, 5>(x, y, z, dv[0][2], dv[1][2], dv[2][2]);
  volume_derivative<L, 0, 1, 2, 7, 4, 6>(x, y, z, dv[0][3], dv[1][3], dv[2][3]);
  volume_derivative<L, 7, 6, 5, 0, 3, 1>(x, y, z, dv[0][4], dv[1][4], dv[2][4]);
  volume_derivative<L, 4, 7, 6, 1, 0, 2>(x, y, z, dv[0][5], dv[1][5], dv[2][5]);
  volume_derivative<L, 5, 4, 7, 2, 1, 3>(x, y, z, dv[0][6], dv[1][6], dv[2][6]);
  volume_derivative<L, 6, 5, 4, 3, 2, 0>(x, y, z, dv[0][7], dv[1][7], dv[2][7]);
  // V is homogeneous of degree 3 in the coordinates, so V = (1/3) sum_a x_a . dV/dx_a.
  double v[L], inv[L];
  for (int p = 0; p < L; ++p) v[p] = 0;
  for (int a = 0; a < 8; ++a)
#pragma omp simd
    for (int p = 0; p < L; ++p) v[p] += x[a * L + p] * dv[0][a][p] + y[a * L + p] * dv[1][a][p] + z[a * L + p] * dv[2][a][p];
#pragma omp simd
  for (int p = 0; p < L; ++p) {
    v[p] /= 3;
    volume[p] = v[p];
    // 1/V, or 0 for a flat element, without a branch around the division (which would not
    // vectorise): 1/(V + 0) is 1/V exactly, and 0/(0 + 1) is 0.
    const bool flat = v[p] == 0;
    inv[p] = (flat ? 0.0 : 1.0) / (v[p] + (flat ? 1.0 : 0.0));
  }
  for (int i = 0; i < 3; ++i)
    for (int a = 0; a < 8; ++a)
#pragma omp simd
      for (int p = 0; p < L; ++p) b[(8 * i + a) * L + p] = dv[i][a][p] * inv[p];
  if constexpr (Gamma) {
    for (int h = 0; h < 4; ++h) {
      double gx[3][L];
      for (int i = 0; i < 3; ++i)
        for (int p = 0; p < L; ++p) gx[i][p] = 0;
      for (int a = 0; a < 8; ++a)
        for (int i = 0; i < 3; ++i)
#pragma omp simd
          for (int p = 0; p < L; ++p) gx[i][p] += base[h][a] * x[(8 * i + a) * L + p];
      for (int a = 0; a < 8; ++a)
#pragma omp simd
        for (int p = 0; p < L; ++p)
          gamma[(8 * h + a) * L + p] = base[h][a] - gx[0][p] * b[a * L + p] - gx[1][p] * b[(8 + a) * L + p] -
                                       gx[2][p] * b[(16 + a) * L + p];
    }
  }
#pragma omp simd
  for (int p = 0; p < L; ++p) {
    const double amax = larger(larger(larger(area4sq<L, 0, 1, 2, 3>(x, p), area4sq<L, 4, 5, 6, 7>(x, p)),
                                      larger(area4sq<L, 0, 1, 5, 4>(x, p), area4sq<L, 1, 2, 6, 5>(x, p))),
                               larger(area4sq<L, 2, 3, 7, 6>(x, p), area4sq<L, 3, 0, 4, 7>(x, p)));
    max_face_area[p] = 0.5 * std::sqrt(amax);
  }
}

// Velocity gradient l[i][j] = dv_i/dx_j = sum_a v_ia b_ja. v, b: [3][8][L]; l: [3][3][L].
template <int L>
CRATER_LANE void velocity_gradient(const double* v, const double* b, double* l) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double acc[L];
      for (int p = 0; p < L; ++p) acc[p] = 0;
      for (int a = 0; a < 8; ++a)
#pragma omp simd
        for (int p = 0; p < L; ++p) acc[p] += v[(8 * i + a) * L + p] * b[(8 * j + a) * L + p];
      for (int p = 0; p < L; ++p) l[(3 * i + j) * L + p] = acc[p];
    }
}

// The shape vector of mode m at node a in lane p: shared by every lane (the base vectors,
// [4][8]) or one per lane ([4][8][L]).
template <int L, bool Shared>
CRATER_LANE double shape_at(const double* shape, int m, int a, int p) {
  if constexpr (Shared) return shape[8 * m + a];
  else return shape[(8 * m + a) * L + p];
}

// Hourglass velocities h[m][i] = sum_a v_ia shape_ma. v: [3][8][L]; h: [4][3][L].
template <int L, bool Shared>
CRATER_LANE void hourglass_velocities(const double* v, const double* shape, double* h) {
  for (int m = 0; m < 4; ++m)
    for (int i = 0; i < 3; ++i) {
      double acc[L];
      for (int p = 0; p < L; ++p) acc[p] = 0;
      for (int a = 0; a < 8; ++a)
#pragma omp simd
        for (int p = 0; p < L; ++p) acc[p] += v[(8 * i + a) * L + p] * shape_at<L, Shared>(shape, m, a, p);
      for (int p = 0; p < L; ++p) h[(3 * m + i) * L + p] = acc[p];
    }
}

// Nodal forces f[a][i] = -V (t . b_a)_i - sum_m hf[m][i] shape_ma: the stress t (Voigt xx yy
// zz xy yz zx, bulk viscosity included) and the generalised hourglass forces.
// volume: [L]; t: [6][L]; b: [3][8][L]; hf: [4][3][L]; f: [8][3][L].
template <int L, bool Shared>
CRATER_LANE void nodal_forces(const double* volume, const double* t, const double* b, const double* hf,
                              const double* shape, double* f) {
  for (int a = 0; a < 8; ++a)
#pragma omp simd
    for (int p = 0; p < L; ++p) {
      const double txx = t[p], tyy = t[L + p], tzz = t[2 * L + p], txy = t[3 * L + p], tyz = t[4 * L + p],
                   tzx = t[5 * L + p];
      const double bx = b[a * L + p], by = b[(8 + a) * L + p], bz = b[(16 + a) * L + p];
      const double stress[3] = {-volume[p] * (txx * bx + txy * by + tzx * bz),
                                -volume[p] * (txy * bx + tyy * by + tyz * bz),
                                -volume[p] * (tzx * bx + tyz * by + tzz * bz)};
      for (int i = 0; i < 3; ++i) {
        double fa = 0;
        for (int m = 0; m < 4; ++m) fa += hf[(3 * m + i) * L + p] * shape_at<L, Shared>(shape, m, a, p);
        f[(3 * a + i) * L + p] = stress[i] - fa;
      }
    }
}

}  // namespace crater::fem::lanes

#undef CRATER_LANE
