// *BOUNDARY_SPH_SYMMETRY_PLANE: one plane per card, VTX, VTY, VTZ (the tail of its normal, a
// point of the plane) and VHX, VHY, VHZ (the head); the normal points from the plane into the
// body. Cards follow until the next keyword, as LS-DYNA reads them. A plane stated again (the
// same plane with the same side, e.g. by both the plate's and an SPH projectile's generated
// include) is one plane: ghosts are made once per plane, never twice.
#include <algorithm>
#include <cmath>

#include "deck/keyword.hpp"
#include "model/model.hpp"

namespace crater::deck {
namespace {

const CardSpec kCard{"plane card",
                     {{.name = "VTX"}, {.name = "VTY"}, {.name = "VTZ"}, {.name = "VHX"}, {.name = "VHY"}, {.name = "VHZ"}}};

// Same unit normal and same distance from the origin, to round-off of the written numbers.
bool same_plane(const model::SphSymmetryPlane& a, const model::SphSymmetryPlane& b) {
  double na[3], nb[3], la = 0, lb = 0;
  for (int i = 0; i < 3; ++i) {
    na[i] = a.head[static_cast<std::size_t>(i)] - a.tail[static_cast<std::size_t>(i)];
    nb[i] = b.head[static_cast<std::size_t>(i)] - b.tail[static_cast<std::size_t>(i)];
    la += na[i] * na[i], lb += nb[i] * nb[i];
  }
  la = std::sqrt(la), lb = std::sqrt(lb);
  double da = 0, db = 0, scale = 1;
  for (int i = 0; i < 3; ++i) {
    na[i] /= la, nb[i] /= lb;
    if (std::fabs(na[i] - nb[i]) > 1e-9) return false;
    da += na[i] * a.tail[static_cast<std::size_t>(i)], db += nb[i] * b.tail[static_cast<std::size_t>(i)];
    scale = std::max({scale, std::fabs(a.tail[static_cast<std::size_t>(i)]), std::fabs(b.tail[static_cast<std::size_t>(i)])});
  }
  return std::fabs(da - db) <= 1e-9 * scale;
}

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
    if (std::none_of(ctx.model.sph_symmetry_planes.begin(), ctx.model.sph_symmetry_planes.end(),
                     [&](const model::SphSymmetryPlane& q) { return same_plane(p, q); }))
      ctx.model.sph_symmetry_planes.push_back(p);
  }
}

}  // namespace

CRATER_KEYWORD("BOUNDARY_SPH_SYMMETRY_PLANE",
               "SPH symmetry planes, one a card: tail VTX, VTY, VTZ and head VHX, VHY, VHZ of the normal into the body",
               read_planes)

}  // namespace crater::deck
