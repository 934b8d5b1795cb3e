#pragma once
// `crater sweep`: the pieces that do not start processes. A grid of values for one deck
// parameter, what a finished run's result.json says (sweep.csv's row), the bracketing of the
// ballistic limit (each round runs `jobs` velocities inside the bracket and keeps the part
// between the highest stop and the lowest perforation), and the Lambert-Jonas fit of residual
// velocities, v_r = a (v^p - v_bl^p)^(1/p) for v > v_bl (Lambert & Jonas 1976).
#include <optional>
#include <string>
#include <vector>

namespace crater::analysis {

struct SweepParam {
  std::string name;
  double lo = 0, hi = 0, step = 0;
  std::vector<double> values() const;  // lo, lo + step, ... up to hi (within step / 1e6)
};
// "VEL=800:1600:100" (or "VEL=1000" for one value). Throws std::invalid_argument saying what
// is wrong.
SweepParam parse_sweep_param(const std::string& text);

// The folder of one run: DIR/VEL_1000 (the value with %.10g).
std::string run_folder_name(const std::string& param, double value);

struct SweepRow {
  double value = 0;
  bool finished = false;  // result.json exists and the run ended normally (not stopped on request)
  double depth = 0, residual_velocity = 0;
  bool perforated = false;
  double crater_radius = 0, crater_depth = 0, scab_radius = 0, scab_depth = 0, ejected_mass = 0;
  long fragments = 0;
  double energy_ratio = 0, wall_time_s = 0, peak_memory_mb = 0;
  std::string termination, run;
};

// The row of a run from its folder's result.json (finished false when it is missing, unreadable
// or the run was stopped on request).
SweepRow read_run(const std::string& folder, double value);

// sweep.csv: '#' lines, then the header value,depth,residual_velocity,perforated,...,run.
void write_sweep_csv(const std::string& path, const std::vector<std::string>& comments, const std::vector<SweepRow>& rows);

// The next velocities to run inside the bracket (lo stopped, hi perforated): `jobs` values
// splitting it evenly, rounded to the resolution's grid; empty once hi - lo <= resolution.
std::vector<double> bisection_points(double lo, double hi, double resolution, int jobs);

struct LambertJonas {
  double a = 0, p = 0, v_bl = 0;
  double rms = 0;  // of the residual-velocity misfit
  double operator()(double v) const;
};
// Least squares over the perforating runs (v, v_r) with v_bl in [bracket_lo, the lowest
// perforating v]: a closed form for each (p, v_bl) on a grid refined three times. Needs two
// perforating runs; nullopt otherwise.
std::optional<LambertJonas> fit_lambert_jonas(const std::vector<double>& v, const std::vector<double>& vr, double bracket_lo);

}  // namespace crater::analysis
