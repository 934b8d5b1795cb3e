// *ELEMENT_SPH and *ELEMENT_SPH_VOLUME: NID, PID, MASS, NEND in LS-DYNA's columns i8, i8, e16, i8.
// A particle is a node (its id is the node's id). MASS > 0 is its mass; MASS < 0, or any MASS
// under the _VOLUME option, gives |MASS| as its volume, and resolve takes the mass from the
// part's material density. NEND > NID generates the particles NID+1 .. NEND with the same PID
// and MASS, one per node id (resolve checks that each node exists).
#include <cmath>

#include "deck/keyword.hpp"
#include "model/model.hpp"

namespace crater::deck {
namespace {

const CardSpec kCard{"particle card",
                     {{.name = "NID", .type = FieldType::Integer, .flags = Required, .range = above(0), .width = 8},
                      {.name = "PID", .type = FieldType::Integer, .flags = Required, .range = above(0), .width = 8},
                      {.name = "MASS", .width = 16},
                      {.name = "NEND", .type = FieldType::Integer, .range = at_least(0), .width = 8}}};

// As for *SET_..._GENERATE: a range this long is a typo, and refusing it keeps a wrong card
// from exhausting memory instead of giving a message.
constexpr model::DeckId kMaxRange = 100'000'000;

void read_particles(KeywordContext& ctx, bool volume_option) {
  auto& sph = ctx.model.particles;
  Card c;
  while (ctx.read(kCard, c, true)) {
    if (!c.ok) continue;
    const double mass = c.real("MASS");
    if (mass == 0) {
      ctx.error(c.loc, "MASS",
                volume_option ? "MASS is 0: each particle needs its volume"
                              : "MASS is 0: each particle needs its mass (MASS > 0) or its volume (MASS < 0, or "
                                "*ELEMENT_SPH_VOLUME)");
      continue;
    }
    const model::DeckId first = c.integer("NID"), nend = c.integer("NEND");
    model::DeckId last = first;
    // NEND blank, 0 or equal to NID: one particle.
    if (nend != 0 && nend != first) {
      if (nend < first) {
        ctx.error(c.loc, "NEND", "NEND = " + std::to_string(nend) + " is below NID = " + std::to_string(first) +
                                     ": the particles NID..NEND would be a reversed range");
        continue;
      }
      if (nend - first >= kMaxRange) {
        ctx.error(c.loc, "NEND", "NID..NEND generates " + std::to_string(nend - first + 1) + " particles: too many");
        continue;
      }
      last = nend;
    }
    const std::uint8_t is_volume = (volume_option || mass < 0) ? 1 : 0;
    for (model::DeckId id = first; id <= last; ++id) {
      sph.node_id.push_back(id);
      sph.part_id.push_back(c.integer("PID"));
      sph.mass.push_back(std::abs(mass));
      sph.is_volume.push_back(is_volume);
      sph.loc.push_back(c.loc);
    }
  }
}

}  // namespace

CRATER_KEYWORD("ELEMENT_SPH", "SPH particles: NID, PID, MASS (< 0: volume), NEND (generates NID..NEND)",
               [](KeywordContext& c) { read_particles(c, false); })
CRATER_KEYWORD("ELEMENT_SPH_VOLUME", "SPH particles given by volume: NID, PID, volume, NEND",
               [](KeywordContext& c) { read_particles(c, true); })

}  // namespace crater::deck
