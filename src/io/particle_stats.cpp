#include "io/particle_stats.hpp"

#include <algorithm>

namespace crater::io {

ParticleStats particle_stats(const solver::Particles& p) {
  ParticleStats st;
  st.count = p.n;
  long sum = 0;
  for (std::size_t k = 0; k < p.n; ++k) {
    if (!p.active[k]) continue;
    const long c = p.neighbours[k];
    st.neighbours_min = st.active == 0 ? c : std::min(st.neighbours_min, c);
    st.neighbours_max = st.active == 0 ? c : std::max(st.neighbours_max, c);
    sum += c;
    ++st.active;
  }
  if (st.active > 0) st.neighbours_mean = static_cast<double>(sum) / static_cast<double>(st.active);
  return st;
}

}  // namespace crater::io
