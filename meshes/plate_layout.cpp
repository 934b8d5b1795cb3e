#include "meshes/plate_layout.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "meshes/lattice.hpp"
#include "deck/number_text.hpp"

namespace crater::meshes {
namespace {

// Breaks and intervals of one axis: the plate's half-width w, the core's half-width c.
PlateAxis axis(double w, double c, bool symmetric, double h, double ratio, double& first) {
  PlateAxis a;
  a.symmetric = symmetric;
  a.breaks = symmetric ? std::vector<double>{0, c, w} : std::vector<double>{-w, -c, c, w};
  for (std::size_t i = 0; i + 1 < a.breaks.size(); ++i) {
    Interval iv{a.breaks[i], a.breaks[i + 1], false, false, 1, 1};
    iv.core = iv.lo >= -c - 1e-12 * w && iv.hi <= c + 1e-12 * w;
    if (iv.core) {
      iv.divisions = std::max(1, static_cast<int>(std::lround((iv.hi - iv.lo) / h)));
    } else {
      iv.outward_negative = iv.hi <= -c + 1e-12 * w;
      outward_grading(iv.hi - iv.lo, h, ratio, iv.divisions, iv.ratio);
      first = std::min(h, iv.hi - iv.lo);
    }
    a.intervals.push_back(iv);
  }
  return a;
}

}  // namespace

void outward_grading(double length, double h, double ratio, int& divisions, double& exact_ratio) {
  exact_ratio = 1;
  if (length <= h * (1 + 1e-9)) {
    divisions = 1;
    return;
  }
  if (ratio <= 1 + 1e-12) {
    divisions = std::max(1, static_cast<int>(std::lround(length / h)));
    return;
  }
  divisions = static_cast<int>(std::ceil(std::log(1 + length * (ratio - 1) / h) / std::log(ratio) - 1e-9));
  const auto sum = [&](double q) { return std::fabs(q - 1) < 1e-14 ? h * divisions : h * (std::pow(q, divisions) - 1) / (q - 1); };
  if (sum(1.0) >= length) {  // uniform elements of about h already reach
    divisions = std::max(1, static_cast<int>(std::lround(length / h)));
    return;
  }
  double lo = 1, hi = ratio;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (sum(mid) < length ? lo : hi) = mid;
  }
  exact_ratio = 0.5 * (lo + hi);
}

PlateLayout plate_layout(const MeshParams& p) {
  PlateLayout L;
  const std::string sym = p.text("sym");
  const auto size = p.reals3("size");
  for (double v : size)
    if (!(v > 0)) throw std::invalid_argument("--size " + p.text("size") + ": every dimension must be > 0");
  const double core = p.is_auto("core") ? (sym == "quarter" ? 108.0 : 100.0) : p.real("core");
  const double dx = p.real("dx"), h = p.real("hex"), ratio = p.real("ratio"), perturb = p.real("perturb");
  if (!(core > 0)) throw std::invalid_argument("--core " + deck::g_text(core) + ": must be > 0");
  if (core >= size[0] || core >= size[1])
    throw std::invalid_argument("--core " + deck::g_text(core) + ": the SPH core must be smaller than the plate (" + deck::g_text(size[0]) + " x " +
                                deck::g_text(size[1]) + ") to leave hexahedra around it");
  if (!(dx > 0)) throw std::invalid_argument("--dx " + deck::g_text(dx) + ": must be > 0");
  if (!(h > 0)) throw std::invalid_argument("--hex " + deck::g_text(h) + ": must be > 0");
  if (!(ratio >= 1) || ratio > 2) throw std::invalid_argument("--ratio " + deck::g_text(ratio) + ": must be in [1, 2]");
  if (!(perturb >= 0 && perturb < 0.5)) throw std::invalid_argument("--perturb " + deck::g_text(perturb) + ": must be in [0, 0.5)");
  if (!(p.real("rho") > 0)) throw std::invalid_argument("--rho: must be > 0");
  if (!(p.real("modulus") > 0)) throw std::invalid_argument("--modulus: must be > 0");
  if (!(p.real("poisson") > -1 && p.real("poisson") < 0.5)) throw std::invalid_argument("--poisson: must be in (-1, 0.5)");
  if (!(p.real("cslh") > 0)) throw std::invalid_argument("--cslh: must be > 0");
  if (p.integer("idbase") < 0) throw std::invalid_argument("--idbase: must be >= 0");

  L.full = {size[0], size[1]};
  L.thickness = size[2];
  L.core_half = {core / 2, core / 2};
  const bool sx = sym == "quarter", sy = sym != "full";
  L.hex_at_core = h;
  double first = h;
  L.x = axis(size[0] / 2, core / 2, sx, h, ratio, first);
  L.y = axis(size[1] / 2, core / 2, sy, h, ratio, first);
  L.hex_at_core = first;
  L.z_divisions = std::max(1, static_cast<int>(std::lround(L.thickness / h)));
  L.core_side = {sx ? core / 2 : core, sy ? core / 2 : core};
  L.core_lo = {sx ? 0.0 : -core / 2, sy ? 0.0 : -core / 2};
  L.model_extent = {sx ? size[0] / 2 : size[0], sy ? size[1] / 2 : size[1]};
  const double lengths[3] = {L.core_side[0], L.core_side[1], L.thickness};
  const char* what[3] = {"the core's side in the model", "the core's side in the model", "the thickness"};
  for (int k = 0; k < 3; ++k) {
    const long n = cells_in(lengths[k], dx);
    if (n < 1)
    {
      const double cells = std::max(1.0, std::round(lengths[k] / dx));
      throw std::invalid_argument("--dx " + deck::g_text(dx) + ": the particle spacing must divide " + what[k] + " (" + deck::g_text(lengths[k]) +
                                  " mm gives " + deck::g_text(lengths[k] / dx) + " cells; --dx " + deck::g_text(lengths[k] / cells, 10) + " gives " + deck::g_text(cells) + ")");
    }
    L.core_cells[static_cast<std::size_t>(k)] = n;
  }
  // The outer layer sits half a spacing (plus its random offset) from the hex faces.
  L.tie_search = 1.2 * (0.5 + perturb) * dx;
  return L;
}

}  // namespace crater::meshes
