#pragma once
// Empirical and semi-analytical depths of penetration of rigid projectiles into concrete, for
// `crater formula` and the formula curves of `crater compare` (src/analysis/README.md has the
// formulas, their sources and where they deviate from ../shared/refs/materials.md §4):
//
//  - modified NDRC (Kennedy 1976), with the NDRC perforation and scabbing thicknesses;
//  - Forrestal, Altman, Cargile & Hanchak 1994 (ogive noses, crater depth 2d);
//  - Li & Chen 2003 (any nose through N* and the crater depth k d, k = 0.707 + h/d).
//
// Units are those of the command line: mass kg, diameter and depths mm, f'c MPa, target
// density kg/m3, velocity m/s. Inside, every formula is evaluated in its own unit system
// (NDRC in lb, in, psi, ft/s as Kennedy wrote it; the others in SI).
#include <optional>
#include <string>

namespace crater::analysis {

enum class NoseShape { Flat, Hemispherical, Ogive, Blunt, Sharp };

// "flat", "hemispherical", "ogive", "blunt", "sharp" (also "hemi", "spherical"); nullopt if none.
std::optional<NoseShape> parse_nose_shape(const std::string& name);
const char* nose_shape_name(NoseShape s);

struct Nose {
  NoseShape shape = NoseShape::Ogive;
  double crh = 3.0;                     // ogive calibre-radius-head psi (Ogive only), > 0.25
  std::optional<double> ndrc_factor;    // NDRC's N* given directly (--nose-factor)
  std::optional<double> cavity_factor;  // Forrestal/Li-Chen N* given directly (--cavity-factor)
  std::optional<double> nose_length;    // h/d given directly (--nose-length), for Li-Chen's k
};

// NDRC's nose factor N*: flat 0.72, blunt 0.84, hemispherical (Kennedy: "spherical end") 1.00,
// very sharp 1.14, ogive 0.72 + 0.25 sqrt(psi - 0.25) capped at 1.17; or the given one.
double ndrc_nose_factor(const Nose& n);
// The cavity-expansion nose factor N* of Forrestal and Li-Chen: flat 1, hemispherical 1/2,
// ogive (8 psi - 1)/(24 psi^2); nullopt for blunt and sharp (no geometry) unless given.
std::optional<double> cavity_nose_factor(const Nose& n);
// Nose length over diameter h/d: flat 0, hemispherical 1/2, ogive sqrt(psi - 1/4); nullopt
// for blunt and sharp unless given.
std::optional<double> nose_length_over_d(const Nose& n);

// The target's S (dimensionless, f'c in MPa): Forrestal et al. 1994's fit 82.6 f'c^-0.544,
// or Li & Chen 2003's simplification 72.0 f'c^-0.5.
enum class SFit { Forrestal, LiChen };
double s_forrestal(double fc_mpa);
double s_lichen(double fc_mpa);

struct Impact {
  double mass_kg = 0;
  double diameter_mm = 0;
  double fc_mpa = 0;
  double density_kg_m3 = 0;  // the target's
  Nose nose;
  SFit s_fit = SFit::Forrestal;
  std::optional<double> s_value;  // S given directly
  double s() const { return s_value ? *s_value : s_fit == SFit::Forrestal ? s_forrestal(fc_mpa) : s_lichen(fc_mpa); }
};

// One formula at one velocity. valid false (with why) when the formula cannot be evaluated
// for this projectile (e.g. Li-Chen with a "blunt" nose and no --cavity-factor).
struct FormulaResult {
  bool valid = false;
  std::string why;
  double depth_mm = 0;
  double x_over_d = 0;
  std::string branch;  // which branch of the formula gave the depth
  std::string note;    // outside the formula's stated range, and similar
};

// ---- the dimensionless cores (exposed for the branch-continuity tests) ----

// Modified NDRC: x/d = 2 sqrt(G) for G <= 1 (x/d <= 2), G + 1 above.
double ndrc_x_over_d(double g);
// NDRC's G for the impact: Kennedy's imperial form (180/sqrt(f'c psi)) N* W d^-2.8 (V/1000 ft/s)^1.8
// with the units converted exactly (the same as 3.8034e-5 N* M/(d sqrt(f'c)) (V/d)^1.8 in SI).
double ndrc_g(const Impact& im, double velocity_m_s);
// Perforation limit e/d: 3.19 X - 0.718 X^2 for X = x/d <= 1.35, 1.32 + 1.24 X above (fit up to
// X = 13.5). Scabbing limit hs/d: 7.91 X - 5.06 X^2 for X <= 0.65, 2.12 + 1.36 X above (to 11.75).
double ndrc_perforation_over_d(double x_over_d);
double ndrc_scabbing_over_d(double x_over_d);
inline constexpr double kNdrcPerforationBranch = 1.35;
inline constexpr double kNdrcScabbingBranch = 0.65;

// Li & Chen 2003 eqs. (15a)/(15b): X/d from the impact function I, the geometry function N and
// the crater depth k (in diameters): sqrt((1 + k pi/(4N))/(1 + I/N) (4k/pi) I) while X/d <= k
// (I <= k pi/4), (2/pi) N ln((1 + I/N)/(1 + k pi/(4N))) + k beyond.
double cavity_x_over_d(double impact_i, double geometry_n, double k);
// I = M V^2/(S d^3 f'c) and N = M/(N* rho d^3) for the impact (nullopt without N*).
double impact_function(const Impact& im, double velocity_m_s);
std::optional<double> geometry_function(const Impact& im);

// ---- the formulas ----

struct NdrcResult : FormulaResult {
  double g = 0;
  double nose_factor = 0;
  // With a target thickness: the perforation and scabbing limits and what they say.
  std::optional<double> perforation_mm, scabbing_mm;
  std::string perforation_branch, scabbing_branch;
  bool perforates = false, scabs = false;
};
NdrcResult ndrc(const Impact& im, double velocity_m_s, std::optional<double> thickness_mm = std::nullopt);
// Forrestal et al. 1994: V1^2 = (M V0^2 - 4 pi a^3 S f'c)/(M + 4 pi a^3 N* rho), P = M/(2 pi a^2
// rho N*) ln(1 + N* rho V1^2/(S f'c)) + 4a when V1^2 > 0 (tunnel); otherwise the projectile stops
// in the crater (F = c z), P = sqrt(M V0^2/c) with c = pi a (S f'c + N* rho V1^2)/4 from the
// force's continuity at z = 4a (Li & Chen 2003's eq. 15a with k = 2).
FormulaResult forrestal(const Impact& im, double velocity_m_s);
// Li & Chen 2003, k = 0.707 + h/d.
FormulaResult li_chen(const Impact& im, double velocity_m_s);

}  // namespace crater::analysis
