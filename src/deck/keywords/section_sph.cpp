// *SECTION_SPH: SECID, CSLH, HMIN, HMAX, SPHINI, DEATH, START, SPHKERN. The smoothing length
// starts at h0 = CSLH x the initial particle spacing (or SPHINI) and stays within
// [HMIN h0, HMAX h0]. The other *SECTION_SPH options (_INTERACTION, _USER, _ELLIPSE, ...) are
// not registered, so the reader refuses them as unsupported keywords.
#include "deck/fortran_number.hpp"
#include "deck/keyword.hpp"
#include "model/model.hpp"

namespace crater::deck {
namespace {

const CardSpec kCard{
    "card 1",
    {{.name = "SECID", .type = FieldType::Integer, .flags = Required, .range = above(0)},
     // The manual: "The default is set to 1.2 ... Taking a value less than 1 is inadmissible";
     // 0 reads as the default, and values in (0, 1) are refused in the handler with that reason.
     {.name = "CSLH", .def = 1.2, .flags = ZeroIsDefault, .range = above(0)},
     {.name = "HMIN", .def = 0.2, .flags = ZeroIsDefault, .range = above(0)},
     {.name = "HMAX", .def = 2.0, .flags = ZeroIsDefault, .range = above(0)},
     {.name = "SPHINI", .range = at_least(0)},
     // A death time of 0 would switch the section off before it starts: LS-DYNA decks write 0
     // for "never" (LS-PrePost does), so 0 reads as the default.
     {.name = "DEATH", .def = 1e20, .flags = ZeroIsDefault},
     {.name = "START"},
     {.name = "SPHKERN", .type = FieldType::Integer, .supported = {0},
      .note = "crater has the cubic B-spline kernel (0); the quintic spline (1) is not built"}}};

void read_section(KeywordContext& ctx) {
  Card c;
  if (!ctx.require(kCard, c)) return;
  model::SectionSph s;
  s.id = c.integer("SECID");
  s.title = ctx.title;
  s.cslh = c.real("CSLH");
  s.hmin = c.real("HMIN");
  s.hmax = c.real("HMAX");
  s.sphini = c.real("SPHINI");
  s.death = c.real("DEATH");
  s.start = c.real("START");
  s.sphkern = c.int32("SPHKERN");
  s.loc = c.loc;
  if (c.valid("CSLH") && s.cslh < 1)
    ctx.error(c.loc, "CSLH",
              "CSLH = " + format_number(s.cslh) +
                  " is below 1: the manual calls a smoothing length shorter than the particle spacing "
                  "inadmissible; 1.05 to 1.3 are the usual values (0 or blank: 1.2)");
  if (c.valid("HMIN") && c.valid("HMAX") && s.hmin > s.hmax)
    ctx.error(c.loc, "HMAX",
              "HMIN = " + format_number(s.hmin) + " is above HMAX = " + format_number(s.hmax) +
                  ": the smoothing length must be allowed a range HMIN h0 <= h <= HMAX h0");
  // A refused value is reported; the section still exists for the parts that name it.
  if (c.valid("SECID")) ctx.model.sph_sections.push_back(std::move(s));
  ctx.finish();
}

}  // namespace

CRATER_KEYWORD("SECTION_SPH", "SPH section: SECID, CSLH (1.2), HMIN (0.2), HMAX (2.0), SPHINI, DEATH, START",
               read_section, OptTitle)

}  // namespace crater::deck
