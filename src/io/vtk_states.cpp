#include "io/vtk_states.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <stdexcept>

namespace crater::io {

namespace {

void rename_into_place(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error("cannot write " + path + ": " + ec.message());
}

// What one .vtu holds: its points (node or particle positions) and cells of one VTK type, the
// fields at `point_at` as point data and those at `cell_at` (if any) as cell data.
struct Grid {
  std::size_t points = 0, cells = 0, per_cell = 0;
  std::uint8_t type = 0;
  At point_at = At::Node;
  std::optional<At> cell_at;
  std::function<void(std::vector<double>&)> coordinates;  // 3 per point
  std::function<void(std::vector<std::int64_t>&)> connectivity;  // per_cell per cell
};

std::size_t write_grid(const std::string& path, const solver::State& s, const std::vector<StateField>& fields,
                       const Grid& g) {
  // Offsets first (every array's size is known from the mesh), then the XML, then the arrays
  // streamed one by one: no copy of the whole state in memory.
  std::size_t offset = 0;
  auto reserve = [&offset](std::size_t bytes) {
    const std::size_t at = offset;
    offset += sizeof(std::uint64_t) + bytes;
    return at;
  };
  std::vector<const StateField*> written;
  std::string point_xml, cell_xml;
  for (const auto& f : fields) {
    const bool on_points = f.at == g.point_at, on_cells = g.cell_at && f.at == *g.cell_at;
    if (!on_points && !on_cells) continue;
    written.push_back(&f);
    const std::size_t n = (on_points ? g.points : g.cells) * static_cast<std::size_t>(f.components);
    const std::size_t at = reserve(8 * n);
    (on_points ? point_xml : cell_xml) +=
        "        <DataArray type=\"" + std::string(f.integer ? "Int64" : "Float64") + "\" Name=\"" + f.name +
        "\" NumberOfComponents=\"" + std::to_string(f.components) + "\" format=\"appended\" offset=\"" +
        std::to_string(at) + "\"/>\n";
  }
  const std::size_t off_points = reserve(24 * g.points), off_conn = reserve(8 * g.per_cell * g.cells),
                    off_offsets = reserve(8 * g.cells), off_types = reserve(g.cells);

  const std::string tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write " + tmp);
  std::fprintf(f,
               "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
               "header_type=\"UInt64\">\n  <UnstructuredGrid>\n    <FieldData>\n"
               "      <DataArray type=\"Float64\" Name=\"TIME\" NumberOfTuples=\"1\" format=\"ascii\">%.17g</DataArray>\n"
               "      <DataArray type=\"Int64\" Name=\"CYCLE\" NumberOfTuples=\"1\" format=\"ascii\">%ld</DataArray>\n"
               "    </FieldData>\n    <Piece NumberOfPoints=\"%zu\" NumberOfCells=\"%zu\">\n",
               s.time, s.cycle, g.points, g.cells);
  std::fprintf(f, "      <PointData>\n%s      </PointData>\n      <CellData>\n%s      </CellData>\n", point_xml.c_str(),
               cell_xml.c_str());
  std::fprintf(f,
               "      <Points>\n        <DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"appended\" "
               "offset=\"%zu\"/>\n      </Points>\n      <Cells>\n"
               "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\"%zu\"/>\n"
               "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"%zu\"/>\n"
               "        <DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"%zu\"/>\n"
               "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n  <AppendedData encoding=\"raw\">\n   _",
               off_points, off_conn, off_offsets, off_types);
  auto put = [f](const void* data, std::size_t bytes) {
    const std::uint64_t header = bytes;
    std::fwrite(&header, sizeof header, 1, f);
    std::fwrite(data, 1, bytes, f);
  };
  std::vector<double> values;
  std::vector<std::int64_t> ints;
  for (const StateField* fd : written) {
    fd->fill(s, values);
    if (fd->integer) {
      ints.assign(values.begin(), values.end());
      put(ints.data(), 8 * ints.size());
    } else {
      put(values.data(), 8 * values.size());
    }
  }
  g.coordinates(values);
  put(values.data(), 8 * values.size());
  g.connectivity(ints);
  put(ints.data(), 8 * ints.size());
  ints.resize(g.cells);
  for (std::size_t e = 0; e < g.cells; ++e) ints[e] = static_cast<std::int64_t>(g.per_cell * (e + 1));
  put(ints.data(), 8 * ints.size());
  const std::vector<std::uint8_t> types(g.cells, g.type);
  put(types.data(), types.size());
  std::fprintf(f, "\n  </AppendedData>\n</VTKFile>\n");
  if (std::ferror(f) || std::fclose(f) != 0) throw std::runtime_error("cannot write " + tmp);
  rename_into_place(tmp, path);
  return offset;
}

}  // namespace

VtkStates::VtkStates(std::string dir, std::string stem, std::vector<StateField> fields, std::string particle_stem)
    : dir_(std::move(dir)), stem_(std::move(stem)), particle_stem_(std::move(particle_stem)), fields_(std::move(fields)) {
  particles_ = std::any_of(fields_.begin(), fields_.end(), [](const StateField& f) { return f.at == At::Particle; });
}

std::size_t VtkStates::write(const solver::State& s) {
  const auto& nd = s.nodes;
  const auto& h = s.hexes;
  const std::size_t index = written_.size();
  Grid hexes{.points = nd.n,
             .cells = h.n,
             .per_cell = 8,
             .type = 12,  // VTK_HEXAHEDRON, same node order as LS-DYNA
             .point_at = At::Node,
             .cell_at = At::Element,
             .coordinates =
                 [&nd](std::vector<double>& v) {
                   v.resize(3 * nd.n);
                   for (std::size_t i = 0; i < nd.n; ++i) {
                     v[3 * i] = nd.x[i];
                     v[3 * i + 1] = nd.y[i];
                     v[3 * i + 2] = nd.z[i];
                   }
                 },
             .connectivity = [&h](std::vector<std::int64_t>& c) { c.assign(h.conn.begin(), h.conn.end()); }};
  std::size_t bytes = write_grid(dir_ + "/" + file_name(stem_, index), s, fields_, hexes);
  if (particles_) {
    // Particles only: deactivated ones stay in the file (active = 0), so that every state has
    // the same points and a threshold on `active` hides them.
    const auto& p = s.particles;
    Grid particles{.points = p.n,
                   .cells = p.n,
                   .per_cell = 1,
                   .type = 1,  // VTK_VERTEX
                   .point_at = At::Particle,
                   .cell_at = std::nullopt,
                   .coordinates =
                       [&nd, &p](std::vector<double>& v) {
                         v.resize(3 * p.n);
                         for (std::size_t k = 0; k < p.n; ++k) {
                           const auto i = static_cast<std::size_t>(p.node[k]);
                           v[3 * k] = nd.x[i];
                           v[3 * k + 1] = nd.y[i];
                           v[3 * k + 2] = nd.z[i];
                         }
                       },
                   .connectivity =
                       [&p](std::vector<std::int64_t>& c) {
                         c.resize(p.n);
                         for (std::size_t k = 0; k < p.n; ++k) c[k] = static_cast<std::int64_t>(k);
                       }};
    bytes += write_grid(dir_ + "/" + file_name(particle_stem_, index), s, fields_, particles);
  }
  written_.push_back(s.time);
  write_series(stem_);
  if (particles_) write_series(particle_stem_);
  return bytes;
}

std::string VtkStates::file_name(const std::string& stem, std::size_t index) const {
  char name[64];
  std::snprintf(name, sizeof name, "_%06zu.vtu", index);
  return stem + name;
}

void VtkStates::visit(Archive& a) {
  a.doubles("outputs/vtk_times", written_);
  if (written_.empty()) return;
  write_series(stem_);
  if (particles_) write_series(particle_stem_);
}

void VtkStates::write_series(const std::string& stem) const {
  const std::string path = dir_ + "/" + stem + ".pvd", tmp = path + ".tmp";
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + tmp);
  std::fprintf(f, "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n");
  for (std::size_t k = 0; k < written_.size(); ++k)
    std::fprintf(f, "    <DataSet timestep=\"%.17g\" part=\"0\" file=\"%s\"/>\n", written_[k], file_name(stem, k).c_str());
  std::fprintf(f, "  </Collection>\n</VTKFile>\n");
  std::fclose(f);
  rename_into_place(tmp, path);
}

}  // namespace crater::io
