#pragma once
// The fields a state holds, as one list the VTK and HDF5 writers iterate over: a new field
// (a material's history variable, a particle field) appears in both without touching either
// writer. Values are in the solver's internal order; the node_id, element_id and particle_id
// fields carry the deck ids.
//
// Hexahedra and SPH particles are both material points (DESIGN.md): their stress, pressure,
// von Mises stress, plastic strain and history variables are defined once and listed for
// each, under the same names, so that ParaView colours the hex and the particle files by one
// array. Particle fields exist only when the model has particles (a hex-only state is the
// same as before particles existed).
#include <functional>
#include <string>
#include <vector>

#include "model/model.hpp"
#include "solver/setup.hpp"
#include "solver/state.hpp"

namespace crater::io {

enum class At { Node, Element, Particle };

struct StateField {
  std::string name;
  At at;
  int components;  // 1, 3 or 6 (symmetric tensor: xx, yy, zz, xy, yz, zx)
  bool integer;    // written as Int64 (ids, flags, counts)
  std::function<void(const solver::State&, std::vector<double>&)> fill;  // n * components values
};

std::vector<StateField> state_fields(const model::Model& m, const solver::Setup& setup);

}  // namespace crater::io
