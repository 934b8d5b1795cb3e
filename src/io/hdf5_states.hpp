#pragma once
// The same states in one HDF5 file, states.h5: a group per state (/state_000000, ...) with
// time and cycle attributes and one dataset per field, named as in the VTK files (the particle
// fields, with the particles' coordinates, in the state's `particles` group); the file
// is flushed after every state, so a killed run leaves every finished state readable.
#include <hdf5.h>

#include <string>
#include <vector>

#include "io/archive.hpp"
#include "io/state_fields.hpp"

namespace crater::io {

class Hdf5States {
 public:
  Hdf5States(const std::string& path, std::vector<StateField> fields, const std::string& units, bool resume = false);
  ~Hdf5States();
  Hdf5States(const Hdf5States&) = delete;
  Hdf5States& operator=(const Hdf5States&) = delete;
  std::size_t write(const solver::State& s);
  void visit(Archive& a);  // the count of states; reading drops the groups written after the restart

 private:
  hid_t file_ = -1;
  std::vector<StateField> fields_;
  std::size_t count_ = 0;
};

}  // namespace crater::io
