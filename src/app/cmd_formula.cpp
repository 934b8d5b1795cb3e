// `crater formula ndrc|forrestal|lichen|all ... --velocity V|LO:HI:STEP [--thickness MM] [--csv FILE]`:
// depths of penetration of a rigid projectile into concrete from the empirical formulas
// (analysis/penetration_formulas.hpp), a row per velocity, with the branch of each formula.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "analysis/penetration_formulas.hpp"
#include "app/command.hpp"
#include "app/formula_options.hpp"

namespace crater::app {
namespace {

namespace an = analysis;

const std::string kUsage = std::string(
                               "formula ndrc|forrestal|lichen|all[,...] --mass KG --diameter MM [--nose SHAPE] "
                               "[--crh C] --fc MPA --density KG/M3 --velocity M/S|LO:HI:STEP [--thickness MM] "
                               "[--csv FILE]\n"
                               "  depth of penetration of a rigid projectile into a concrete target: modified NDRC "
                               "(Kennedy 1976), Forrestal et al. 1994, Li & Chen 2003\n") +
                           kFormulaOptionsHelp +
                           "  --velocity V          impact velocity (m/s), or LO:HI:STEP for a table from LO to HI\n"
                           "  --thickness MM        target thickness: NDRC's perforation and scabbing limits against it\n"
                           "  --csv FILE            write the table as CSV";

int usage(const std::string& why) {
  std::fprintf(stderr, "crater formula: %s\nusage: crater %s\n", why.c_str(), kUsage.c_str());
  return kExitUsage;
}

struct Which {
  bool ndrc = false, forrestal = false, lichen = false;
};

std::optional<Which> parse_which(const std::string& text) {
  Which w;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto comma = text.find(',', start);
    const std::string name = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (name == "ndrc") w.ndrc = true;
    else if (name == "forrestal") w.forrestal = true;
    else if (name == "lichen" || name == "li-chen") w.lichen = true;
    else if (name == "all") w.ndrc = w.forrestal = w.lichen = true;
    else return std::nullopt;
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return w;
}

// "V" or "LO:HI:STEP" (HI included when the steps land on it to 1e-9 of a step).
std::optional<std::vector<double>> parse_velocities(const std::string& text, std::string& error) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (;;) {
    const auto colon = text.find(':', start);
    parts.push_back(text.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
    if (colon == std::string::npos) break;
    start = colon + 1;
  }
  if (parts.size() != 1 && parts.size() != 3) {
    error = "--velocity " + text + ": expected V or LO:HI:STEP";
    return std::nullopt;
  }
  std::vector<double> nums;
  for (const auto& p : parts) {
    const auto v = option_number("--velocity", p, error);
    if (!v) {
      error = "--velocity " + text + ": '" + p + "' is not a number";
      return std::nullopt;
    }
    nums.push_back(*v);
  }
  if (nums.size() == 1) {
    if (!(nums[0] > 0)) {
      error = "--velocity must be > 0 m/s";
      return std::nullopt;
    }
    return std::vector<double>{nums[0]};
  }
  const double lo = nums[0], hi = nums[1], step = nums[2];
  if (!(lo > 0) || !(hi >= lo) || !(step > 0)) {
    error = "--velocity " + text + ": need 0 < LO <= HI and STEP > 0";
    return std::nullopt;
  }
  const double n = std::floor((hi - lo) / step + 1e-9);
  if (n > 100000) {
    error = "--velocity " + text + ": more than 100000 rows";
    return std::nullopt;
  }
  std::vector<double> out;
  for (int k = 0; k <= static_cast<int>(n); ++k) out.push_back(lo + k * step);
  return out;
}

int run(const std::vector<std::string>& args) {
  if (args.empty()) return usage("which formula? (ndrc, forrestal, lichen or all)");
  const auto which = parse_which(args[0]);
  if (!which) return usage("unknown formula '" + args[0] + "' (ndrc, forrestal, lichen or all)");
  FormulaOptions fo;
  std::optional<std::vector<double>> velocities;
  std::optional<double> thickness;
  std::string csv;
  for (std::size_t i = 1; i < args.size(); ++i) {
    std::string v, error;
    if (take_formula_option(args, i, fo, error)) {
    } else if (take_value(args, i, "--velocity", v, error)) {
      if (error.empty()) velocities = parse_velocities(v, error);
    } else if (take_value(args, i, "--thickness", v, error)) {
      if (error.empty() && (thickness = option_number("--thickness", v, error)) && !(*thickness > 0))
        error = "--thickness must be > 0 mm";
    } else if (take_value(args, i, "--csv", v, error)) {
      csv = v;
    } else {
      error = "unknown option '" + args[i] + "'";
    }
    if (!error.empty()) return usage(error);
  }
  an::Impact im;
  if (const auto why = make_impact(fo, im); !why.empty()) return usage(why);
  if (!velocities) return usage("--velocity is required (m/s, or LO:HI:STEP)");
  if (thickness && !which->ndrc) return usage("--thickness is for the NDRC perforation and scabbing limits (formula ndrc)");

  std::printf("%s\n", describe_impact(im).c_str());
  if (thickness) std::printf("target thickness %g mm (NDRC perforation limit e and scabbing limit hs)\n", *thickness);
  std::printf("\n%10s", "V m/s");
  if (which->ndrc) std::printf(" | %9s %7s %6s %-7s", "NDRC mm", "x/d", "G", "branch");
  if (which->ndrc && thickness) std::printf(" %9s %9s %-11s", "e mm", "hs mm", "verdict");
  if (which->forrestal) std::printf(" | %9s %7s %-7s", "Forr. mm", "P/d", "branch");
  if (which->lichen) std::printf(" | %9s %7s %-7s", "LiChen mm", "X/d", "branch");
  std::printf("\n");

  std::string table = "velocity_m_s";
  if (which->ndrc) table += ",ndrc_depth_mm,ndrc_x_over_d,ndrc_g,ndrc_branch";
  if (which->ndrc && thickness) table += ",ndrc_perforation_mm,ndrc_scabbing_mm,ndrc_perforates,ndrc_scabs";
  if (which->forrestal) table += ",forrestal_depth_mm,forrestal_x_over_d,forrestal_branch";
  if (which->lichen) table += ",lichen_depth_mm,lichen_x_over_d,lichen_branch";
  table += "\n";
  std::vector<std::string> notes;
  auto note = [&](const std::string& who, const std::string& what) {
    const std::string n = who + ": " + what;
    for (const auto& e : notes)
      if (e == n) return;
    notes.push_back(n);
  };
  char buf[256];
  for (const double vel : *velocities) {
    std::printf("%10.4g", vel);
    std::snprintf(buf, sizeof buf, "%.10g", vel);
    table += buf;
    if (which->ndrc) {
      const auto r = an::ndrc(im, vel, thickness);
      std::printf(" | %9.4g %7.4g %6.3g %-7s", r.depth_mm, r.x_over_d, r.g, r.branch.c_str());
      std::snprintf(buf, sizeof buf, ",%.10g,%.10g,%.10g,%s", r.depth_mm, r.x_over_d, r.g, r.branch.c_str());
      table += buf;
      if (thickness) {
        const char* verdict = r.perforates ? "perforates" : r.scabs ? "scabs" : "holds";
        std::printf(" %9.4g %9.4g %-11s", *r.perforation_mm, *r.scabbing_mm, verdict);
        std::snprintf(buf, sizeof buf, ",%.10g,%.10g,%d,%d", *r.perforation_mm, *r.scabbing_mm, r.perforates ? 1 : 0,
                      r.scabs ? 1 : 0);
        table += buf;
      }
      if (!r.note.empty()) note("NDRC", r.note);
    }
    const auto cavity = [&](const an::FormulaResult& r, const char* who) {
      if (!r.valid) {
        std::printf(" | %9s %7s %-7s", "-", "-", "n/a");
        table += ",,,n/a";
        note(who, r.why);
        return;
      }
      std::printf(" | %9.4g %7.4g %-7s", r.depth_mm, r.x_over_d, r.branch.c_str());
      std::snprintf(buf, sizeof buf, ",%.10g,%.10g,%s", r.depth_mm, r.x_over_d, r.branch.c_str());
      table += buf;
      if (!r.note.empty()) note(who, r.note);
    };
    if (which->forrestal) cavity(an::forrestal(im, vel), "Forrestal");
    if (which->lichen) cavity(an::li_chen(im, vel), "Li-Chen");
    std::printf("\n");
    table += "\n";
  }
  std::printf("\n");
  if (which->ndrc) std::printf("NDRC branches: x/d = 2 sqrt(G) (x/d<=2) or G + 1 (x/d>2)\n");
  if (which->forrestal || which->lichen)
    std::printf("%s branches: the projectile stops in the crater (crater; its depth is %s) or bores a tunnel beyond "
                "it (tunnel)\n",
                which->forrestal && which->lichen ? "Forrestal and Li-Chen" : which->forrestal ? "Forrestal" : "Li-Chen",
                which->forrestal && which->lichen ? "2d for Forrestal, k d for Li-Chen"
                : which->forrestal                ? "2d"
                                                  : "k d");
  if (which->ndrc && thickness)
    std::printf("verdict: perforates if the thickness is below e, scabs if below hs, else holds\n");
  for (const auto& n : notes) std::printf("note: %s\n", n.c_str());
  if (!csv.empty()) {
    std::ofstream f(csv);
    f << "# crater formula: " << describe_impact(im) << "\n" << table;
    f.close();
    if (!f) {
      std::fprintf(stderr, "crater formula: cannot write %s\n", csv.c_str());
      return kExitDeckError;
    }
    std::printf("wrote %s\n", csv.c_str());
  }
  return kExitOk;
}

}  // namespace

CRATER_COMMAND("formula", "depth of penetration into concrete from the NDRC, Forrestal and Li-Chen formulas",
               kUsage, run)

}  // namespace crater::app
