#include "analysis/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "deck/fortran_number.hpp"
#include "deck/number_text.hpp"

namespace crater::analysis {
namespace {

// The value after "key": in `text` from `from` on (our own result.json: one key per line).
std::optional<double> number_after(const std::string& text, const std::string& key, std::size_t from = 0) {
  const auto at = text.find("\"" + key + "\": ", from);
  if (at == std::string::npos) return std::nullopt;
  const std::size_t b = at + key.size() + 4;
  const std::size_t e = text.find_first_of(",\n}", b);
  const std::string v = text.substr(b, e - b);
  if (v == "true") return 1.0;
  if (v == "false") return 0.0;
  return deck::parse_fortran_real(deck::trim(v));
}

std::string text_after(const std::string& text, const std::string& key) {
  const auto at = text.find("\"" + key + "\": \"");
  if (at == std::string::npos) return {};
  const std::size_t b = at + key.size() + 5;
  return text.substr(b, text.find('"', b) - b);
}

}  // namespace

std::vector<double> SweepParam::values() const {
  std::vector<double> v;
  if (step <= 0) return {lo};
  for (long k = 0;; ++k) {
    const double x = lo + static_cast<double>(k) * step;
    if (x > hi + step * 1e-6) break;
    v.push_back(x);
  }
  return v;
}

SweepParam parse_sweep_param(const std::string& text) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw std::invalid_argument("--param " + text + ": expected NAME=LO:HI:STEP");
  SweepParam p;
  p.name = text.substr(0, eq);
  std::vector<double> parts;
  std::string rest = text.substr(eq + 1);
  for (std::size_t b = 0; b <= rest.size();) {
    const std::size_t e = std::min(rest.find(':', b), rest.size());
    const auto x = deck::parse_fortran_real(deck::trim(rest.substr(b, e - b)));
    if (!x) throw std::invalid_argument("--param " + text + ": '" + rest.substr(b, e - b) + "' is not a number");
    parts.push_back(*x);
    b = e + 1;
  }
  if (parts.size() == 1) parts = {parts[0], parts[0], 0};
  if (parts.size() != 3) throw std::invalid_argument("--param " + text + ": expected NAME=LO:HI:STEP or NAME=VALUE");
  p.lo = parts[0], p.hi = parts[1], p.step = parts[2];
  if (p.hi < p.lo) throw std::invalid_argument("--param " + text + ": HI is below LO");
  if (p.hi > p.lo && !(p.step > 0)) throw std::invalid_argument("--param " + text + ": STEP must be > 0");
  if (p.step > 0 && (p.hi - p.lo) / p.step > 10000) throw std::invalid_argument("--param " + text + ": more than 10000 runs");
  return p;
}

std::string run_folder_name(const std::string& param, double value) { return param + "_" + deck::g_text(value, 10); }

SweepRow read_run(const std::string& folder, double value) {
  SweepRow r;
  r.value = value;
  r.run = folder;
  std::ifstream in(folder + "/result.json");
  if (!in) return r;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string t = ss.str();
  r.termination = text_after(t, "termination");
  const auto normal = number_after(t, "normal");
  r.finished = normal && *normal == 1 && r.termination != "stopped" && !r.termination.empty();
  r.energy_ratio = number_after(t, "energy_ratio").value_or(NAN);
  r.wall_time_s = number_after(t, "wall_time_s").value_or(NAN);
  r.peak_memory_mb = number_after(t, "peak_memory_mb").value_or(NAN);
  const auto shot = t.find("\"shot\": {");
  if (shot == std::string::npos || number_after(t, "measured", shot).value_or(0) != 1) {
    r.depth = r.residual_velocity = NAN;
    return r;
  }
  auto n = [&](const char* k) { return number_after(t, k, shot).value_or(NAN); };
  r.depth = n("max_depth"), r.residual_velocity = n("residual_velocity"), r.perforated = n("perforated") == 1;
  r.crater_radius = n("crater_radius"), r.crater_depth = n("crater_depth"), r.scab_radius = n("scab_radius");
  r.scab_depth = n("scab_depth"), r.ejected_mass = n("ejected_mass");
  r.fragments = static_cast<long>(number_after(t, "count", t.find("\"fragments\": {", shot)).value_or(0));
  return r;
}

