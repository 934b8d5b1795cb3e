#pragma once
// The projectile and target options that `crater formula` and `crater compare --formula` share:
// --mass KG --diameter MM --nose flat|hemispherical|ogive|blunt|sharp [--crh C] [--nose-factor N]
// [--cavity-factor N] [--nose-length H] --fc MPA --density KG/M3 [--s forrestal|lichen|VALUE].
#include <optional>
#include <string>
#include <vector>

#include "analysis/penetration_formulas.hpp"

namespace crater::app {

// A real number from an option's value; error "NAME VALUE: not a number" if not.
std::optional<double> option_number(const std::string& name, const std::string& value, std::string& error);

struct FormulaOptions {
  std::optional<double> mass, diameter, fc, density, crh, nose_factor, cavity_factor, nose_length, s_value;
  std::optional<analysis::NoseShape> nose;
  analysis::SFit s_fit = analysis::SFit::Forrestal;
  bool any = false;  // one of them was given
};

// True if args[i] is one of the options above (consumed, i moved past its value); `error` set
// when its value is bad.
bool take_formula_option(const std::vector<std::string>& args, std::size_t& i, FormulaOptions& o, std::string& error);
// The impact the options describe; "" or why not (a missing or out-of-range option, named).
std::string make_impact(const FormulaOptions& o, analysis::Impact& out);
// One line: the projectile, the target and each formula's factors.
std::string describe_impact(const analysis::Impact& im);

inline constexpr const char* kFormulaOptionsHelp =
    "  --mass KG             projectile mass\n"
    "  --diameter MM         projectile (shank) diameter\n"
    "  --nose SHAPE          flat, hemispherical, ogive, blunt or sharp (default ogive; --crh implies ogive)\n"
    "  --crh C               ogive calibre-radius-head (default 3, at least 0.5)\n"
    "  --nose-factor N       NDRC's nose factor N* given directly (flat 0.72 ... sharp 1.14)\n"
    "  --cavity-factor N     Forrestal/Li-Chen nose factor N* given directly (flat 1, hemispherical 0.5)\n"
    "  --nose-length H       nose length over diameter h/d for Li-Chen's crater depth k = 0.707 + h/d\n"
    "  --fc MPA              target's unconfined compressive strength f'c\n"
    "  --density KG/M3       target's density\n"
    "  --s forrestal|lichen|S  Forrestal/Li-Chen S: 82.6 f'c^-0.544 (default), 72 f'c^-0.5, or a value\n";

}  // namespace crater::app
