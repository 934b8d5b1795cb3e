// *BOUNDARY_SPH_SYMMETRY_PLANE: one plane per card, VTX, VTY, VTZ (the tail of its normal, a
// point of the plane) and VHX, VHY, VHZ (the head); the normal points from the plane into the
// body. Cards follow until the next keyword, as LS-DYNA reads them.
#include <cmath>

#include "deck/keyword.hpp"
#include "model/model.hpp"

namespace crater::deck {
namespace {

const CardSpec kCard{"plane card",
                     {{.name = "VTX"}, {.name = "VTY"}, {.name = "VTZ"}, {.name = "VHX"}, {.name = "VHY"}, {.name = "VHZ"}}};

void read_planes(KeywordContext& ctx) {
  Card c;
  while (ctx.read(kCard, c, true)) {
    if (!c.ok) continue;
    model::SphSymmetryPlane p;
    p.tail = {c.real("VTX"), c.real("VTY"), c.real("VTZ")};
    p.head = {c.real("VHX"), c.real("VHY"), c.real("VHZ")};
    p.loc = c.loc;
    const double length = std::hypot(p.head[0] - p.tail[0], p.head[1] - p.tail[1], p.head[2] - p.tail[2]);
    if (!(length > 0)) {
      ctx.error(c.loc, "VHX",
                "the normal from (VTX, VTY, VTZ) to (VHX, VHY, VHZ) has zero length: the plane has no orientation "
                "(the head must differ from the tail, on the body's side of the plane)");
      continue;
    }
    ctx.model.sph_symmetry_planes.push_back(p);
  }
}

}  // namespace

CRATER_KEYWORD("BOUNDARY_SPH_SYMMETRY_PLANE",
               "SPH symmetry planes, one a card: tail VTX, VTY, VTZ and head VHX, VHY, VHZ of the normal into the body",
               read_planes)

}  // namespace crater::deck