void write_sweep_csv(const std::string& path, const std::vector<std::string>& comments, const std::vector<SweepRow>& rows) {
  std::ofstream o(path + ".part");
  if (!o) throw std::runtime_error("cannot write '" + path + "'");
  for (const auto& c : comments) o << "# " << c << "\n";
  o << "value,depth,residual_velocity,perforated,crater_radius,crater_depth,scab_radius,scab_depth,ejected_mass,fragments,"
       "energy_ratio,wall_time_s,peak_memory_mb,termination,run\n";
  auto f = [](double v) { return std::isfinite(v) ? deck::g_text(v, 10) : std::string("nan"); };
  for (const auto& r : rows) {
    if (!r.finished) {
      o << deck::g_text(r.value, 10) << ",nan,nan,0,nan,nan,nan,nan,nan,0,nan,nan,nan," << (r.termination.empty() ? "not run" : r.termination)
        << "," << r.run << "\n";
      continue;
    }
    o << deck::g_text(r.value, 10) << "," << f(r.depth) << "," << f(r.residual_velocity) << "," << (r.perforated ? 1 : 0) << ","
      << f(r.crater_radius) << "," << f(r.crater_depth) << "," << f(r.scab_radius) << "," << f(r.scab_depth) << ","
      << f(r.ejected_mass) << "," << r.fragments << "," << f(r.energy_ratio) << "," << f(r.wall_time_s) << ","
      << f(r.peak_memory_mb) << "," << r.termination << "," << r.run << "\n";
  }
  o.close();
  if (std::rename((path + ".part").c_str(), path.c_str()) != 0) throw std::runtime_error("cannot write '" + path + "'");
}

std::vector<double> bisection_points(double lo, double hi, double resolution, int jobs) {
  std::vector<double> out;
  if (!(hi - lo > resolution) || jobs < 1) return out;
  for (int k = 1; k <= jobs; ++k) {
    double v = lo + (hi - lo) * k / (jobs + 1);
    v = std::round(v / resolution) * resolution;  // on the resolution's grid, so reruns reuse folders
    if (v > lo && v < hi && (out.empty() || v > out.back())) out.push_back(v);
  }
  return out;
}

double LambertJonas::operator()(double v) const {
  if (v <= v_bl) return 0;
  return a * std::pow(std::pow(v, p) - std::pow(v_bl, p), 1 / p);
}

std::optional<LambertJonas> fit_lambert_jonas(const std::vector<double>& v, const std::vector<double>& vr, double bracket_lo) {
  if (v.size() < 2) return std::nullopt;
  const double vmin = *std::min_element(v.begin(), v.end());
  double best = INFINITY;
  LambertJonas fit;
  double p_lo = 1.2, p_hi = 5, b_lo = std::min(bracket_lo, vmin), b_hi = vmin;
  for (int round = 0; round < 4; ++round) {
    const double dp = (p_hi - p_lo) / 40, db = (b_hi - b_lo) / 40;
    for (int i = 0; i <= 40; ++i)
      for (int j = 0; j <= 40; ++j) {
        const double p = p_lo + i * dp, vb = b_lo + j * db;
        // a by least squares: minimise sum (vr - a f)^2 -> a = sum vr f / sum f^2.
        double sff = 0, svf = 0;
        std::vector<double> fv(v.size());
        for (std::size_t k = 0; k < v.size(); ++k) {
          fv[k] = v[k] > vb ? std::pow(std::pow(v[k], p) - std::pow(vb, p), 1 / p) : 0.0;
          sff += fv[k] * fv[k], svf += vr[k] * fv[k];
        }
        if (!(sff > 0)) continue;
        const double a = std::clamp(svf / sff, 0.0, 1.0);  // a <= 1: a plate cannot speed a projectile up
        double e = 0;
        for (std::size_t k = 0; k < v.size(); ++k) e += (vr[k] - a * fv[k]) * (vr[k] - a * fv[k]);
        if (e < best) best = e, fit = {a, p, vb, std::sqrt(e / static_cast<double>(v.size()))};
      }
    p_lo = std::max(1.01, fit.p - 2 * dp), p_hi = fit.p + 2 * dp;
    b_lo = std::max(std::min(bracket_lo, vmin), fit.v_bl - 2 * db), b_hi = std::min(vmin, fit.v_bl + 2 * db);
  }
  if (!std::isfinite(best)) return std::nullopt;
  return fit;
}

}  // namespace crater::analysis
