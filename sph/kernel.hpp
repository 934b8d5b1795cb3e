#pragma once
// The cubic B-spline kernel in three dimensions (Monaghan and Lattanzio 1985; LS-DYNA's
// SPHKERN 0): support 2h, normalised to 1 over space.
//   W(r, h) = 1 / (pi h^3) x { 1 - 3/2 q^2 + 3/4 q^3   0 <= q < 1
//                              1/4 (2 - q)^3           1 <= q < 2
//                              0                       q >= 2 },   q = r / h.
//
// The bodies live here, inline and constexpr, because the SPH loops call them about a hundred
// times per particle per step: a call across translation units would cost more than the few
// flops of the polynomial. kernel.cpp checks the identities below at compile time.
#include <numbers>

namespace crater::sph {

inline constexpr double kSupport = 2.0;  // the kernel vanishes beyond kSupport x h

constexpr double kernel(double r, double h) {
  const double inv_h = 1.0 / h;
  const double q = r * inv_h;
  const double sigma = std::numbers::inv_pi * inv_h * inv_h * inv_h;
  if (q < 1.0) return sigma * (1.0 + q * q * (-1.5 + 0.75 * q));
  if (q < 2.0) {
    const double t = 2.0 - q;
    return sigma * 0.25 * t * t * t;
  }
  return 0.0;
}

// dW/dr (<= 0). The gradient with respect to x_i of W(|x_i - x_j|, h) is
// kernel_derivative(r, h) (x_i - x_j) / r.
constexpr double kernel_derivative(double r, double h) {
  const double inv_h = 1.0 / h;
  const double q = r * inv_h;
  const double sigma = std::numbers::inv_pi * inv_h * inv_h * inv_h * inv_h;
  if (q < 1.0) return sigma * q * (-3.0 + 2.25 * q);
  if (q < 2.0) {
    const double t = 2.0 - q;
    return sigma * -0.75 * t * t;
  }
  return 0.0;
}

// dW/dr divided by r: the factor that multiplies (x_i - x_j) in the gradient, finite at r = 0.
// On the inner piece dW/dr = sigma/h^4 q (-3 + 9/4 q), so the q cancels and the factor is
// sigma/h^5 (-3 + 9/4 q), which tends to -3 / (pi h^5) at r = 0; the outer piece never
// reaches r = 0, so the division by q there is safe.
// The same with 1/h given: the pair loops keep 1/h per particle and save the division. Both
// pieces are computed and one is selected, without a branch: inside a neighbour loop the
// two shells come in no predictable order. T is double, or the pair loops' GCC vector of
// four doubles (sph/pair_sums.cpp), for which ?: chooses lane by lane: each lane gets the
// scalar function's bits.
template <class T>
constexpr T kernel_gradient_factor_inv(T r, T inv_h) {
  const T q = r * inv_h;
  const T inv_h2 = inv_h * inv_h;
  const T sigma = std::numbers::inv_pi * inv_h2 * inv_h2 * inv_h;
  const T t = 2.0 - q;
  const T inner = -3.0 + 2.25 * q;
  const T outer = q > 0.0 ? -0.75 * t * t / q : T{};
  const T piece = q < 1.0 ? inner : outer;
  return q < 2.0 ? sigma * piece : T{};
}

constexpr double kernel_gradient_factor(double r, double h) {
  const double inv_h = 1.0 / h;
  const double q = r * inv_h;
  const double inv_h2 = inv_h * inv_h;
  const double sigma = std::numbers::inv_pi * inv_h2 * inv_h2 * inv_h;
  if (q < 1.0) return sigma * (-3.0 + 2.25 * q);
  if (q < 2.0) {
    const double t = 2.0 - q;
    return sigma * -0.75 * t * t / q;
  }
  return 0.0;
}

}  // namespace crater::sph
