#include "solver/ordering.hpp"

#include <metis.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "sph/spatial_order.hpp"

namespace crater::solver {

Ordering Ordering::identity(std::size_t nodes, std::size_t elements) {
  Ordering o;
  o.node_of_model.resize(nodes);
  std::iota(o.node_of_model.begin(), o.node_of_model.end(), 0);
  o.model_of_node = o.node_of_model;
  o.element_of_model.resize(elements);
  std::iota(o.element_of_model.begin(), o.element_of_model.end(), 0);
  o.model_of_element = o.element_of_model;
  return o;
}

namespace {

void order_particles(const model::Model& m, Ordering& o) {
  const std::size_t np = m.particles.size();
  std::vector<double> x(np), y(np), z(np);
  for (std::size_t p = 0; p < np; ++p) {
    const auto i = static_cast<std::size_t>(m.particles.node[p]);
    x[p] = m.nodes.x[i], y[p] = m.nodes.y[i], z[p] = m.nodes.z[i];
  }
  const auto order = sph::morton_order(x.data(), y.data(), z.data(), np);
  std::vector<model::Index> slots(np);
  for (std::size_t p = 0; p < np; ++p) {
    o.model_of_particle[p] = order[p];
    o.particle_of_model[static_cast<std::size_t>(order[p])] = static_cast<model::Index>(p);
    slots[p] = o.node_of_model[static_cast<std::size_t>(m.particles.node[p])];
  }
  std::sort(slots.begin(), slots.end());
  for (std::size_t p = 0; p < np; ++p) {
    const auto mn = static_cast<std::size_t>(m.particles.node[static_cast<std::size_t>(order[p])]);
    o.node_of_model[mn] = slots[p];
    o.model_of_node[static_cast<std::size_t>(slots[p])] = static_cast<model::Index>(mn);
  }
}

Ordering metis_ordering(const model::Model& m);

}  // namespace

Ordering make_ordering(const model::Model& m, OrderKind kind) {
  Ordering o = kind == OrderKind::Deck || m.hexes.size() < 2 ? Ordering::identity(m.nodes.size(), m.hexes.size())
                                                             : metis_ordering(m);
  o.particle_of_model.resize(m.particles.size());
  std::iota(o.particle_of_model.begin(), o.particle_of_model.end(), 0);
  o.model_of_particle = o.particle_of_model;
  if (kind == OrderKind::Metis) order_particles(m, o);
  return o;
}

namespace {

Ordering metis_ordering(const model::Model& m) {
  const std::size_t nn = m.nodes.size(), ne = m.hexes.size();
  Ordering o = Ordering::identity(nn, ne);
  // Element graph: node -> elements, then each element's neighbours through its nodes.
  std::vector<idx_t> noff(nn + 1, 0), nel(8 * ne);
  for (std::size_t e = 0; e < ne; ++e)
    for (auto n : m.hexes.node[e]) ++noff[static_cast<std::size_t>(n) + 1];
  for (std::size_t i = 0; i < nn; ++i) noff[i + 1] += noff[i];
  {
    std::vector<idx_t> fill(noff.begin(), noff.end() - 1);
    for (std::size_t e = 0; e < ne; ++e)
      for (auto n : m.hexes.node[e]) nel[static_cast<std::size_t>(fill[static_cast<std::size_t>(n)]++)] = static_cast<idx_t>(e);
  }
  std::vector<idx_t> xadj(ne + 1, 0), adj;
  adj.reserve(27 * ne);
  std::vector<idx_t> mark(ne, -1);
  for (std::size_t e = 0; e < ne; ++e) {
    mark[e] = static_cast<idx_t>(e);
    for (auto n : m.hexes.node[e])
      for (auto k = noff[static_cast<std::size_t>(n)]; k < noff[static_cast<std::size_t>(n) + 1]; ++k) {
        const idx_t f = nel[static_cast<std::size_t>(k)];
        if (mark[static_cast<std::size_t>(f)] == static_cast<idx_t>(e)) continue;
        mark[static_cast<std::size_t>(f)] = static_cast<idx_t>(e);
        adj.push_back(f);
      }
    xadj[e + 1] = static_cast<idx_t>(adj.size());
  }
  idx_t nv = static_cast<idx_t>(ne);
  std::vector<idx_t> perm(ne), iperm(ne);
  idx_t options[METIS_NOPTIONS];
  METIS_SetDefaultOptions(options);
  options[METIS_OPTION_SEED] = 1;  // reproducible
  if (METIS_NodeND(&nv, xadj.data(), adj.data(), nullptr, options, perm.data(), iperm.data()) != METIS_OK)
    throw std::runtime_error("METIS could not order the element graph");
  // METIS: perm[new] = old.
  for (std::size_t k = 0; k < ne; ++k) {
    o.model_of_element[k] = static_cast<model::Index>(perm[k]);
    o.element_of_model[static_cast<std::size_t>(perm[k])] = static_cast<model::Index>(k);
  }
  // Nodes by first use in the new element order; nodes of no element keep their place at the end.
  std::vector<model::Index> seen(nn, model::kNone);
  model::Index next = 0;
  for (std::size_t k = 0; k < ne; ++k)
    for (auto n : m.hexes.node[static_cast<std::size_t>(o.model_of_element[k])])
      if (seen[static_cast<std::size_t>(n)] == model::kNone) seen[static_cast<std::size_t>(n)] = next++;
  for (std::size_t i = 0; i < nn; ++i)
    if (seen[i] == model::kNone) seen[i] = next++;
  for (std::size_t i = 0; i < nn; ++i) {
    o.node_of_model[i] = seen[i];
    o.model_of_node[static_cast<std::size_t>(seen[i])] = static_cast<model::Index>(i);
  }
  return o;
}

}  // namespace

}  // namespace crater::solver
