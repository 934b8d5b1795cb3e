// CSV tables and the experiment tables of `crater compare` (experiment_table.hpp).
#include "analysis/experiment_table.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>

#include "deck/fortran_number.hpp"

namespace crater::analysis {
namespace {

std::string trimmed(const std::string& s) { return std::string(deck::trim(s)); }

std::string key(const std::string& s) {
  std::string k = trimmed(s);
  for (char& c : k) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return k;
}

// Splits one CSV line: commas, "..." quoting with "" for a quote. false on an unclosed quote.
bool split(const std::string& line, std::vector<std::string>& out) {
  out.clear();
  std::string cur;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') cur += '"', ++i;
      else if (c == '"') quoted = false;
      else cur += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return !quoted;
}

}  // namespace

std::optional<std::size_t> CsvTable::column(const std::string& name) const {
  const std::string k = key(name);
  for (std::size_t c = 0; c < header.size(); ++c)
    if (key(header[c]) == k) return c;
  return std::nullopt;
}

std::string CsvTable::where(int line, std::size_t col) const {
  return path + ":" + std::to_string(line) + ":" + std::to_string(col + 1) + ": error: ";
}

std::size_t CsvTable::require(const std::string& name) const {
  if (const auto c = column(name)) return *c;
  std::string have;
  for (const auto& h : header) have += (have.empty() ? "" : ", ") + trimmed(h);
  throw TableError(where(header_line, 0) + "no column '" + name + "' in the header (it has: " + have + ")");
}

std::string CsvTable::field(const Row& r, std::size_t c) const {
  return c < r.fields.size() ? trimmed(r.fields[c]) : std::string();
}

std::optional<double> CsvTable::number(const Row& r, std::size_t c) const {
  const std::string f = field(r, c);
  if (f.empty()) return std::nullopt;
  const auto v = deck::parse_fortran_real(f);
  if (!v || !std::isfinite(*v))
    throw TableError(where(r.line, c) + "column '" + trimmed(header[c]) + "': '" + f + "' is not a number");
  return v;
}

CsvTable read_csv_table(const std::string& path) {
  CsvTable t;
  t.path = path;
  std::ifstream in(path);
  if (!in) throw TableError(path + ": error: cannot open the file");
  std::string line;
  int n = 0;
  std::vector<std::string> fields;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string s = trimmed(line);
    if (s.empty()) continue;
    if (s[0] == '#') {
      t.comments.push_back(trimmed(s.substr(1)));
      continue;
    }
    if (!split(line, fields)) throw TableError(t.where(n, fields.size() - 1) + "a quote that is not closed");
    if (t.header.empty()) {
      t.header = fields;
      t.header_line = n;
      for (std::size_t c = 0; c < fields.size(); ++c) {
        if (key(fields[c]).empty()) throw TableError(t.where(n, c) + "a column without a name");
        for (std::size_t e = 0; e < c; ++e)
          if (key(fields[e]) == key(fields[c]))
            throw TableError(t.where(n, c) + "column '" + trimmed(fields[c]) + "' is named twice (also column " +
                             std::to_string(e + 1) + ")");
      }
      continue;
    }
    if (fields.size() > t.header.size())
      throw TableError(t.where(n, t.header.size()) + "more fields (" + std::to_string(fields.size()) +
                       ") than the header has columns (" + std::to_string(t.header.size()) + ")");
    t.rows.push_back({n, fields});
  }
  if (t.header.empty()) throw TableError(path + ":" + std::to_string(std::max(n, 1)) + ":1: error: no header (the table is empty)");
  return t;
}

std::vector<std::string> ExperimentTable::projectiles() const {
  std::vector<std::string> names;
  auto add = [&](const std::string& p) {
    if (!p.empty() && std::find(names.begin(), names.end(), p) == names.end()) names.push_back(p);
  };
  for (const auto& s : shots) add(s.projectile);
  for (const auto& s : summaries) add(s.projectile);
  return names;
}

