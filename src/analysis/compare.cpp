// A velocity sweep against an experiment table (compare.hpp).
#include "analysis/compare.hpp"
#include "deck/number_text.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>

namespace crater::analysis {
namespace {

std::string opt(const std::optional<double>& v) { return v ? deck::g_text(*v, 10) : std::string(); }

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

SweepTable read_sweep_table(const std::string& path) {
  const CsvTable t = read_csv_table(path);
  SweepTable s;
  s.path = path;
  s.comments = t.comments;
  const auto cv = t.require("value");
  const auto cd = t.require("depth");
  const auto cp = t.require("perforated");
  const auto ct = t.column("termination");
  const auto cr = t.column("run");
  if (t.rows.empty()) throw TableError(t.where(t.header_line, 0) + "the sweep has a header and no runs");
  for (const auto& r : t.rows) {
    SweepRun run;
    run.line = r.line;
    const auto v = t.number(r, cv);
    if (!v) throw TableError(t.where(r.line, cv) + "column 'value': no value");
    run.velocity = *v;
    if (ct) run.termination = t.field(r, *ct);
    if (cr) run.run = t.field(r, *cr);
    const std::string d = t.field(r, cd);
    std::string lower = d;
    for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (d.empty() || lower == "nan" || lower == "-nan") {
      s.failed.push_back(run);
      continue;
    }
    run.depth = t.number(r, cd);
    const std::string p = t.field(r, cp);
    if (p == "0") run.perforated = false;
    else if (p == "1") run.perforated = true;
    else throw TableError(t.where(r.line, cp) + "column 'perforated': '" + p + "' is not 0 or 1");
    s.runs.push_back(run);
  }
  std::stable_sort(s.runs.begin(), s.runs.end(), [](const SweepRun& a, const SweepRun& b) { return a.velocity < b.velocity; });
  return s;
}

std::optional<Quadratic> fit_quadratic(const std::vector<double>& v, const std::vector<double>& depth) {
  std::vector<double> distinct(v);
  std::sort(distinct.begin(), distinct.end());
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  if (distinct.size() < 3) return std::nullopt;
  // Normal equations in the scaled velocity u = v / vs (vs the largest |v|) for conditioning.
  const double vs = std::max(std::fabs(distinct.front()), std::fabs(distinct.back()));
  double m[3][4] = {};
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double u = v[i] / vs;
    const double p[3] = {1, u, u * u};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m[r][c] += p[r] * p[c];
      m[r][3] += p[r] * depth[i];
    }
  }
  for (int col = 0; col < 3; ++col) {  // Gauss-Jordan with partial pivoting
    int piv = col;
    for (int r = col + 1; r < 3; ++r)
      if (std::fabs(m[r][col]) > std::fabs(m[piv][col])) piv = r;
    if (std::fabs(m[piv][col]) < 1e-300) return std::nullopt;
    for (int c = 0; c < 4; ++c) std::swap(m[col][c], m[piv][c]);
    for (int r = 0; r < 3; ++r) {
      if (r == col) continue;
      const double f = m[r][col] / m[col][col];
      for (int c = col; c < 4; ++c) m[r][c] -= f * m[col][c];
    }
  }
  Quadratic q;
  q.a = m[0][3] / m[0][0];
  q.b = m[1][3] / m[1][1] / vs;
  q.c = m[2][3] / m[2][2] / (vs * vs);
  return q;
}

std::optional<double> CompareRow::difference() const {
  if (!simulated || !experiment) return std::nullopt;
  return *simulated - *experiment;
}

std::optional<double> CompareRow::relative() const {
  const auto d = difference();
  if (!d || *experiment == 0) return std::nullopt;
  return *d / *experiment;
}

