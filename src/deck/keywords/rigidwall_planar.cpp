// *RIGIDWALL_PLANAR: a stationary infinite stonewall. Card 1 NSID, NSIDEX, BOXID, OFFSET,
// BIRTH, DEATH, RWKSF; card 2 XT, YT, ZT, XH, YH, ZH, FRIC, WVEL. The _FINITE, _MOVING,
// _FORCES and _ORTHO options, boxes, friction and the penalty scale are not built and are
// refused by name rather than ignored.
#include <cmath>

#include "deck/keyword.hpp"
#include "model/model.hpp"

namespace crater::deck {
namespace {

const CardSpec kCard1{
    "card 1",
    {{.name = "NSID", .type = FieldType::Integer, .range = at_least(0)},
     {.name = "NSIDEX", .type = FieldType::Integer, .range = at_least(0)},
     {.name = "BOXID", .type = FieldType::Integer, .supported = {0}, .note = "slaves chosen by a box are not built"},
     {.name = "OFFSET", .range = at_least(0)},
     {.name = "BIRTH"},
     {.name = "DEATH", .def = 1e20, .flags = ZeroIsDefault},
     {.name = "RWKSF", .def = 1.0, .flags = ZeroIsDefault | NoEffect,
      .note = "the penalty scale of penalty-based walls; the stonewall is kinematic"}}};

const CardSpec kCard2{"card 2",
                      {{.name = "XT"},
                       {.name = "YT"},
                       {.name = "ZT"},
                       {.name = "XH"},
                       {.name = "YH"},
                       {.name = "ZH"},
                       {.name = "FRIC", .supported = {0}, .note = "friction on rigid walls is not built"},
                       {.name = "WVEL", .flags = NoEffect, .note = "the wall velocity for friction, which is not built"}}};

void read(KeywordContext& ctx) {
  Card c1, c2;
  if (!ctx.require(kCard1, c1) || !ctx.require(kCard2, c2)) return;
  model::RigidWall w;
  w.nsid = c1.valid("NSID") ? c1.integer("NSID") : 0;
  w.nsidex = c1.valid("NSIDEX") ? c1.integer("NSIDEX") : 0;
  w.offset = c1.real("OFFSET");
  w.birth = c1.real("BIRTH");
  w.death = c1.real("DEATH");
  w.tail = {c2.real("XT"), c2.real("YT"), c2.real("ZT")};
  w.head = {c2.real("XH"), c2.real("YH"), c2.real("ZH")};
  w.loc = c1.loc;
  const double len = std::hypot(w.head[0] - w.tail[0], w.head[1] - w.tail[1], w.head[2] - w.tail[2]);
  if (!(len > 0)) ctx.error(c2.loc, "XH", "the wall's normal has zero length: its tail (XT, YT, ZT) and head (XH, YH, ZH) coincide");
  if (c1.ok && c2.ok && len > 0) ctx.model.rigid_walls.push_back(w);
  ctx.finish();
}

}  // namespace

CRATER_KEYWORD("RIGIDWALL_PLANAR", "stationary infinite stonewall: NSID, NSIDEX, OFFSET, BIRTH, DEATH; XT..ZH (normal)",
               read, OptId)

}  // namespace crater::deck
