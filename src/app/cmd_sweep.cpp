// `crater sweep DECK --param NAME=LO:HI:STEP [--set NAME=VALUE]... [--jobs N] [--threads T]
// [-o DIR]` and `--ballistic-limit LO:HI --resolution DV`: one `crater run` per value of a deck
// parameter (a child process each, up to N at once, each in DIR/NAME_VALUE), collected into
// DIR/sweep.csv with the fits and a figure. Started again on the same DIR it skips finished
// runs and continues stopped ones from their restart.h5, so a campaign can be interrupted
// (Ctrl-C stops every run with a restart) and taken up again.
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include "analysis/compare.hpp"
#include "analysis/sweep.hpp"
#include "app/command.hpp"
#include "app/python_plot.hpp"
#include "deck/fortran_number.hpp"
#include "deck/reader.hpp"
#include "deck/number_text.hpp"

namespace crater::app {
namespace {

namespace fs = std::filesystem;
using analysis::SweepRow;

constexpr const char* kUsage =
    "sweep DECK --param NAME=LO:HI:STEP [--set NAME=VALUE]... [--jobs N] [--threads T] [-o DIR]\n"
    "       sweep DECK --param NAME --ballistic-limit LO:HI --resolution DV [...]\n"
    "  one `crater run` per value of the deck parameter NAME (the impact velocity), up to N at a time (default 1),\n"
    "  each with T threads (default 1) in DIR/NAME_VALUE (DIR default sweep); DIR/sweep.csv collects them and\n"
    "  DIR/sweep.png draws them. --ballistic-limit: runs LO and HI, then N velocities at a time inside the bracket\n"
    "  between the highest stop and the lowest perforation until it is narrower than DV. Run again on the same DIR\n"
    "  to continue: finished runs are kept, stopped ones continue from their restart.h5";

std::atomic<int> g_stop{0};
void on_signal(int) { g_stop = 1; }

int usage(const std::string& why) {
  std::fprintf(stderr, "crater sweep: %s\nusage: crater %s\n", why.c_str(), kUsage);
  return kExitUsage;
}

struct Plan {
  std::string deck, dir = "sweep", name;
  std::vector<std::pair<std::string, std::string>> sets;
  int jobs = 1, threads = 1;
};

// Runs `values` (those not finished yet), up to plan.jobs at once. Returns false when a run
// failed on its deck or command line (every other value would fail alike) or on a signal.
bool run_all(const Plan& plan, const std::vector<double>& values, std::map<double, SweepRow>& rows, std::string& why) {
  std::deque<double> queue;
  for (double v : values) {
    const std::string folder = (fs::path(plan.dir) / analysis::run_folder_name(plan.name, v)).string();
    SweepRow r = analysis::read_run(folder, v);
    if (r.finished) rows[v] = r;
    else queue.push_back(v);
  }
  std::map<pid_t, double> running;
  bool ok = true;
  while ((!queue.empty() && ok && !g_stop) || !running.empty()) {
    while (!queue.empty() && ok && !g_stop && static_cast<int>(running.size()) < plan.jobs) {
      const double v = queue.front();
      queue.pop_front();
      const std::string folder = (fs::path(plan.dir) / analysis::run_folder_name(plan.name, v)).string();
      fs::create_directories(folder);
      const std::string value = deck::g_text(v, 10);
      std::vector<std::string> args = {"crater", "run", plan.deck, "-o", folder, "--quiet", "--threads", std::to_string(plan.threads),
                                       "--set", plan.name + "=" + value};
      for (const auto& [k, x] : plan.sets) args.insert(args.end(), {"--set", k + "=" + x});
      const bool resume = fs::exists(fs::path(folder) / "restart.h5") && fs::exists(fs::path(folder) / "result.json");
      if (resume) args.insert(args.end(), {"--restart", (fs::path(folder) / "restart.h5").string()});
      std::printf("%s %s = %s in %s\n", resume ? "continuing" : "running", plan.name.c_str(), value.c_str(), folder.c_str());
      std::fflush(stdout);
      const pid_t pid = fork();
      if (pid == 0) {
        const std::string out = folder + "/run.out";
        std::FILE* f = std::freopen(out.c_str(), "w", stdout);
        if (f) dup2(fileno(stdout), fileno(stderr));
        std::vector<char*> argv;
        for (auto& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        execv("/proc/self/exe", argv.data());
        _exit(127);
      }
      if (pid < 0) {
        why = "cannot start a run (fork failed)";
        return false;
      }
      running[pid] = v;
    }
    int status = 0;
    const pid_t done = waitpid(-1, &status, 0);
    if (done < 0) {
      if (errno == EINTR) continue;
      break;
    }
    const auto it = running.find(done);
    if (it == running.end()) continue;
    const double v = it->second;
    running.erase(it);
    const std::string folder = (fs::path(plan.dir) / analysis::run_folder_name(plan.name, v)).string();
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    rows[v] = analysis::read_run(folder, v);
    std::printf("  %s = %.10g: exit %d, %s\n", plan.name.c_str(), v, code,
                rows[v].finished ? rows[v].termination.c_str() : "not finished");
    std::fflush(stdout);
    if (code == kExitDeckError || code == kExitUsage || code == 127) {
      std::ifstream in(folder + "/run.out");
      std::string line, last;
      while (std::getline(in, line)) last += line + "\n";
      why = "the run of " + plan.name + " = " + std::to_string(v) + " failed (exit " + std::to_string(code) + "):\n" + last;
      ok = false;
    }
  }
  if (g_stop && why.empty()) why = "stopped on request: run the same command again to continue";
  return ok && !g_stop;
}

int run(const std::vector<std::string>& args) {
  if (args.empty()) return usage("which deck?");
  Plan plan;
  std::string param_text, limit_text, resolution_text;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    std::string err;
    if (a == "--set" || a.rfind("--set=", 0) == 0) {
      if (!take_set_option(args, i, plan.sets, err)) return usage(err);
    } else if ((a == "--param" || a == "--jobs" || a == "--threads" || a == "-o" || a == "--ballistic-limit" ||
                a == "--resolution") && i + 1 < args.size()) {
      const std::string v = args[++i];
      if (a == "--param") param_text = v;
      else if (a == "-o") plan.dir = v;
      else if (a == "--ballistic-limit") limit_text = v;
      else if (a == "--resolution") resolution_text = v;
      else {
        const auto n = deck::parse_integer(deck::trim(v));
        if (!n || *n < 1 || *n > 256) return usage(a + " " + v + ": needs a whole number from 1 to 256");
        (a == "--jobs" ? plan.jobs : plan.threads) = static_cast<int>(*n);
      }
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option '" + a + "' (or it needs a value)");
    } else if (plan.deck.empty()) {
      plan.deck = a;
    } else {
      return usage("one deck at a time");
    }
  }
  if (plan.deck.empty()) return usage("which deck?");
  if (!fs::exists(plan.deck)) return usage("no deck '" + plan.deck + "'");
  if (param_text.empty()) return usage("--param NAME=LO:HI:STEP is required");
  const std::string deck_as_given = plan.deck;  // the table names it so (a committed table names no machine's path)
  plan.deck = fs::absolute(plan.deck).string();
  analysis::SweepParam param;
  double lo = 0, hi = 0, resolution = 0;
  const bool bisect = !limit_text.empty();
  try {
    if (bisect) {
      param.name = param_text.substr(0, param_text.find('='));
      const auto range = analysis::parse_sweep_param(param.name + "=" + limit_text + ":1");
      lo = range.lo, hi = range.hi;
      const auto r = deck::parse_fortran_real(deck::trim(resolution_text));
      if (!r || !(*r > 0)) return usage("--ballistic-limit needs --resolution DV > 0");
      resolution = *r;
      if (!(hi > lo)) return usage("--ballistic-limit LO:HI needs HI > LO");
    } else {
      param = analysis::parse_sweep_param(param_text);
    }
  } catch (const std::invalid_argument& e) {
    return usage(e.what());
  }
  plan.name = param.name;
  for (const auto& [k, v] : plan.sets)
    if (k == plan.name) return usage("--set " + k + " is the swept parameter");
  // Read once here: a deck error (or a NAME the deck does not define) is reported once, and
  // meshes the deck names by their cache names are made before the runs start side by side.
  {
    deck::Overrides o = plan.sets;
    o.emplace_back(plan.name, deck::g_text(bisect ? lo : param.lo, 10));
    const auto d = deck::read_deck(plan.deck, o);
    std::fputs(d->diag.format_all().c_str(), stderr);
    if (!d->ok()) {
      std::fprintf(stderr, "%s: %zu error(s); the sweep was not run\n", plan.deck.c_str(), d->diag.error_count());
      return kExitDeckError;
    }
  }
  fs::create_directories(plan.dir);
  g_stop = 0;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  std::map<double, SweepRow> rows;
  std::string why;
  bool ok = true;
  std::vector<std::string> comments = {"crater sweep of " + deck_as_given + " over " + plan.name};
  if (!bisect) {
    ok = run_all(plan, param.values(), rows, why);
  } else {
    ok = run_all(plan, {lo, hi}, rows, why);
    std::set<double> attempted = {lo, hi};
    while (ok) {
      double b_lo = -INFINITY, b_hi = INFINITY;
      for (const auto& [v, r] : rows) {
        if (!r.finished) continue;
        if (r.perforated) b_hi = std::min(b_hi, v);
        else b_lo = std::max(b_lo, v);
      }
      if (!std::isfinite(b_hi) || !std::isfinite(b_lo) || b_lo > b_hi) {
        why = !std::isfinite(b_hi) ? "no perforation up to HI: the ballistic limit is above the range"
              : !std::isfinite(b_lo) ? "perforated at LO: the ballistic limit is below the range"
                                     : "a stop above a perforation: the runs do not bracket one limit";
        comments.push_back("ballistic limit: " + why);
        break;
      }
      const auto next = analysis::bisection_points(b_lo, b_hi, resolution, plan.jobs);
      char line[160];
      std::snprintf(line, sizeof line, "ballistic limit between %.10g (stopped) and %.10g (perforated)", b_lo, b_hi);
      if (next.empty()) {
        comments.push_back(line);
        break;
      }
      // A run inside the bracket that failed leaves the bracket as it was, and the same
      // velocities would come back: run each once per sweep, and say which failed.
      std::string failed;
      for (double v : next) {
        const auto it = rows.find(v);
        if (it != rows.end() && attempted.count(v) && !it->second.finished)
          failed += (failed.empty() ? "" : ", ") + plan.name + " = " + deck::g_text(v, 10) + " (" +
                    (it->second.termination.empty() ? "no result" : it->second.termination) + ")";
      }
      if (!failed.empty()) {
        comments.push_back(std::string(line) + "; not narrowed further: " + failed + " failed");
        why = "the bisection cannot go on: " + failed + " failed (see its crater.log)";
        ok = false;
        break;
      }
      attempted.insert(next.begin(), next.end());
      ok = run_all(plan, next, rows, why);
    }
  }
  // The table, the fits, the figure.
  std::vector<SweepRow> table;
  std::vector<double> sv, sd, pv, pr;
  double top_stop = -INFINITY;
  for (const auto& [v, r] : rows) {
    table.push_back(r);
    if (!r.finished || !std::isfinite(r.depth)) continue;
    if (r.perforated) pv.push_back(v), pr.push_back(r.residual_velocity);
    else sv.push_back(v), sd.push_back(r.depth), top_stop = std::max(top_stop, v);
  }
  if (const auto q = analysis::fit_quadratic(sv, sd)) {
    char line[200];
    std::snprintf(line, sizeof line, "quadratic fit below perforation: depth = %.6g + %.6g v + %.6g v^2 (%zu runs)", q->a, q->b,
                  q->c, sv.size());
    comments.push_back(line);
  }
  if (const auto lj = analysis::fit_lambert_jonas(pv, pr, std::isfinite(top_stop) ? top_stop : 0)) {
    char line[200];
    std::snprintf(line, sizeof line, "Lambert-Jonas fit: v_r = %.6g (v^%.4g - %.6g^%.4g)^(1/%.4g), rms %.3g (%zu runs)", lj->a,
                  lj->p, lj->v_bl, lj->p, lj->p, lj->rms, pv.size());
    comments.push_back(line);
  }
  const std::string csv = (fs::path(plan.dir) / "sweep.csv").string();
  try {
    analysis::write_sweep_csv(csv, comments, table);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "crater sweep: %s\n", e.what());
    return kExitDeckError;
  }
  for (std::size_t k = 1; k < comments.size(); ++k) std::printf("%s\n", comments[k].c_str());
  std::printf("%s: %zu run(s)\n", csv.c_str(), table.size());
  const std::string png = (fs::path(plan.dir) / "sweep.png").string();
  const std::string plot = run_python_plot("plot-sweep", {csv, png}, png);
  std::printf("%s\n", plot.empty() ? (png + " written").c_str() : ("plot not written: " + plot).c_str());
  if (!why.empty()) std::fprintf(stderr, "crater sweep: %s\n", why.c_str());
  if (g_stop) return 5;
  return ok ? kExitOk : kExitDeckError;
}

}  // namespace

CRATER_COMMAND("sweep", "run a deck over a range of one parameter (the impact velocity), or bisect for the ballistic limit",
               kUsage, run)

}  // namespace crater::app
