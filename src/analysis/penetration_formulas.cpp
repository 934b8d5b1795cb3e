// Depth-of-penetration formulas for rigid projectiles into concrete (penetration_formulas.hpp).
#include "analysis/penetration_formulas.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

namespace crater::analysis {
namespace {

constexpr double kPi = std::numbers::pi;
// Exact unit conversions for Kennedy's imperial NDRC form.
constexpr double kKgPerLb = 0.45359237;
constexpr double kMmPerInch = 25.4;
constexpr double kMPaPerPsi = 6.894757293168361e-3;
constexpr double kMPerFoot = 0.3048;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::optional<NoseShape> parse_nose_shape(const std::string& name) {
  const std::string n = lower(name);
  if (n == "flat") return NoseShape::Flat;
  if (n == "hemispherical" || n == "hemi" || n == "spherical") return NoseShape::Hemispherical;
  if (n == "ogive" || n == "ogival") return NoseShape::Ogive;
  if (n == "blunt") return NoseShape::Blunt;
  if (n == "sharp") return NoseShape::Sharp;
  return std::nullopt;
}

const char* nose_shape_name(NoseShape s) {
  switch (s) {
    case NoseShape::Flat: return "flat";
    case NoseShape::Hemispherical: return "hemispherical";
    case NoseShape::Ogive: return "ogive";
    case NoseShape::Blunt: return "blunt";
    case NoseShape::Sharp: return "sharp";
  }
  return "?";
}

double ndrc_nose_factor(const Nose& n) {
  if (n.ndrc_factor) return *n.ndrc_factor;
  switch (n.shape) {
    case NoseShape::Flat: return 0.72;
    case NoseShape::Blunt: return 0.84;
    case NoseShape::Hemispherical: return 1.00;
    case NoseShape::Sharp: return 1.14;
    case NoseShape::Ogive: return std::min(1.17, 0.72 + 0.25 * std::sqrt(std::max(0.0, n.crh - 0.25)));
  }
  return 1.0;
}

std::optional<double> cavity_nose_factor(const Nose& n) {
  if (n.cavity_factor) return n.cavity_factor;
  switch (n.shape) {
    case NoseShape::Flat: return 1.0;
    case NoseShape::Hemispherical: return 0.5;
    case NoseShape::Ogive: return (8 * n.crh - 1) / (24 * n.crh * n.crh);
    case NoseShape::Blunt:
    case NoseShape::Sharp: return std::nullopt;
  }
  return std::nullopt;
}

std::optional<double> nose_length_over_d(const Nose& n) {
  if (n.nose_length) return n.nose_length;
  switch (n.shape) {
    case NoseShape::Flat: return 0.0;
    case NoseShape::Hemispherical: return 0.5;
    case NoseShape::Ogive: return std::sqrt(std::max(0.0, n.crh - 0.25));
    case NoseShape::Blunt:
    case NoseShape::Sharp: return std::nullopt;
  }
  return std::nullopt;
}

double s_forrestal(double fc_mpa) { return 82.6 * std::pow(fc_mpa, -0.544); }
double s_lichen(double fc_mpa) { return 72.0 / std::sqrt(fc_mpa); }

double ndrc_x_over_d(double g) { return g <= 1 ? 2 * std::sqrt(std::max(0.0, g)) : g + 1; }

double ndrc_g(const Impact& im, double velocity_m_s) {
  const double w_lb = im.mass_kg / kKgPerLb;
  const double d_in = im.diameter_mm / kMmPerInch;
  const double fc_psi = im.fc_mpa / kMPaPerPsi;
  const double v_fts = velocity_m_s / kMPerFoot;
  return 180.0 / std::sqrt(fc_psi) * ndrc_nose_factor(im.nose) * w_lb * std::pow(d_in, -2.8) *
         std::pow(v_fts / 1000.0, 1.8);
}

double ndrc_perforation_over_d(double x) {
  return x <= kNdrcPerforationBranch ? 3.19 * x - 0.718 * x * x : 1.32 + 1.24 * x;
}

double ndrc_scabbing_over_d(double x) { return x <= kNdrcScabbingBranch ? 7.91 * x - 5.06 * x * x : 2.12 + 1.36 * x; }

double cavity_x_over_d(double i, double n, double k) {
  const double crater = k * kPi / 4;  // I at which the projectile leaves the crater with V1 = 0
  if (i <= crater) return std::sqrt(std::max(0.0, (1 + crater / n) / (1 + i / n) * (4 * k / kPi) * i));
  return 2 / kPi * n * std::log((1 + i / n) / (1 + crater / n)) + k;
}

double impact_function(const Impact& im, double v) {
  const double d = im.diameter_mm * 1e-3;
  return im.mass_kg * v * v / (im.s() * d * d * d * im.fc_mpa * 1e6);
}

std::optional<double> geometry_function(const Impact& im) {
  const auto nstar = cavity_nose_factor(im.nose);
  if (!nstar) return std::nullopt;
  const double d = im.diameter_mm * 1e-3;
  return im.mass_kg / (*nstar * im.density_kg_m3 * d * d * d);
}

NdrcResult ndrc(const Impact& im, double v, std::optional<double> thickness_mm) {
  NdrcResult r;
  r.valid = true;
  r.nose_factor = ndrc_nose_factor(im.nose);
  r.g = ndrc_g(im, v);
  r.x_over_d = ndrc_x_over_d(r.g);
  r.depth_mm = r.x_over_d * im.diameter_mm;
  r.branch = r.g <= 1 ? "x/d<=2" : "x/d>2";
  if (thickness_mm) {
    const double x = r.x_over_d;
    r.perforation_mm = ndrc_perforation_over_d(x) * im.diameter_mm;
    r.scabbing_mm = ndrc_scabbing_over_d(x) * im.diameter_mm;
    r.perforation_branch = x <= kNdrcPerforationBranch ? "quadratic" : "linear";
    r.scabbing_branch = x <= kNdrcScabbingBranch ? "quadratic" : "linear";
    r.perforates = *thickness_mm < *r.perforation_mm;
    r.scabs = *thickness_mm < *r.scabbing_mm;
    if (x > 13.5) r.note = "x/d above 13.5: the perforation fit is extrapolated";
    else if (x > 11.75) r.note = "x/d above 11.75: the scabbing fit is extrapolated";
  }
  return r;
}

FormulaResult forrestal(const Impact& im, double v) {
  FormulaResult r;
  const auto nstar = cavity_nose_factor(im.nose);
  if (!nstar) {
    r.why = std::string("no cavity-expansion nose factor for a '") + nose_shape_name(im.nose.shape) +
            "' nose (give --cavity-factor)";
    return r;
  }
  r.valid = true;
  const double m = im.mass_kg, a = im.diameter_mm * 0.5e-3, rho = im.density_kg_m3, fc = im.fc_mpa * 1e6;
  const double s = im.s();
  const double v1sq = (m * v * v - 4 * kPi * a * a * a * s * fc) / (m + 4 * kPi * a * a * a * *nstar * rho);
  double p = 0;
  if (v1sq > 0) {
    p = m / (2 * kPi * a * a * rho * *nstar) * std::log(1 + *nstar * rho * v1sq / (s * fc)) + 4 * a;
    r.branch = "tunnel";
  } else {
    const double c = kPi * a * (s * fc + *nstar * rho * v1sq) / 4;
    p = std::sqrt(m * v * v / c);
    r.branch = "crater";
  }
  r.depth_mm = p * 1e3;
  r.x_over_d = r.depth_mm / im.diameter_mm;
  if (im.nose.shape != NoseShape::Ogive && !im.nose.cavity_factor)
    r.note = "Forrestal's S was fitted to ogive noses";
  else if (r.x_over_d < 2)
    r.note = "Forrestal's data are for P/d > 2";
  return r;
}

FormulaResult li_chen(const Impact& im, double v) {
  FormulaResult r;
  const auto n = geometry_function(im);
  const auto h = nose_length_over_d(im.nose);
  if (!n || !h) {
    r.why = std::string("no cavity-expansion nose factor or nose length for a '") + nose_shape_name(im.nose.shape) +
            "' nose (give --cavity-factor and --nose-length)";
    return r;
  }
  r.valid = true;
  const double k = 0.707 + *h;
  const double i = impact_function(im, v);
  r.x_over_d = cavity_x_over_d(i, *n, k);
  r.depth_mm = r.x_over_d * im.diameter_mm;
  r.branch = i <= k * kPi / 4 ? "crater" : "tunnel";
  if (r.x_over_d < 0.5) r.note = "X/d < 0.5: Li & Chen's eq. 15a overestimates here (their eq. 27 corrects it)";
  return r;
}

}  // namespace crater::analysis
