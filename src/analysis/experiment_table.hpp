#pragma once
// Experiment tables that `crater compare` reads (the format is also in README.md, "Experiment
// tables"). CSV, comma-separated, one header line, lines starting with '#' and blank lines are
// comments; a field may be quoted with "..." ("" inside is a quote); names are matched without
// regard to case and surrounding blanks; columns not named here are ignored.
//
// (a) Per-shot tables: one row per shot, recognised by a `velocity` column.
//       velocity     impact velocity, m/s (required, > 0)
//       depth        depth of penetration, mm (required column; blank for a perforation,
//                    required for a shot that stopped)
//       perforated   0 or 1 (required)
//       projectile   optional: a name; `--projectile NAME` keeps that projectile's rows
//     e.g.   # my shots
//            velocity,depth,perforated,projectile
//            900,21.5,0,sphere8
//            1350,,1,sphere8
//
// (b) Summary tables, one row per projectile, recognised by a `perforation_velocity_m_s` or a
//     `max_depth_without_perforation_mm` column (../shared/data/sedlak2012_fragment_impacts.csv):
//       projectile                         name (required); `--projectile NAME` picks the row
//       perforation_velocity_m_s           lowest velocity that perforated (blank if unknown)
//       max_depth_without_perforation_mm   deepest stop (blank if unknown)
//
// Bad tables are refused with `file:line:column: error: ...`, line and column 1-based, the
// column the 1-based field number of the header or row (a missing column points at the header,
// column 1): a missing column, a name given twice, a number that is not one, perforated not 0
// or 1, a row with more fields than the header, a table with no rows.
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace crater::analysis {

// A table that cannot be read; what() is "file:line:column: error: what is wrong".
class TableError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A CSV file split into its comment lines, its header and its rows (with their line numbers),
// and the names of the header mapped to their columns. Shared by the experiment and sweep readers.
struct CsvTable {
  std::string path;
  std::vector<std::string> comments;  // '#' lines, without the '#'
  std::vector<std::string> header;
  int header_line = 0;
  struct Row {
    int line = 0;
    std::vector<std::string> fields;
  };
  std::vector<Row> rows;
  // The 0-based column named `name` (case and blanks ignored), or nullopt.
  std::optional<std::size_t> column(const std::string& name) const;
  // "path:line:column: error: what"; column 0-based here, printed 1-based.
  std::string where(int line, std::size_t column) const;
  // The column named `name`, or a TableError naming the header line.
  std::size_t require(const std::string& name) const;
  // Row r's field in column c ("" past its end), trimmed.
  std::string field(const Row& r, std::size_t c) const;
  // Row r's field in column c as a number; nullopt when blank; TableError when not a number.
  std::optional<double> number(const Row& r, std::size_t c) const;
};
// Reads and splits `path`: TableError if it cannot be opened, has no header, a name twice in
// the header, or a row with more fields than the header.
CsvTable read_csv_table(const std::string& path);

struct ExperimentShot {
  double velocity = 0;            // m/s
  std::optional<double> depth;    // mm; none for a perforation
  bool perforated = false;
  std::string projectile;
  int line = 0;
};

struct ExperimentSummary {
  std::string projectile;
  std::optional<double> perforation_velocity;  // m/s
  std::optional<double> max_depth;             // mm, deepest stop without perforation
  int line = 0;
};

struct ExperimentTable {
  enum class Kind { Shots, Summary };
  Kind kind = Kind::Shots;
  std::string path;
  std::vector<std::string> comments;
  std::vector<ExperimentShot> shots;          // Kind::Shots
  std::vector<ExperimentSummary> summaries;   // Kind::Summary
  std::vector<std::string> projectiles() const;  // the distinct names, in order
};

// Reads either kind (TableError on a bad table).
ExperimentTable read_experiment_table(const std::string& path);

// Keeps `projectile`'s rows (shots with that name; the summary row of that name). With an
// empty name: a summary table must have one row, and a shot table with several projectiles is
// refused. TableError (no file position) naming the projectiles there are when none matches.
ExperimentTable select_projectile(const ExperimentTable& t, const std::string& projectile);

}  // namespace crater::analysis
