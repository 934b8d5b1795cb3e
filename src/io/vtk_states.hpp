#pragma once
// States as VTK XML unstructured grids (.vtu, raw binary appended data) and the .pvd series
// ParaView opens: the hexahedra in <stem>_NNNNNN.vtu (every node a point, the node fields as
// point data, the element fields as cell data) and, when the model has particles, the
// particles in <particle_stem>_NNNNNN.vtu (one VTK_VERTEX cell per particle, the particle
// fields as point data), each series with its own .pvd. Each file is written under a
// temporary name and renamed, so a killed run leaves only complete states.
#include <string>
#include <vector>

#include "io/archive.hpp"
#include "io/state_fields.hpp"

namespace crater::io {

class VtkStates {
 public:
  VtkStates(std::string dir, std::string stem, std::vector<StateField> fields, std::string particle_stem = "particles");
  // Writes one state; returns the bytes written.
  std::size_t write(const solver::State& s);
  void visit(Archive& a);  // the states written so far (a restart continues the series)
  std::size_t count() const { return written_.size(); }

 private:
  void write_series(const std::string& stem) const;
  std::string file_name(const std::string& stem, std::size_t index) const;
  std::string dir_, stem_, particle_stem_;
  std::vector<StateField> fields_;
  bool particles_ = false;  // the fields include particle fields: the model has particles
  std::vector<double> written_;  // the times of the states written
};

}  // namespace crater::io
