#pragma once
// How the particles stand at one moment, for the log's state lines and result.json: how many
// are still computed, and how full their kernels are. A particle with few neighbours has a
// deficient kernel sum (at free surfaces, in spall, in a fragmenting core) and SPH loses
// accuracy there: users watch the minimum.
#include <cstddef>

#include "solver/state.hpp"

namespace crater::io {

struct ParticleStats {
  std::size_t count = 0, active = 0;
  // Over the active particles (all 0 when none is active).
  long neighbours_min = 0, neighbours_max = 0;
  double neighbours_mean = 0;
};

ParticleStats particle_stats(const solver::Particles& p);

}  // namespace crater::io
