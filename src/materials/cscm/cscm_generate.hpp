#pragma once
// *MAT_CSCM_CONCRETE: cards 3-7 of *MAT_CSCM generated from f'c and the aggregate size, as
// LS-DYNA does it (materials.md 1.11), in any of the five UNITS systems of the card; and the
// equivalent explicit *MAT_CSCM block, so that a user sees and can edit what was generated.
#include <string>
#include <vector>

#include "deck/number_text.hpp"
#include "materials/cscm/cscm_parameters.hpp"

namespace crater::materials::cscm {

// ---- Units ------------------------------------------------------------------------------
// The fits are written in MPa, mm and s (the "reference" units below); UNITS differ from
// them in the stress, length and time units only (mass and force follow), so a quantity's
// dimension is three exponents.
struct Dimension {
  double stress = 0, length = 0, time = 0;
  bool operator==(const Dimension&) const = default;
};
inline constexpr Dimension kDimensionless{};
inline constexpr Dimension kStress{1, 0, 0};
inline constexpr Dimension kPerStress{-1, 0, 0};
inline constexpr Dimension kPerStress2{-2, 0, 0};
inline constexpr Dimension kEnergyPerArea{1, 1, 0};  // stress x length = force / length
inline constexpr Dimension kDensity{1, -2, 2};       // mass / length^3 = stress time^2 / length^2

// One UNITS value of *MAT_CSCM_CONCRETE: the size of its units in MPa, mm and s, and their names.
struct UnitSystem {
  int units;
  double stress_mpa, length_mm, time_s;
  const char *stress, *length, *time, *force, *density;
};
bool valid_units(int units);                // 0-4
const UnitSystem& unit_system(int units);   // throws std::out_of_range outside 0-4
// v (of dimension d) from `units` into MPa/mm/s, and back.
double to_reference(double v, Dimension d, int units);
double from_reference(double v, Dimension d, int units);
// "MPa", "1/MPa^2", "N/mm", "g/mm3", "ms^0.22", "-" for a pure number.
std::string unit_text(Dimension d, int units);

// ---- Fields of cards 3-7 ----------------------------------------------------------------
struct CscmField {
  const char* name;  // as the *MAT_CSCM card names it
  int card;          // 3-7
  double CscmParameters::*member;
  Dimension dim;
  // ETA0C/ETA0T: eta = ETA0 / rate^N has units of time, so ETA0 has time^(1-N); this is N.
  double CscmParameters::*rate_power = nullptr;
};
const std::vector<CscmField>& generated_fields();  // cards 3-7, in card order
Dimension dimension(const CscmField& f, const CscmParameters& p);

// Cards 3-7 and RO of `p` re-expressed from one UNITS system in another (the other card 1/2
// fields are pure numbers or flags).
CscmParameters convert_units(const CscmParameters& p, int from_units, int to_units);

// ---- Generation -------------------------------------------------------------------------
struct GeneratedValue {
  std::string name;     // card field
  double value;         // in the units of `units`
  std::string formula;  // where it comes from
  std::string unit;     // unit_text of the field in `units`
};

// Cards 3-7 for f'c = fpc and maximum aggregate size dagg, both given in the units that
// `units` selects (as LS-DYNA reads FPC/DAGG), every value returned in those units; cards 1-2
// are left at their defaults for the caller. `explain`, when given, receives one entry per
// card 3-7 field in card order. Throws std::invalid_argument for fpc <= 0, dagg <= 0 or bad
// units. The fits were made for 20 <= f'c <= 58 MPa (in_fit_range); outside it they still
// evaluate, as LS-DYNA's do.
CscmParameters generate_cscm(double fpc, double dagg, int units, std::vector<GeneratedValue>* explain = nullptr);
inline constexpr double kFitFpcLowMpa = 20, kFitFpcHighMpa = 58;
inline bool in_fit_range(double fpc_mpa) { return fpc_mpa >= kFitFpcLowMpa && fpc_mpa <= kFitFpcHighMpa; }

// ---- The explicit card ------------------------------------------------------------------
// The *MAT_CSCM block (7 cards, "$#" field-name lines, LS-DYNA's fixed 10-column layout)
// that `p` is, with material id `mid`.
std::string cscm_card_text(const CscmParameters& p, long long mid);
using deck::card_number;  // deck/number_text.hpp

}  // namespace crater::materials::cscm
