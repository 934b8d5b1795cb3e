// `crater check DECK [--set NAME=VALUE]...`: read and validate a deck without running it, and
// print what LS-DYNA's d3hsp tells a user first.
#include <cstdio>
#include <string>

#include "app/command.hpp"
#include "deck/keyword.hpp"
#include "deck/reader.hpp"
#include "materials/material_type.hpp"
#include "model/summary.hpp"

namespace crater::app {
namespace {

const char* type_name(deck::ParamType t) {
  switch (t) {
    case deck::ParamType::Real: return "R";
    case deck::ParamType::Integer: return "I";
    default: return "C";
  }
}

void print_report(const deck::DeckResult& r) {
  const auto& m = r.model;
  std::printf("deck      %s (%zu file%s)\n", r.path.c_str(), r.files.size(), r.files.size() == 1 ? "" : "s");
  if (!m.title.empty()) std::printf("title     %s\n", m.title.c_str());

  std::printf("\nparameters in force:\n");
  const auto params = r.params.in_order();
  if (params.empty()) std::printf("  (none)\n");
  for (const auto* p : params) {
    char value[64];
    std::snprintf(value, sizeof value, "%.10g", p->value);
    const std::string origin = p->overridden ? "(--set)" : p->expression.empty() ? "" : "= " + p->expression;
    std::printf("  %-3s %-12s = %-16s %s  [%s]\n", type_name(p->type), p->name.c_str(),
                p->type == deck::ParamType::Character ? p->text.c_str() : value, origin.c_str(),
                r.files.where(p->loc).c_str());
  }

  const auto s = model::summarize(m);
  std::printf("\ncounts:\n  nodes %zu, solid elements %zu, SPH particles %zu, parts %zu\n", m.nodes.size(),
              m.hexes.size(), m.particles.size(), m.parts.size());
  std::printf("\nparts:\n  %6s  %-20s %-16s %-28s %4s %4s %8s %9s %9s %13s  %s\n", "PID", "title", "section", "material",
              "EOS", "HG", "nodes", "elements", "particles", "mass", "centre of mass");
  for (const auto& ps : s.parts) {
    const auto& p = m.parts[static_cast<std::size_t>(ps.part)];
    const auto& mat = m.materials[static_cast<std::size_t>(p.material)];
    // A part's section is a *SECTION_SOLID or a *SECTION_SPH (resolve gives it exactly one).
    const std::string section =
        p.is_sph() ? std::to_string(m.sph_sections[static_cast<std::size_t>(p.sph_section)].id) + " (SPH)"
                   : std::to_string(m.sections[static_cast<std::size_t>(p.section)].id) + " (ELFORM " +
                         std::to_string(m.sections[static_cast<std::size_t>(p.section)].elform) + ")";
    const std::string material = std::to_string(mat.id) + " (" + mat.type->keyword + ")";
    std::printf("  %6lld  %-20.20s %-16s %-28s %4lld %4lld %8zu %9zu %9zu %13.6g  (%.6g, %.6g, %.6g)\n",
                static_cast<long long>(p.id), p.title.c_str(), section.c_str(), material.c_str(),
                static_cast<long long>(p.eosid), static_cast<long long>(p.hgid), ps.nodes, ps.hexes, ps.particles,
                ps.mass, ps.centre[0], ps.centre[1], ps.centre[2]);
  }
  std::printf("  total mass %.6g, centre of mass (%.6g, %.6g, %.6g)\n", s.mass, s.centre[0], s.centre[1], s.centre[2]);

  if (s.smallest.element != model::kNone) {
    const auto e = static_cast<std::size_t>(s.smallest.element);
    std::printf("\nsmallest element time step: %.6g (length %.6g / wave speed %.6g); x TSSFAC %.3g = %.6g\n",
                s.smallest.dt, s.smallest.length, s.smallest.wave_speed, m.timestep.tssfac,
                s.smallest.dt * m.timestep.tssfac);
    std::printf("  at element %lld, part %lld, centre (%.6g, %.6g, %.6g)\n", static_cast<long long>(m.hexes.id[e]),
                static_cast<long long>(m.hexes.part_id[e]), s.smallest.where[0], s.smallest.where[1], s.smallest.where[2]);
  }
  if (s.smallest_particle.element != model::kNone) {
    const auto k = static_cast<std::size_t>(s.smallest_particle.element);
    const auto& sp = s.smallest_particle;
    std::printf("\nsmallest particle time step at rest: %.6g (h %.6g / wave speed %.6g); x TSSFAC %.3g = %.6g\n", sp.dt,
                sp.length, sp.wave_speed, m.timestep.tssfac, sp.dt * m.timestep.tssfac);
    std::printf("  at particle %lld, part %lld, (%.6g, %.6g, %.6g)\n", static_cast<long long>(m.particles.node_id[k]),
                static_cast<long long>(m.particles.part_id[k]), sp.where[0], sp.where[1], sp.where[2]);
  }

  std::printf("\nkeywords read:\n");
  for (const auto& [name, use] : r.report.keywords)
    std::printf("  *%-36s %4d block%s %8ld card%s  first at %s\n", name.c_str(), use.blocks, use.blocks == 1 ? " " : "s",
                use.cards, use.cards == 1 ? " " : "s", r.files.where(use.first).c_str());

  std::printf("\nread, no effect:\n");
  if (r.report.no_effect.empty()) std::printf("  (none)\n");
  for (const auto& u : r.report.no_effect)
    std::printf("  *%s %s = %s at %s%s: %s\n", u.keyword.c_str(), u.field.c_str(), u.value.c_str(),
                r.files.where(u.first).c_str(), u.count > 1 ? (" (" + std::to_string(u.count) + " cards)").c_str() : "",
                u.note.c_str());
}

int run(const std::vector<std::string>& args) {
  deck::Overrides overrides;
  std::string path;
  for (std::size_t i = 0; i < args.size(); ++i) {
    std::string err;
    if (args[i] == "--set" || args[i].rfind("--set=", 0) == 0) {
      if (!take_set_option(args, i, overrides, err)) {
        std::fprintf(stderr, "crater check: %s\n", err.c_str());
        return kExitUsage;
      }
    } else if (!args[i].empty() && args[i][0] == '-') {
      std::fprintf(stderr, "crater check: unknown option '%s'\n", args[i].c_str());
      return kExitUsage;
    } else if (path.empty()) {
      path = args[i];
    } else {
      std::fprintf(stderr, "crater check: one deck at a time ('%s' and '%s')\n", path.c_str(), args[i].c_str());
      return kExitUsage;
    }
  }
  if (path.empty()) {
    std::fprintf(stderr, "usage: crater check DECK [--set NAME=VALUE]...\n");
    return kExitUsage;
  }
  auto r = deck::read_deck(path, overrides);
  std::fputs(r->diag.format_all().c_str(), stderr);
  if (!r->ok()) {
    std::fprintf(stderr, "%s: %zu error%s; the deck was not accepted\n", path.c_str(), r->diag.error_count(),
                 r->diag.error_count() == 1 ? "" : "s");
    return kExitDeckError;
  }
  print_report(*r);
  std::printf("\n%s: deck accepted\n", path.c_str());
  return kExitOk;
}

}  // namespace

CRATER_COMMAND("check", "read and validate a deck; print counts, parts, masses, the smallest time step",
               "check DECK [--set NAME=VALUE]...", run)

}  // namespace crater::app
