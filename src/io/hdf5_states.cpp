#include "io/hdf5_states.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace crater::io {

namespace {

void attribute(hid_t where, const char* name, hid_t type, const void* value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(where, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, type, value);
  H5Aclose(a);
  H5Sclose(space);
}

void text_attribute(hid_t where, const char* name, const std::string& value) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size() + 1);
  attribute(where, name, type, value.c_str());
  H5Tclose(type);
}

std::size_t dataset(hid_t group, const StateField& f, const std::vector<double>& v) {
  const hsize_t n = v.size() / static_cast<std::size_t>(f.components);
  const hsize_t dims[2] = {n, static_cast<hsize_t>(f.components)};
  const hid_t space = H5Screate_simple(f.components == 1 ? 1 : 2, dims, nullptr);
  std::size_t bytes = 0;
  if (f.integer) {
    std::vector<long long> iv(v.begin(), v.end());
    const hid_t d = H5Dcreate2(group, f.name.c_str(), H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, iv.data());
    H5Dclose(d);
    bytes = iv.size() * sizeof(long long);
  } else {
    const hid_t d = H5Dcreate2(group, f.name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
    H5Dclose(d);
    bytes = v.size() * sizeof(double);
  }
  H5Sclose(space);
  return bytes;
}

}  // namespace

Hdf5States::Hdf5States(const std::string& path, std::vector<StateField> fields, const std::string& units, bool resume)
    : fields_(std::move(fields)) {
  if (resume) {
    file_ = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    if (file_ < 0) throw std::runtime_error("cannot continue " + path);
    return;
  }
  file_ = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0) throw std::runtime_error("cannot create " + path);
  text_attribute(file_, "units", units);
  text_attribute(file_, "order", "solver order; node_id, element_id and particles/particle_id give the deck ids");
}

void Hdf5States::visit(Archive& a) {
  a.size("outputs/h5_states", count_);
  for (std::size_t k = count_;; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "state_%06zu", k);
    if (H5Lexists(file_, name, H5P_DEFAULT) <= 0) break;
    H5Ldelete(file_, name, H5P_DEFAULT);
  }
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
}

Hdf5States::~Hdf5States() {
  if (file_ >= 0) H5Fclose(file_);
}

std::size_t Hdf5States::write(const solver::State& s) {
  char name[32];
  std::snprintf(name, sizeof name, "state_%06zu", count_++);
  const hid_t g = H5Gcreate2(file_, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  attribute(g, "time", H5T_NATIVE_DOUBLE, &s.time);
  const long long cycle = s.cycle;
  attribute(g, "cycle", H5T_NATIVE_LLONG, &cycle);
  // Particle fields go into a `particles` group of the state, with the particle positions:
  // their arrays are as long as the particles, not the nodes.
  const bool particles = std::any_of(fields_.begin(), fields_.end(), [](const StateField& f) { return f.at == At::Particle; });
  const hid_t pg = particles ? H5Gcreate2(g, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT) : -1;
  std::size_t bytes = 0;
  std::vector<double> v;
  for (const auto& f : fields_) {
    f.fill(s, v);
    bytes += dataset(f.at == At::Particle ? pg : g, f, v);
  }
  // Coordinates and connectivity per state too, so that every state stands alone.
  v.resize(3 * s.nodes.n);
  for (std::size_t i = 0; i < s.nodes.n; ++i) {
    v[3 * i] = s.nodes.x[i];
    v[3 * i + 1] = s.nodes.y[i];
    v[3 * i + 2] = s.nodes.z[i];
  }
  bytes += dataset(g, {"coordinates", At::Node, 3, false, {}}, v);
  v.assign(s.hexes.conn.begin(), s.hexes.conn.end());
  bytes += dataset(g, {"connectivity", At::Element, 8, true, {}}, v);
  if (particles) {
    const auto& p = s.particles;
    v.resize(3 * p.n);
    for (std::size_t k = 0; k < p.n; ++k) {
      const auto i = static_cast<std::size_t>(p.node[k]);
      v[3 * k] = s.nodes.x[i];
      v[3 * k + 1] = s.nodes.y[i];
      v[3 * k + 2] = s.nodes.z[i];
    }
    bytes += dataset(pg, {"coordinates", At::Particle, 3, false, {}}, v);
    H5Gclose(pg);
  }
  H5Gclose(g);
  H5Fflush(file_, H5F_SCOPE_GLOBAL);
  return bytes;
}

}  // namespace crater::io
