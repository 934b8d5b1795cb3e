#pragma once
// Internal order for locality: elements ordered by METIS (nested dissection of the element
// graph, elements adjacent when they share a node), nodes by their first use in that order,
// particles along a space-filling curve.
// It is a permutation only: the model keeps deck order, the solver's state uses the new one,
// and every list that refers to nodes or elements goes through the maps below.
#include <cstdint>
#include <vector>

#include "model/model.hpp"

namespace crater::solver {

struct Ordering {
  std::vector<model::Index> node_of_model, model_of_node;      // node: model index <-> solver index
  std::vector<model::Index> element_of_model, model_of_element;
  // SPH particles: in Morton order of their initial positions (METIS kind); their nodes take
  // the node slots in the same order, so a particle loop streams through the node store too.
  std::vector<model::Index> particle_of_model, model_of_particle;
  static Ordering identity(std::size_t nodes, std::size_t elements);
};

enum class OrderKind { Deck, Metis };

Ordering make_ordering(const model::Model& m, OrderKind kind);

}  // namespace crater::solver
