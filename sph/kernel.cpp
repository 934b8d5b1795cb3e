// The kernel is inline in kernel.hpp for speed; what can be proved about it at compile time
// is proved here, so that an edit to one of its pieces that breaks a join fails the build
// rather than a simulation. The unit tests check what needs a loop (normalisation, lattice
// sums, the derivative against finite differences).
#include "sph/kernel.hpp"

#include <numbers>

namespace crater::sph {
namespace {

constexpr double abs(double v) { return v < 0.0 ? -v : v; }
constexpr bool close(double a, double b, double tol) { return abs(a - b) <= tol; }

// W and dW/dr are continuous where the pieces join (q = 1) and where the support ends (q = 2);
// 1e-12 below a join the polynomials differ from their value at it by O(1e-12).
static_assert(close(kernel(1.0 - 1e-12, 1.0), kernel(1.0, 1.0), 1e-11));
static_assert(close(kernel(2.0 - 1e-12, 1.0), 0.0, 1e-11) && kernel(2.0, 1.0) == 0.0);
static_assert(close(kernel_derivative(1.0 - 1e-12, 1.0), kernel_derivative(1.0, 1.0), 1e-11));
static_assert(close(kernel_derivative(2.0 - 1e-12, 1.0), 0.0, 1e-11) && kernel_derivative(2.0, 1.0) == 0.0);
static_assert(kernel(0.0, 1.0) == std::numbers::inv_pi && kernel_derivative(0.0, 1.0) == 0.0);

// The gradient factor is dW/dr / r on both pieces and has the finite limit -3 / (pi h^5).
static_assert(close(kernel_gradient_factor(0.0, 2.0), -3.0 * std::numbers::inv_pi / 32.0, 1e-15));
static_assert(close(kernel_gradient_factor(0.3, 0.5) * 0.3, kernel_derivative(0.3, 0.5), 1e-12));
static_assert(close(kernel_gradient_factor(0.7, 0.5) * 0.7, kernel_derivative(0.7, 0.5), 1e-12));

}  // namespace
}  // namespace crater::sph