Comparison compare(const SweepTable& sweep, const ExperimentTable& ex, DepthFit fit) {
  Comparison c;
  c.fit = fit;
  // Swept stops, one depth per velocity (runs repeated at a velocity are averaged).
  std::map<double, std::pair<double, int>> stops;
  for (const auto& r : sweep.runs) {
    if (r.perforated) {
      if (!c.lowest_perforation || r.velocity < *c.lowest_perforation) c.lowest_perforation = r.velocity;
      continue;
    }
    if (!c.highest_stop || r.velocity > *c.highest_stop) c.highest_stop = r.velocity;
    auto& s = stops[r.velocity];
    s.first += *r.depth;
    s.second += 1;
  }
  std::vector<double> sv, sd;
  for (const auto& [v, s] : stops) sv.push_back(v), sd.push_back(s.first / s.second);
  for (const auto& f : sweep.failed)
    c.notes.push_back("swept run at " + deck::g_text(f.velocity, 4) + " m/s (line " + std::to_string(f.line) + (f.run.empty() ? "" : ", " + f.run) +
                      ") has no depth" + (f.termination.empty() ? "" : " (" + f.termination + ")") + ": left out");

  // Ballistic limit.
  CompareRow bl;
  bl.quantity = "ballistic_limit";
  bl.unit = "m/s";
  if (ex.kind == ExperimentTable::Kind::Summary) {
    c.experiment_limit = ex.summaries.front().perforation_velocity;
    c.experiment_limit_from = "perforation_velocity_m_s of " + ex.summaries.front().projectile + " (line " +
                              std::to_string(ex.summaries.front().line) + ")";
    bl.experiment_line = ex.summaries.front().line;
  } else {
    std::optional<double> highest_exp_stop;
    for (const auto& s : ex.shots) {
      if (s.perforated && (!c.experiment_limit || s.velocity < *c.experiment_limit)) {
        c.experiment_limit = s.velocity;
        bl.experiment_line = s.line;
      }
      if (!s.perforated && (!highest_exp_stop || s.velocity > *highest_exp_stop)) highest_exp_stop = s.velocity;
    }
    c.experiment_limit_from = c.experiment_limit ? "the lowest perforating shot (line " + std::to_string(bl.experiment_line) + ")"
                                                 : "no shot perforated";
    if (highest_exp_stop && c.experiment_limit && *highest_exp_stop > *c.experiment_limit)
      c.notes.push_back("the experiment has a stop at " + deck::g_text(*highest_exp_stop, 4) +
                        " m/s above its lowest perforation (" + deck::g_text(*c.experiment_limit, 4) + " m/s)");
  }
  bl.experiment = c.experiment_limit;
  if (c.highest_stop && c.lowest_perforation) {
    bl.simulated = 0.5 * (*c.highest_stop + *c.lowest_perforation);
    bl.note = "simulated bracket [" + deck::g_text(*c.highest_stop, 4) + ", " + deck::g_text(*c.lowest_perforation, 4) + "] m/s, midpoint";
    if (*c.highest_stop > *c.lowest_perforation)
      bl.note += "; the sweep is not monotonic (a stop above a perforation)";
    else if (c.experiment_limit)
      bl.note += *c.experiment_limit < *c.highest_stop         ? "; the experiment's limit is below the bracket"
                 : *c.experiment_limit > *c.lowest_perforation ? "; the experiment's limit is above the bracket"
                                                               : "; the experiment's limit is inside the bracket";
  } else if (c.highest_stop) {
    bl.note = "no swept run perforated: the simulated limit is above " + deck::g_text(*c.highest_stop, 4) + " m/s";
  } else if (c.lowest_perforation) {
    bl.note = "every swept run perforated: the simulated limit is below " + deck::g_text(*c.lowest_perforation, 4) + " m/s";
  }
  c.rows.push_back(bl);

  // Depth at the experiment's stops.
  if (fit == DepthFit::Quadratic) {
    c.quadratic = fit_quadratic(sv, sd);
    if (!c.quadratic) c.notes.push_back("the quadratic fit needs swept stops at 3 or more velocities (there are " +
                                        std::to_string(sv.size()) + ")");
  }
  auto depth_at = [&](double v, std::string& note) -> std::optional<double> {
    const bool inside = !sv.empty() && v >= sv.front() && v <= sv.back();
    const std::string range = sv.empty() ? std::string("no swept stops")
                                         : "swept stops [" + deck::g_text(sv.front(), 4) + ", " + deck::g_text(sv.back(), 4) + "] m/s";
    if (c.lowest_perforation && v >= *c.lowest_perforation) note = "the simulation perforates at " + deck::g_text(*c.lowest_perforation, 4) + " m/s; ";
    if (fit == DepthFit::Quadratic) {
      if (!c.quadratic) return std::nullopt;
      note += inside ? "quadratic fit" : "quadratic fit, extrapolated outside the " + range;
      return (*c.quadratic)(v);
    }
    if (!inside) {
      note += "outside the " + range + " (no extrapolation)";
      return std::nullopt;
    }
    const auto hi = std::lower_bound(sv.begin(), sv.end(), v);
    const std::size_t j = static_cast<std::size_t>(hi - sv.begin());
    if (sv[j] == v) {
      note += "swept at this velocity";
      return sd[j];
    }
    const double t = (v - sv[j - 1]) / (sv[j] - sv[j - 1]);
    note += "linear between " + deck::g_text(sv[j - 1], 4) + " and " + deck::g_text(sv[j], 4) + " m/s";
    return sd[j - 1] + t * (sd[j] - sd[j - 1]);
  };
  if (ex.kind == ExperimentTable::Kind::Shots) {
    std::vector<ExperimentShot> shots = ex.shots;
    std::stable_sort(shots.begin(), shots.end(), [](const auto& a, const auto& b) { return a.velocity < b.velocity; });
    for (const auto& s : shots) {
      if (s.perforated) continue;
      CompareRow r;
      r.quantity = "depth";
      r.unit = "mm";
      r.velocity = s.velocity;
      r.experiment = s.depth;
      r.experiment_line = s.line;
      r.simulated = depth_at(s.velocity, r.note);
      c.rows.push_back(r);
    }
  } else {
    CompareRow r;
    r.quantity = "deepest_stop";
    r.unit = "mm";
    r.experiment = ex.summaries.front().max_depth;
    r.experiment_line = ex.summaries.front().line;
    if (!sd.empty()) {
      const auto at = static_cast<std::size_t>(std::max_element(sd.begin(), sd.end()) - sd.begin());
      r.simulated = sd[at];
      r.velocity = sv[at];
      r.note = "the deepest swept stop (at V) against max_depth_without_perforation_mm";
    } else {
      r.note = "no swept run stopped";
    }
    c.rows.push_back(r);
  }
  return c;
}

std::string comparison_csv(const Comparison& c) {
  std::string s = "quantity,velocity_m_s,simulated,experiment,unit,difference,relative_difference,note\n";
  for (const auto& r : c.rows)
    s += r.quantity + "," + opt(r.velocity) + "," + opt(r.simulated) + "," + opt(r.experiment) + "," + r.unit + "," +
         opt(r.difference()) + "," + opt(r.relative()) + "," + csv_field(r.note) + "\n";
  return s;
}

std::string experiment_points_csv(const ExperimentTable& ex) {
  std::string s = "kind,velocity_m_s,depth_mm\n";
  for (const auto& p : ex.shots) s += std::string(p.perforated ? "perforation" : "stop") + "," + deck::g_text(p.velocity, 10) + "," + opt(p.depth) + "\n";
  for (const auto& p : ex.summaries) {
    if (p.perforation_velocity) s += "perforation_velocity," + deck::g_text(*p.perforation_velocity, 10) + ",\n";
    if (p.max_depth) s += "max_depth,," + deck::g_text(*p.max_depth, 10) + "\n";
  }
  return s;
}

}  // namespace crater::analysis
