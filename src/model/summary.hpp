#pragma once
// What LS-DYNA's d3hsp tells a user first: counts, mass and centre of mass by part, and the
// smallest element and particle time-step estimates and where they are.
#include <array>
#include <vector>

#include "model/model.hpp"

namespace crater::model {

struct PartSummary {
  Index part = kNone;
  std::size_t nodes = 0, hexes = 0, particles = 0;  // nodes: distinct nodes of the part's elements and particles
  double volume = 0, mass = 0;
  std::array<double, 3> centre{};
};

struct TimestepEstimate {
  Index element = kNone;  // the controlling element
  double dt = 0;          // characteristic length / wave speed, before TSSFAC
  double length = 0, wave_speed = 0;
  std::array<double, 3> where{};
};

struct ModelSummary {
  std::vector<PartSummary> parts;  // in deck order of *PART
  double mass = 0;
  std::array<double, 3> centre{};
  TimestepEstimate smallest;           // over the hexahedra
  TimestepEstimate smallest_particle;  // over the SPH particles at rest: h0 / c (element: the particle)
};

// Needs a resolved model without errors (every element of a built formulation, every particle
// on a node of an SPH part).
ModelSummary summarize(const Model& model);

}  // namespace crater::model
