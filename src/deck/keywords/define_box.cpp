// *DEFINE_BOX: BOXID and the box's bounds XMN, XMX, YMN, YMX, ZMN, ZMX in the global system
// (*CONTROL_SPH BOXID refers to one). The _LOCAL and other *DEFINE_BOX_ options are not
// registered, so the reader refuses them as unsupported keywords.
#include <array>

#include "deck/fortran_number.hpp"
#include "deck/keyword.hpp"
#include "model/model.hpp"

namespace crater::deck {
namespace {

const CardSpec kCard{"card 1",
                     {{.name = "BOXID", .type = FieldType::Integer, .flags = Required, .range = above(0)},
                      {.name = "XMN"},
                      {.name = "XMX"},
                      {.name = "YMN"},
                      {.name = "YMX"},
                      {.name = "ZMN"},
                      {.name = "ZMX"}}};

void read_box(KeywordContext& ctx) {
  Card c;
  if (!ctx.require(kCard, c)) return;
  model::Box b;
  b.id = c.integer("BOXID");
  b.title = ctx.title;
  b.xmin = c.real("XMN");
  b.xmax = c.real("XMX");
  b.ymin = c.real("YMN");
  b.ymax = c.real("YMX");
  b.zmin = c.real("ZMN");
  b.zmax = c.real("ZMX");
  b.loc = c.loc;
  // A box whose minimum exceeds its maximum contains nothing: every particle would leave it at
  // once. A flat box (minimum = maximum) is allowed, as LS-DYNA allows it.
  const std::array<std::array<const char*, 2>, 3> axes{{{"XMN", "XMX"}, {"YMN", "YMX"}, {"ZMN", "ZMX"}}};
  for (const auto& [lo, hi] : axes)
    if (c.valid(lo) && c.valid(hi) && c.real(lo) > c.real(hi))
      ctx.error(c.loc, hi,
                std::string(lo) + " = " + format_number(c.real(lo)) + " is above " + hi + " = " +
                    format_number(c.real(hi)) + ": the box is empty");
  if (c.valid("BOXID")) ctx.model.boxes.push_back(std::move(b));
  ctx.finish();
}

}  // namespace

CRATER_KEYWORD("DEFINE_BOX", "a box: BOXID, XMN, XMX, YMN, YMX, ZMN, ZMX", read_box, OptTitle)

}  // namespace crater::deck
