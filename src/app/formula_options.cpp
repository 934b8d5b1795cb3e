// Projectile and target options of `crater formula` and `crater compare` (formula_options.hpp).
#include "app/formula_options.hpp"

#include <cmath>
#include <cstdio>

#include "app/command.hpp"
#include "deck/fortran_number.hpp"

namespace crater::app {

namespace an = analysis;

std::optional<double> option_number(const std::string& name, const std::string& value, std::string& error) {
  const auto v = deck::parse_fortran_real(deck::trim(value));
  if (!v || !std::isfinite(*v)) {
    error = name + " " + value + ": not a number";
    return std::nullopt;
  }
  return v;
}

bool take_formula_option(const std::vector<std::string>& args, std::size_t& i, FormulaOptions& o, std::string& error) {
  struct Numeric {
    const char* name;
    std::optional<double>* slot;
  };
  const Numeric numeric[] = {{"--mass", &o.mass},           {"--diameter", &o.diameter},
                             {"--fc", &o.fc},               {"--density", &o.density},
                             {"--crh", &o.crh},             {"--nose-factor", &o.nose_factor},
                             {"--cavity-factor", &o.cavity_factor}, {"--nose-length", &o.nose_length}};
  std::string v;
  for (const auto& n : numeric)
    if (take_value(args, i, n.name, v, error)) {
      if (error.empty()) *n.slot = option_number(n.name, v, error);
      o.any = true;
      return true;
    }
  if (take_value(args, i, "--nose", v, error)) {
    o.any = true;
    if (!error.empty()) return true;
    o.nose = an::parse_nose_shape(v);
    if (!o.nose) error = "--nose " + v + ": expected flat, hemispherical, ogive, blunt or sharp";
    return true;
  }
  if (take_value(args, i, "--s", v, error)) {
    o.any = true;
    if (!error.empty()) return true;
    if (v == "forrestal") o.s_fit = an::SFit::Forrestal, o.s_value.reset();
    else if (v == "lichen" || v == "li-chen") o.s_fit = an::SFit::LiChen, o.s_value.reset();
    else if (!(o.s_value = deck::parse_fortran_real(deck::trim(v))))
      error = "--s " + v + ": expected forrestal, lichen or a number";
    return true;
  }
  return false;
}

std::string make_impact(const FormulaOptions& o, an::Impact& im) {
  struct Required {
    const char* name;
    const std::optional<double>& value;
    const char* unit;
  };
  const Required req[] = {{"--mass", o.mass, "kg"},
                          {"--diameter", o.diameter, "mm"},
                          {"--fc", o.fc, "MPa"},
                          {"--density", o.density, "kg/m3"}};
  for (const auto& r : req) {
    if (!r.value) return std::string(r.name) + " is required (" + r.unit + ")";
    if (!(*r.value > 0)) return std::string(r.name) + " must be > 0 " + r.unit;
  }
  im = an::Impact{};
  im.mass_kg = *o.mass;
  im.diameter_mm = *o.diameter;
  im.fc_mpa = *o.fc;
  im.density_kg_m3 = *o.density;
  im.nose.shape = o.nose ? *o.nose : an::NoseShape::Ogive;
  if (o.crh) {
    if (o.nose && *o.nose != an::NoseShape::Ogive)
      return std::string("--crh is for ogive noses, not --nose ") + an::nose_shape_name(*o.nose);
    if (!(*o.crh >= 0.5)) return "--crh must be at least 0.5 (a hemisphere)";
    im.nose.crh = *o.crh;
  }
  const std::pair<const char*, const std::optional<double>*> positive[] = {
      {"--nose-factor", &o.nose_factor}, {"--cavity-factor", &o.cavity_factor}, {"--s", &o.s_value}};
  for (const auto& [name, value] : positive)
    if (*value && !(**value > 0)) return std::string(name) + " must be > 0";
  if (o.nose_length && !(*o.nose_length >= 0)) return "--nose-length must be >= 0";
  im.nose.ndrc_factor = o.nose_factor;
  im.nose.cavity_factor = o.cavity_factor;
  im.nose.nose_length = o.nose_length;
  im.s_fit = o.s_fit;
  im.s_value = o.s_value;
  return "";
}

std::string describe_impact(const an::Impact& im) {
  char buf[512];
  std::string nose = an::nose_shape_name(im.nose.shape);
  if (im.nose.shape == an::NoseShape::Ogive) {
    std::snprintf(buf, sizeof buf, " CRH %g", im.nose.crh);
    nose += buf;
  }
  const auto nstar = an::cavity_nose_factor(im.nose);
  const auto h = an::nose_length_over_d(im.nose);
  std::string cavity = nstar ? (std::snprintf(buf, sizeof buf, "N* %.4g", *nstar), std::string(buf)) : "N* none";
  cavity += h ? (std::snprintf(buf, sizeof buf, ", h/d %.4g, Li-Chen k %.4g", *h, 0.707 + *h), std::string(buf))
              : ", h/d none";
  const char* s_from = im.s_value ? "given" : im.s_fit == an::SFit::Forrestal ? "82.6 f'c^-0.544" : "72.0 f'c^-0.5";
  std::snprintf(buf, sizeof buf,
                "projectile %g kg, d %g mm, %s nose (NDRC N* %.4g; Forrestal/Li-Chen %s); target f'c %g MPa, "
                "%g kg/m3, S %.4g (%s)",
                im.mass_kg, im.diameter_mm, nose.c_str(), an::ndrc_nose_factor(im.nose), cavity.c_str(), im.fc_mpa,
                im.density_kg_m3, im.s(), s_from);
  return buf;
}

}  // namespace crater::app
