#pragma once
// `crater compare`: a velocity sweep (the CSV `crater sweep` writes) against an experiment table
// (experiment_table.hpp). What is compared, exactly (differences are simulated - experiment,
// relative ones over the experiment):
//
//  - ballistic limit: the simulated bracket [highest swept velocity that did not perforate,
//    lowest that did] and its midpoint, against the lowest perforating experimental shot (a
//    per-shot table) or perforation_velocity_m_s (a summary table);
//  - depth: at the velocity of each experimental shot that stopped, the simulated depth from
//    the swept runs that did not perforate, by linear interpolation between the two runs around
//    it (none outside their range: no extrapolation) or by the least-squares quadratic
//    depth = a + b v + c v^2 over them (--fit quadratic; at least 3 velocities; marked
//    "extrapolated" outside their range), against the measured depth;
//  - deepest stop (summary tables): the deepest swept run that did not perforate against
//    max_depth_without_perforation_mm.
//
// Swept runs with no depth (blank or nan: a failed run) are left out and listed.
#include <optional>
#include <string>
#include <vector>

#include "analysis/experiment_table.hpp"

namespace crater::analysis {

// One row of a sweep's CSV (columns value, depth, residual_velocity, perforated, crater_radius,
// crater_depth, scab_radius, scab_depth, ejected_mass, fragments, energy_ratio, wall_time_s,
// peak_memory_mb, termination, run). value (the swept impact velocity, m/s), depth (mm) and
// perforated (0/1) are required; termination and run are read when present; others ignored.
struct SweepRun {
  double velocity = 0;
  std::optional<double> depth;  // none: the run gave no result
  bool perforated = false;
  std::string termination, run;
  int line = 0;
};

struct SweepTable {
  std::string path;
  std::vector<std::string> comments;
  std::vector<SweepRun> runs;  // by velocity
  std::vector<SweepRun> failed;  // rows with no depth
};

// TableError (file:line:column) on a missing column, a value that is not a number, perforated
// not 0/1, no rows.
SweepTable read_sweep_table(const std::string& path);

enum class DepthFit { Linear, Quadratic };

struct Quadratic {
  double a = 0, b = 0, c = 0;  // depth = a + b v + c v^2 (mm, v in m/s)
  double operator()(double v) const { return a + (b + c * v) * v; }
};
// Least squares through (v, depth); nullopt with fewer than 3 distinct velocities.
std::optional<Quadratic> fit_quadratic(const std::vector<double>& v, const std::vector<double>& depth);

struct CompareRow {
  std::string quantity;           // ballistic_limit, depth, deepest_stop
  std::optional<double> velocity; // m/s: the experiment's (depth rows), the simulated stop's (deepest_stop)
  std::optional<double> simulated, experiment;
  std::string unit;  // m/s or mm
  std::string note;
  int experiment_line = 0;
  std::optional<double> difference() const;
  std::optional<double> relative() const;
};

struct Comparison {
  // The simulated bracket.
  std::optional<double> highest_stop, lowest_perforation;
  // The experimental limit and where it came from.
  std::optional<double> experiment_limit;
  std::string experiment_limit_from;
  DepthFit fit = DepthFit::Linear;
  std::optional<Quadratic> quadratic;
  std::vector<CompareRow> rows;
  std::vector<std::string> notes;
};

// `experiment` already narrowed to one projectile (select_projectile).
Comparison compare(const SweepTable& sweep, const ExperimentTable& experiment, DepthFit fit);

// compare.csv: quantity,velocity_m_s,simulated,experiment,unit,difference,relative_difference,note
std::string comparison_csv(const Comparison& c);
// The experiment as points for the figure: kind,velocity_m_s,depth_mm (kind: stop,
// perforation, perforation_velocity, max_depth).
std::string experiment_points_csv(const ExperimentTable& experiment);

}  // namespace crater::analysis