ExperimentTable read_experiment_table(const std::string& path) {
  const CsvTable t = read_csv_table(path);
  ExperimentTable e;
  e.path = path;
  e.comments = t.comments;
  const bool summary = t.column("perforation_velocity_m_s") || t.column("max_depth_without_perforation_mm");
  if (t.rows.empty())
    throw TableError(t.where(t.header_line, 0) + "the table has a header and no rows");
  if (summary) {
    e.kind = ExperimentTable::Kind::Summary;
    const auto cp = t.require("projectile");
    const auto cv = t.require("perforation_velocity_m_s");
    const auto cd = t.require("max_depth_without_perforation_mm");
    for (const auto& r : t.rows) {
      ExperimentSummary s;
      s.line = r.line;
      s.projectile = t.field(r, cp);
      if (s.projectile.empty()) throw TableError(t.where(r.line, cp) + "column 'projectile': no name");
      s.perforation_velocity = t.number(r, cv);
      s.max_depth = t.number(r, cd);
      if (s.perforation_velocity && !(*s.perforation_velocity > 0))
        throw TableError(t.where(r.line, cv) + "column 'perforation_velocity_m_s': must be > 0 m/s");
      if (s.max_depth && !(*s.max_depth >= 0))
        throw TableError(t.where(r.line, cd) + "column 'max_depth_without_perforation_mm': must be >= 0 mm");
      for (const auto& o : e.summaries)
        if (key(o.projectile) == key(s.projectile))
          throw TableError(t.where(r.line, cp) + "projectile '" + s.projectile + "' also on line " +
                           std::to_string(o.line));
      e.summaries.push_back(s);
    }
    return e;
  }
  e.kind = ExperimentTable::Kind::Shots;
  if (!t.column("velocity"))
    throw TableError(t.where(t.header_line, 0) +
                     "neither a per-shot table (columns velocity, depth, perforated) nor a summary table (columns "
                     "projectile, perforation_velocity_m_s, max_depth_without_perforation_mm)");
  const auto cv = t.require("velocity");
  const auto cd = t.require("depth");
  const auto cf = t.require("perforated");
  const auto cp = t.column("projectile");
  for (const auto& r : t.rows) {
    ExperimentShot s;
    s.line = r.line;
    const auto v = t.number(r, cv);
    if (!v) throw TableError(t.where(r.line, cv) + "column 'velocity': no value");
    if (!(*v > 0)) throw TableError(t.where(r.line, cv) + "column 'velocity': must be > 0 m/s");
    s.velocity = *v;
    const std::string f = t.field(r, cf);
    if (f == "0") s.perforated = false;
    else if (f == "1") s.perforated = true;
    else throw TableError(t.where(r.line, cf) + "column 'perforated': '" + f + "' is not 0 or 1");
    s.depth = t.number(r, cd);
    if (s.depth && !(*s.depth >= 0)) throw TableError(t.where(r.line, cd) + "column 'depth': must be >= 0 mm");
    if (!s.perforated && !s.depth)
      throw TableError(t.where(r.line, cd) + "column 'depth': a shot that stopped (perforated 0) needs its depth");
    if (cp) s.projectile = t.field(r, *cp);
    e.shots.push_back(s);
  }
  return e;
}

ExperimentTable select_projectile(const ExperimentTable& t, const std::string& projectile) {
  const auto names = t.projectiles();
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  ExperimentTable out = t;
  if (t.kind == ExperimentTable::Kind::Summary) {
    out.summaries.clear();
    if (projectile.empty()) {
      if (t.summaries.size() == 1) return t;
      throw TableError(t.path + ": error: a summary table of several projectiles: pick one with --projectile (" +
                       list + ")");
    }
    for (const auto& s : t.summaries)
      if (key(s.projectile) == key(projectile)) out.summaries.push_back(s);
  } else {
    if (projectile.empty()) {
      if (names.size() <= 1) return t;
      throw TableError(t.path + ": error: shots of several projectiles: pick one with --projectile (" + list + ")");
    }
    out.shots.clear();
    for (const auto& s : t.shots)
      if (key(s.projectile) == key(projectile)) out.shots.push_back(s);
  }
  if (out.summaries.empty() && out.shots.empty())
    throw TableError(t.path + ": error: no projectile '" + projectile + "' in the table" +
                     (list.empty() ? std::string(" (it names none)") : " (it has: " + list + ")"));
  return out;
}

}  // namespace crater::analysis
