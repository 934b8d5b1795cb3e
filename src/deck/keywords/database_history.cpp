// *DATABASE_HISTORY_NODE / _SOLID / _SPH (ids, eight to a card) and their _SET forms (set ids;
// _SPH_SET takes *SET_NODE sets, as the manual says: a particle's id is its node's id). With
// the _ID option (NODE and SOLID) each card is one id and a heading instead.
#include "deck/keyword.hpp"
#include "model/model.hpp"

namespace crater::deck {
namespace {

FieldSpec id_field(const char* name) { return {.name = name, .type = FieldType::Integer, .range = at_least(0)}; }

const CardSpec kIds{"id card",
                    {id_field("ID1"), id_field("ID2"), id_field("ID3"), id_field("ID4"), id_field("ID5"),
                     id_field("ID6"), id_field("ID7"), id_field("ID8")}};
const CardSpec kIdHeading{"id card",
                          {{.name = "ID", .type = FieldType::Integer, .flags = Required, .range = above(0)},
                           {.name = "HEADING", .type = FieldType::Text, .width = 70}}};

// Which list of Outputs a keyword's ids go to.
using model::Outputs;
using Requests = std::vector<model::HistoryRequest> Outputs::*;

void read(KeywordContext& ctx, Requests requests, bool is_set) {
  auto& list = ctx.model.outputs.*requests;
  Card c;
  if (ctx.option_id) {
    while (ctx.read(kIdHeading, c, true))
      if (c.ok) list.push_back({is_set, c.integer("ID"), c.str("HEADING"), c.loc});
    return;
  }
  while (ctx.read(kIds, c, true)) {
    for (std::size_t i = 0; i < 8; ++i)
      if (c.given[i] && c.num[i] > 0) list.push_back({is_set, static_cast<model::DeckId>(c.num[i]), "", c.loc});
  }
}

}  // namespace

CRATER_KEYWORD("DATABASE_HISTORY_NODE", "nodes written to nodout", [](KeywordContext& c) { read(c, &Outputs::history_node, false); }, OptIdManual)
CRATER_KEYWORD("DATABASE_HISTORY_NODE_SET", "node sets written to nodout", [](KeywordContext& c) { read(c, &Outputs::history_node, true); }, OptIdManual)
CRATER_KEYWORD("DATABASE_HISTORY_SOLID", "solid elements written to elout", [](KeywordContext& c) { read(c, &Outputs::history_solid, false); }, OptIdManual)
CRATER_KEYWORD("DATABASE_HISTORY_SOLID_SET", "solid sets (*SET_SOLID) written to elout", [](KeywordContext& c) { read(c, &Outputs::history_solid, true); }, OptIdManual)
CRATER_KEYWORD("DATABASE_HISTORY_SPH", "SPH particles written to sphout", [](KeywordContext& c) { read(c, &Outputs::history_sph, false); })
CRATER_KEYWORD("DATABASE_HISTORY_SPH_SET", "node sets (*SET_NODE) of SPH particles written to sphout", [](KeywordContext& c) { read(c, &Outputs::history_sph, true); })

}  // namespace crater::deck
