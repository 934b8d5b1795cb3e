// `crater compare SWEEP.csv --experiment CSV [--projectile NAME] [--fit linear|quadratic]
// [--out FILE.csv] [--plot FILE.png] [--formula ndrc,forrestal,lichen ...]`: a velocity sweep
// against an experiment table (analysis/compare.hpp says exactly what is compared), printed,
// written as compare.csv, and drawn by scripts/plot-compare with the formula curves beneath.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "analysis/compare.hpp"
#include "analysis/penetration_formulas.hpp"
#include "app/command.hpp"
#include "app/formula_options.hpp"
#include "app/python_plot.hpp"

namespace crater::app {
namespace {

namespace an = analysis;
namespace fs = std::filesystem;

const std::string kUsage =
    std::string(
        "compare SWEEP.csv --experiment CSV [--projectile NAME] [--fit linear|quadratic] [--out FILE.csv] "
        "[--plot FILE.png] [--formula ndrc,forrestal,lichen --mass KG --diameter MM --nose SHAPE --fc MPA "
        "--density KG/M3 ...]\n"
        "  SWEEP.csv: what `crater sweep` writes (columns value, depth, perforated, ...; value the impact velocity "
        "in m/s, depth in mm)\n"
        "  --experiment CSV      a per-shot table (velocity, depth, perforated[, projectile]) or a summary table\n"
        "                        (projectile, perforation_velocity_m_s, max_depth_without_perforation_mm); see "
        "README.md\n"
        "  --projectile NAME     the projectile's rows (a summary table's row)\n"
        "  --fit linear|quadratic  simulated depth at the experiment's velocities: linear between swept stops "
        "(default)\n"
        "                        or the least-squares depth = a + b v + c v^2 over them\n"
        "  --out FILE.csv        the comparison (default compare.csv beside the plot, else beside SWEEP.csv)\n"
        "  --plot FILE.png       the figure (scripts/plot-compare; /usr/bin/python3 with matplotlib, or "
        "$CRATER_PYTHON)\n"
        "  --formula LIST        formula curves in the figure: ndrc, forrestal, lichen (comma-separated), with:\n") +
    kFormulaOptionsHelp;

int usage(const std::string& why) {
  std::fprintf(stderr, "crater compare: %s\nusage: crater %s\n", why.c_str(), kUsage.c_str());
  return kExitUsage;
}

std::string fmt(const std::optional<double>& v, const char* f = "%.4g") {
  if (!v) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, *v);
  return buf;
}

bool write_file(const std::string& path, const std::string& text) {
  std::error_code ec;
  if (const auto dir = fs::path(path).parent_path(); !dir.empty()) fs::create_directories(dir, ec);
  std::ofstream f(path);
  f << text;
  f.close();
  if (!f) std::fprintf(stderr, "crater compare: cannot write %s\n", path.c_str());
  return static_cast<bool>(f);
}

int run(const std::vector<std::string>& args) {
  std::string sweep_path, experiment_path, projectile, out_csv, plot, formulas;
  an::DepthFit fit = an::DepthFit::Linear;
  FormulaOptions fo;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string v, error;
    if (take_value(args, i, "--experiment", v, error)) experiment_path = v;
    else if (take_value(args, i, "--projectile", v, error)) projectile = v;
    else if (take_value(args, i, "--out", v, error)) out_csv = v;
    else if (take_value(args, i, "--plot", v, error)) plot = v;
    else if (take_value(args, i, "--formula", v, error)) formulas = v;
    else if (take_value(args, i, "--fit", v, error)) {
      if (v == "linear") fit = an::DepthFit::Linear;
      else if (v == "quadratic") fit = an::DepthFit::Quadratic;
      else if (error.empty()) error = "--fit " + v + ": expected linear or quadratic";
    } else if (take_formula_option(args, i, fo, error)) {
    } else if (!args[i].empty() && args[i][0] == '-') {
      error = "unknown option '" + args[i] + "'";
    } else if (sweep_path.empty()) {
      sweep_path = args[i];
    } else {
      error = "one sweep file only ('" + sweep_path + "' and '" + args[i] + "')";
    }
    if (!error.empty()) return usage(error);
  }
  if (sweep_path.empty()) return usage("which sweep? (the CSV file `crater sweep` wrote)");
  if (experiment_path.empty()) return usage("--experiment CSV is required");
  bool want_ndrc = false, want_forrestal = false, want_lichen = false;
  an::Impact im;
  if (!formulas.empty()) {
    std::size_t start = 0;
    for (;;) {
      const auto comma = formulas.find(',', start);
      const std::string name = formulas.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      if (name == "ndrc") want_ndrc = true;
      else if (name == "forrestal") want_forrestal = true;
      else if (name == "lichen" || name == "li-chen") want_lichen = true;
      else if (name == "all") want_ndrc = want_forrestal = want_lichen = true;
      else return usage("--formula: unknown formula '" + name + "' (ndrc, forrestal, lichen)");
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (const auto why = make_impact(fo, im); !why.empty()) return usage("--formula: " + why);
  } else if (fo.any) {
    return usage("the projectile and target options are for --formula curves; name the formulas");
  }

  an::SweepTable sweep;
  an::ExperimentTable ex;
  try {
    sweep = an::read_sweep_table(sweep_path);
    ex = an::select_projectile(an::read_experiment_table(experiment_path), projectile);
  } catch (const an::TableError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitDeckError;
  }
  const an::Comparison c = an::compare(sweep, ex, fit);

  std::printf("sweep: %s (%zu runs with a depth, %zu without)\n", sweep_path.c_str(), sweep.runs.size(),
              sweep.failed.size());
  for (const auto& line : sweep.comments) std::printf("  # %s\n", line.c_str());
  if (ex.kind == an::ExperimentTable::Kind::Summary)
    std::printf("experiment: %s, summary row '%s' (line %d)\n", experiment_path.c_str(),
                ex.summaries.front().projectile.c_str(), ex.summaries.front().line);
  else
    std::printf("experiment: %s, %zu shots%s%s\n", experiment_path.c_str(), ex.shots.size(),
                projectile.empty() ? "" : " of ", projectile.c_str());
  std::printf("ballistic limit: simulated bracket [highest stop, lowest perforation] = [%s, %s] m/s; experiment %s m/s "
              "from %s\n",
              fmt(c.highest_stop).c_str(), fmt(c.lowest_perforation).c_str(), fmt(c.experiment_limit).c_str(),
              c.experiment_limit_from.c_str());
  if (ex.kind == an::ExperimentTable::Kind::Shots)
    std::printf("depth at each experimental stop: %s\n",
                fit == an::DepthFit::Linear
                    ? "linear interpolation between the two swept runs around it that did not perforate"
                    : "the least-squares quadratic depth = a + b v + c v^2 over the swept runs that did not perforate");
  if (c.quadratic)
    std::printf("  quadratic: a = %.6g mm, b = %.6g mm/(m/s), c = %.6g mm/(m/s)^2\n", c.quadratic->a, c.quadratic->b,
                c.quadratic->c);
  std::printf("\n%-16s %9s %10s %10s %5s %10s %8s  %s\n", "quantity", "V m/s", "simulated", "experiment", "unit",
              "sim-exp", "rel", "note");
  for (const auto& r : c.rows) {
    const auto rel = r.relative();
    std::printf("%-16s %9s %10s %10s %5s %10s %8s  %s\n", r.quantity.c_str(), fmt(r.velocity).c_str(),
                fmt(r.simulated).c_str(), fmt(r.experiment).c_str(), r.unit.c_str(), fmt(r.difference(), "%+.4g").c_str(),
                rel ? fmt(*rel * 100, "%+.1f%%").c_str() : "-", r.note.c_str());
  }
  for (const auto& n : c.notes) std::printf("note: %s\n", n.c_str());

  if (out_csv.empty())
    out_csv = ((plot.empty() ? fs::path(sweep_path).parent_path() : fs::path(plot).parent_path()) / "compare.csv").string();
  if (!write_file(out_csv, an::comparison_csv(c))) return kExitDeckError;
  std::printf("\nwrote %s\n", out_csv.c_str());
  if (plot.empty()) return kExitOk;

  const fs::path dir = fs::path(out_csv).parent_path();
  const std::string points = (dir / "compare_experiment.csv").string();
  if (!write_file(points, an::experiment_points_csv(ex))) return kExitDeckError;
  std::vector<std::string> pargs = {"--out", plot, "--sweep", sweep_path, "--experiment", points};
  if (want_ndrc || want_forrestal || want_lichen) {
    // The curves over the swept velocities, 200 points.
    double lo = 0, hi = 0;
    for (const auto& r : sweep.runs) lo = lo == 0 ? r.velocity : std::min(lo, r.velocity), hi = std::max(hi, r.velocity);
    for (const auto& s : ex.shots) lo = std::min(lo, s.velocity), hi = std::max(hi, s.velocity);
    lo = std::max(lo, 1.0);
    std::string t = "# " + describe_impact(im) + "\nvelocity_m_s";
    if (want_ndrc) t += ",ndrc";
    if (want_forrestal) t += ",forrestal";
    if (want_lichen) t += ",lichen";
    t += "\n";
    char buf[64];
    for (int k = 0; k <= 200; ++k) {
      const double v = lo + (hi - lo) * k / 200.0;
      std::snprintf(buf, sizeof buf, "%.8g", v);
      t += buf;
      auto add = [&](const an::FormulaResult& r) {
        if (r.valid) std::snprintf(buf, sizeof buf, ",%.8g", r.depth_mm);
        else std::snprintf(buf, sizeof buf, ",");
        t += buf;
      };
      if (want_ndrc) add(an::ndrc(im, v));
      if (want_forrestal) add(an::forrestal(im, v));
      if (want_lichen) add(an::li_chen(im, v));
      t += "\n";
    }
    const std::string curves = (dir / "compare_formulas.csv").string();
    if (!write_file(curves, t)) return kExitDeckError;
    pargs.insert(pargs.end(), {"--formulas", curves});
    std::printf("wrote %s\n", curves.c_str());
  }
  std::printf("wrote %s\n", points.c_str());
  const std::string why = run_python_plot("plot-compare", pargs, plot);
  if (why.empty()) std::printf("wrote %s\n", plot.c_str());
  else std::printf("plot not written: %s\n", why.c_str());
  return kExitOk;
}

}  // namespace

CRATER_COMMAND("compare", "a velocity sweep against an experiment table (ballistic limit, depths), with a figure", kUsage,
               run)

}  // namespace crater::app
