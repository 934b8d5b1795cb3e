// The SPH keywords read into the model the way LS-DYNA reads them: *ELEMENT_SPH (_VOLUME),
// *SECTION_SPH, *CONTROL_SPH, *DEFINE_BOX, *BOUNDARY_SPH_SYMMETRY_PLANE, *DATABASE_SPHOUT and
// *DATABASE_HISTORY_SPH (_SET): columns, the manual's defaults, 0 read as the default where
// LS-DYNA does, values refused because they are not built, and the cross-references resolve
// checks (parts and sections of the right kind, particles on nodes, boxes, history ids). Each
// test checks the numbers and the exact messages.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "deck/keyword.hpp"
#include "model/model.hpp"
#include "model/summary.hpp"
#include "support/test_support.hpp"

namespace crater::deck {
namespace {

using model::kNone;
using test::cube_deck;
using test::read_text;
using test::ReadText;

// `text` right-justified in `width` columns, for fixed-column cards.
std::string right(const std::string& text, int width) {
  return std::string(static_cast<std::size_t>(width) - text.size(), ' ') + text;
}

// cube_deck() (a hexahedron of part 1, *SECTION_SOLID 1, *MAT_ELASTIC 1 with RO 7.85e-6) with
// eight more nodes 101-108 on a unit lattice beside it (lines 22-30) and an SPH part 2 on
// *SECTION_SPH 2 and the same material (lines 31-35); `extra` starts on line 36.
std::string sph_deck(const std::string& extra = "") {
  return cube_deck(
      "*NODE\n"
      "101,2,0,0\n102,3,0,0\n103,3,1,0\n104,2,1,0\n105,2,0,1\n106,3,0,1\n107,3,1,1\n108,2,1,1\n"
      "*PART\ncore\n2,2,1\n"
      "*SECTION_SPH\n2\n" +
      extra);
}

const NoEffectUse* no_effect(const ReadText& r, const std::string& keyword, const std::string& field) {
  for (const auto& u : r->report.no_effect)
    if (u.keyword == keyword && u.field == field) return &u;
  return nullptr;
}

// ---------------------------------------------------------------------------------------------
// The registry

TEST(SphKeywords, AreRegisteredWithTheirOptions) {
  const auto& reg = KeywordRegistry::instance();
  for (const char* k : {"ELEMENT_SPH", "ELEMENT_SPH_VOLUME", "SECTION_SPH", "CONTROL_SPH", "DEFINE_BOX",
                        "BOUNDARY_SPH_SYMMETRY_PLANE", "DATABASE_SPHOUT", "DATABASE_HISTORY_SPH",
                        "DATABASE_HISTORY_SPH_SET"})
    EXPECT_NE(reg.find(k).spec, nullptr) << "*" << k << " is not registered";
  EXPECT_TRUE(reg.find("SECTION_SPH_TITLE").title);
  EXPECT_TRUE(reg.find("DEFINE_BOX_TITLE").title);
  // Options LS-DYNA has and crater does not build are unknown keywords.
  for (const char* k : {"SECTION_SPH_INTERACTION", "SECTION_SPH_USER", "SECTION_SPH_ELLIPSE", "DEFINE_BOX_LOCAL",
                        "ELEMENT_SPH_TITLE", "DATABASE_HISTORY_SPH_ID", "CONTROL_SPH_TITLE"})
    EXPECT_EQ(reg.find(k).spec, nullptr) << "*" << k;
}

// ---------------------------------------------------------------------------------------------
// *ELEMENT_SPH

TEST(ElementSph, FixedColumnsI8I8E16I8) {
  auto r = read_text(sph_deck(
      "*NODE\n12345678,5,5,5\n12345679,6,5,5\n"
      "*ELEMENT_SPH\n"
      "$    nid     pid            mass    nend\n" +
      right("101", 8) + right("2", 8) + right("1.25e-3", 16) + "\n" +
      // Every field filled to its last column: the columns, not blanks, separate the values.
      "12345678" "       2" "1.00000000000e-3" "12345679\n"));
  EXPECT_EQ(r.messages, "");
  const auto& p = r->model.particles;
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p.node_id, (std::vector<model::DeckId>{101, 12345678, 12345679}));
  EXPECT_EQ(p.part_id, (std::vector<model::DeckId>{2, 2, 2}));
  EXPECT_DOUBLE_EQ(p.mass[0], 1.25e-3);
  EXPECT_DOUBLE_EQ(p.mass[1], 1e-3);
  EXPECT_DOUBLE_EQ(p.mass[2], 1e-3);
  EXPECT_EQ(p.is_volume, (std::vector<std::uint8_t>{0, 0, 0}));
  EXPECT_EQ(p.loc[0].line, 41);
  EXPECT_EQ(p.loc[2].line, 42);  // a generated particle points at the card that made it
}

TEST(ElementSph, NendGeneratesOneParticlePerNodeWithThePartAndMass) {
  auto r = read_text(sph_deck("*ELEMENT_SPH\n101,2,2.5e-3,108\n"));
  EXPECT_EQ(r.messages, "");
  const auto& m = r->model;
  const auto& p = m.particles;
  ASSERT_EQ(p.size(), 8u);
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(p.node_id[i], static_cast<model::DeckId>(101 + i));
    EXPECT_EQ(p.part_id[i], 2);
    EXPECT_DOUBLE_EQ(p.mass[i], 2.5e-3);
    // Resolved: nodes 101.. are internal nodes 8.., part 2 is the second part.
    EXPECT_EQ(p.node[i], static_cast<model::Index>(8 + i));
    EXPECT_EQ(p.part[i], 1);
    EXPECT_EQ(m.particle_index.at(p.node_id[i]), static_cast<model::Index>(i));
  }
  // NEND blank, 0 or equal to NID: one particle.
  r = read_text(sph_deck("*ELEMENT_SPH\n101,2,1e-3\n102,2,1e-3,0\n103,2,1e-3,103\n"));
  EXPECT_EQ(r.messages, "");
  EXPECT_EQ(r->model.particles.node_id, (std::vector<model::DeckId>{101, 102, 103}));
}

TEST(ElementSph, NegativeMassAndTheVolumeOptionGiveAVolume) {
  auto r = read_text(sph_deck("*ELEMENT_SPH\n101,2,-0.5\n102,2,0.25\n*ELEMENT_SPH_VOLUME\n103,2,0.75,104\n105,2,-0.125\n"));
  EXPECT_EQ(r.messages, "");
  const auto& p = r->model.particles;
  EXPECT_EQ(p.is_volume, (std::vector<std::uint8_t>{1, 0, 1, 1, 1}));
  EXPECT_EQ(p.mass, (std::vector<double>{0.5, 0.25, 0.75, 0.75, 0.125}));
}

TEST(ElementSph, ZeroMassAndBadRangesAreRefused) {
  auto r = read_text(sph_deck("*ELEMENT_SPH\n101,2\n102,2,0.0\n103,2,1e-3,102\n*ELEMENT_SPH_VOLUME\n104,2,0\n"
                              "*ELEMENT_SPH\n105,2,1e-3,200000000\n,2,1e-3\n"));
  EXPECT_EQ(r.messages,
            "deck.k:37: error: *ELEMENT_SPH: field MASS: MASS is 0: each particle needs its mass (MASS > 0) or its "
            "volume (MASS < 0, or *ELEMENT_SPH_VOLUME)\n"
            "deck.k:38: error: *ELEMENT_SPH: field MASS: MASS is 0: each particle needs its mass (MASS > 0) or its "
            "volume (MASS < 0, or *ELEMENT_SPH_VOLUME)\n"
            "deck.k:39: error: *ELEMENT_SPH: field NEND: NEND = 102 is below NID = 103: the particles NID..NEND "
            "would be a reversed range\n"
            "deck.k:41: error: *ELEMENT_SPH_VOLUME: field MASS: MASS is 0: each particle needs its volume\n"
            "deck.k:43: error: *ELEMENT_SPH: field NEND: NID..NEND generates 199999896 particles: too many\n"
            "deck.k:44: error: *ELEMENT_SPH: field NID: required value is blank\n");
  EXPECT_EQ(r->model.particles.size(), 0u);
}

TEST(ElementSph, ParticlesNeedNodesAnSphPartAndANodeOfTheirOwn) {
  auto r = read_text(sph_deck("*ELEMENT_SPH\n"
                              "107,2,1e-3,110\n"  // 109 and 110 are not nodes
                              "101,2,1e-3\n"
                              "101,2,1e-3\n"      // node 101 twice
                              "102,1,1e-3\n"      // part 1 is the solid cube
                              "103,9,1e-3\n"      // no part 9
                              "5,2,1e-3\n"));     // node 5 belongs to the hexahedron
  EXPECT_EQ(r.messages,
            "deck.k:39: error: *ELEMENT_SPH: field NID: duplicate SPH particle id 101 (first defined at deck.k:38)\n"
            "deck.k:37: error: *ELEMENT_SPH: field NID: particle 109: node 109 is not defined (*NODE)\n"
            "deck.k:37: error: *ELEMENT_SPH: field NID: particle 110: node 110 is not defined (*NODE)\n"
            "deck.k:40: error: *ELEMENT_SPH: field PID: particle 102: part 1 has the solid section 1 "
            "(*SECTION_SOLID); a particle's part needs a *SECTION_SPH\n"
            "deck.k:41: error: *ELEMENT_SPH: field PID: particle 103: part 9 is not defined (*PART)\n"
            "deck.k:42: error: *ELEMENT_SPH: field NID: particle 5: node 5 is also a node of solid element 1; a "
            "particle's node belongs to no element\n");
}

TEST(ElementSph, ASolidElementInAnSphPartIsRefused) {
  auto r = read_text(sph_deck("*ELEMENT_SOLID\n2,2,101,102,103,104,105,106,107,108\n"));
  EXPECT_EQ(r.messages,
            "deck.k:37: error: *ELEMENT_SOLID: field PID: element 2: part 2 has the SPH section 2 (*SECTION_SPH); a "
            "solid element's part needs a *SECTION_SOLID\n");
}

TEST(ElementSph, SummaryCountsParticlesAndTheirMassByPart) {
  // Four particles by mass (x = 2, 3), four by volume x RO 7.85e-6 (x = 2, 3 as well).
  auto r = read_text(sph_deck("*ELEMENT_SPH\n101,2,2e-6,104\n*ELEMENT_SPH_VOLUME\n105,2,0.5,108\n"));
  ASSERT_EQ(r.messages, "");
  const auto s = model::summarize(r->model);
  ASSERT_EQ(s.parts.size(), 2u);
  const auto& cube = s.parts[0];
  EXPECT_EQ(cube.hexes, 1u);
  EXPECT_EQ(cube.particles, 0u);
  EXPECT_DOUBLE_EQ(cube.mass, 7.85e-6);
  const auto& core = s.parts[1];
  EXPECT_EQ(core.hexes, 0u);
  EXPECT_EQ(core.particles, 8u);
  EXPECT_EQ(core.nodes, 8u);
  const double by_volume = 0.5 * 7.85e-6;
  EXPECT_DOUBLE_EQ(core.mass, 4 * 2e-6 + 4 * by_volume);
  EXPECT_DOUBLE_EQ(core.volume, 4 * 2e-6 / 7.85e-6 + 4 * 0.5);
  EXPECT_DOUBLE_EQ(core.centre[0], 2.5);
  EXPECT_DOUBLE_EQ(core.centre[1], 0.5);
  EXPECT_DOUBLE_EQ(core.centre[2], (4 * by_volume) / (4 * 2e-6 + 4 * by_volume));  // z = 1 for the volume ones
  EXPECT_DOUBLE_EQ(s.mass, 7.85e-6 + core.mass);
}

TEST(ElementSph, CheckPrintsTheSphPart) {
  test::TempDir dir;
  const auto deck = dir.write("deck.k", sph_deck("*ELEMENT_SPH\n101,2,1e-3,108\n"));
  auto r = test::run_crater("check '" + deck + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("nodes 16, solid elements 1, SPH particles 8, parts 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("core                 2 (SPH)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("cube                 1 (ELFORM 1)"), std::string::npos) << r.out;
}

TEST(ElementSph, InitialVelocityOfAnSphPartReachesItsParticles) {
  auto r = read_text(sph_deck("*ELEMENT_SPH\n101,2,1e-3,104\n*INITIAL_VELOCITY_GENERATION\n2,2,0,0,0,-1000\n0,0,0,0,0,0\n"));
  ASSERT_EQ(r.messages, "");
  EXPECT_EQ(r->model.initial_velocities.at(0).nodes, (std::vector<model::Index>{8, 9, 10, 11}));
}

// ---------------------------------------------------------------------------------------------
// *SECTION_SPH

TEST(SectionSph, FieldsAndTitle) {
  auto r = read_text(sph_deck("*SECTION_SPH_TITLE\nconcrete core\n"
                              "$   secid      cslh      hmin      hmax    sphini     death     start   sphkern\n"
                              "         3      1.05       0.5       3.0      0.75      0.04     0.001         0\n"));
  EXPECT_EQ(r.messages, "");
  const auto& s = r->model.sph_sections.at(1);
  EXPECT_EQ(s.id, 3);
  EXPECT_EQ(s.title, "concrete core");
  EXPECT_DOUBLE_EQ(s.cslh, 1.05);
  EXPECT_DOUBLE_EQ(s.hmin, 0.5);
  EXPECT_DOUBLE_EQ(s.hmax, 3.0);
  EXPECT_DOUBLE_EQ(s.sphini, 0.75);
  EXPECT_DOUBLE_EQ(s.death, 0.04);
  EXPECT_DOUBLE_EQ(s.start, 0.001);
  EXPECT_EQ(s.sphkern, 0);
  EXPECT_EQ(s.loc.line, 39);
  EXPECT_EQ(r->model.sph_section_index.at(3), 1);
}

TEST(SectionSph, BlankAndZeroFieldsTakeTheManualsDefaults) {
  // The pydyna ISPH deck's card: CSLH, HMIN, HMAX 1.0, DEATH 0.0 (meaning "never").
  auto r = read_text(sph_deck("*SECTION_SPH\n3\n*SECTION_SPH\n4,0,0,0,0,0,0,0\n"));
  EXPECT_EQ(r.messages, "");
  for (std::size_t i : {1u, 2u}) {
    const auto& s = r->model.sph_sections.at(i);
    EXPECT_DOUBLE_EQ(s.cslh, 1.2);
    EXPECT_DOUBLE_EQ(s.hmin, 0.2);
    EXPECT_DOUBLE_EQ(s.hmax, 2.0);
    EXPECT_DOUBLE_EQ(s.sphini, 0.0);
    EXPECT_DOUBLE_EQ(s.death, 1e20);
    EXPECT_DOUBLE_EQ(s.start, 0.0);
    EXPECT_EQ(s.sphkern, 0);
  }
  r = read_text(sph_deck("*SECTION_SPH\n3,1.0,1.0,1.0,12.0,0.0,0.0,0\n"));
  EXPECT_EQ(r.messages, "");
  EXPECT_DOUBLE_EQ(r->model.sph_sections.at(1).cslh, 1.0);
  EXPECT_DOUBLE_EQ(r->model.sph_sections.at(1).death, 1e20);
}

TEST(SectionSph, CslhBelowOneAndOtherBadValues) {
  auto r = read_text(sph_deck("*SECTION_SPH\n3,0.9\n*SECTION_SPH\n4,-1.2\n*SECTION_SPH\n5,1.2,2.5,1.5\n"
                              "*SECTION_SPH\n6,,,,,,,1\n*SECTION_SPH\n7,,,,-1\n"));
  EXPECT_EQ(r.messages,
            "deck.k:37: error: *SECTION_SPH: field CSLH: CSLH = 0.9 is below 1: the manual calls a smoothing length "
            "shorter than the particle spacing inadmissible; 1.05 to 1.3 are the usual values (0 or blank: 1.2)\n"
            "deck.k:39: error: *SECTION_SPH: field CSLH: -1.2 is out of range; expected CSLH > 0\n"
            "deck.k:41: error: *SECTION_SPH: field HMAX: HMIN = 2.5 is above HMAX = 1.5: the smoothing length must "
            "be allowed a range HMIN h0 <= h <= HMAX h0\n"
            "deck.k:43: error: *SECTION_SPH: field SPHKERN: SPHKERN = 1 is not built in crater yet (crater has the "
            "cubic B-spline kernel (0); the quintic spline (1) is not built); supported: 0\n"
            "deck.k:45: error: *SECTION_SPH: field SPHINI: -1 is out of range; expected SPHINI >= 0\n");
}

TEST(SectionSph, PartsFindTheirSectionOfEitherKind) {
  auto r = read_text(sph_deck());
  ASSERT_EQ(r.messages, "");
  const auto& parts = r->model.parts;
  EXPECT_EQ(parts[0].section, 0);
  EXPECT_EQ(parts[0].sph_section, kNone);
  EXPECT_FALSE(parts[0].is_sph());
  EXPECT_EQ(parts[1].section, kNone);
  EXPECT_EQ(parts[1].sph_section, 0);
  EXPECT_TRUE(parts[1].is_sph());
}

TEST(SectionSph, SectionIdsAreSharedWithSectionSolid) {
  auto r = read_text(sph_deck("*SECTION_SPH\n1\n*SECTION_SPH\n2\n*PART\nlost\n3,8,1\n"));
  EXPECT_EQ(r.messages,
            "deck.k:39: error: *SECTION_SPH: field SECID: duplicate section id 2 (first defined at deck.k:35)\n"
            "deck.k:37: error: *SECTION_SPH: field SECID: section id 1 is also a *SECTION_SOLID (at deck.k:17): a "
            "section id names one section, whatever its keyword\n"
            "deck.k:42: error: *PART: field SECID: part 3: section 8 is not defined (*SECTION_SOLID, *SECTION_SPH)\n");
}

TEST(SectionSph, OtherOptionsAreUnsupportedAndTheirIdsNotReportedTwice) {
  auto r = read_text(cube_deck("*PART\nellipse\n2,2,1\n*SECTION_SPH_ELLIPSE\n2\n"));
  EXPECT_EQ(r.messages,
            "deck.k:25: error: 1 keyword that crater does not support:\n"
            "    *SECTION_SPH_ELLIPSE at deck.k:25\n");
}

// ---------------------------------------------------------------------------------------------
// *CONTROL_SPH

TEST(ControlSph, AbsentGivesLsDynasDefaults) {
  auto r = read_text(sph_deck());
  const auto& c = r->model.control_sph;
  EXPECT_FALSE(c.given);
  EXPECT_EQ(c.form, 0);
  EXPECT_EQ(c.idim, 3);
  EXPECT_EQ(c.box, kNone);
}

// LS-DYNA values the solver does not build are refused by name, not read and ignored.
TEST(ControlSph, ValuesTheSolverDoesNotBuildAreRefused) {
  auto r = read_text(sph_deck("*CONTROL_SPH\n1\n0,0,2,0,3,0,1\n"));
  EXPECT_NE(r.messages.find("field INI: INI = 2 is not built in crater yet"), std::string::npos) << r.messages;
  EXPECT_NE(r.messages.find("field IEROD: IEROD = 3 is not built in crater yet"), std::string::npos) << r.messages;
  EXPECT_NE(r.messages.find("field IAVIS: IAVIS = 1 is not built in crater yet"), std::string::npos) << r.messages;
}

TEST(ControlSph, ThreeCardsOfFields) {
  auto r = read_text(sph_deck(
      "*DEFINE_BOX\n7,-10,10,-10,10,-10,10\n"
      "*CONTROL_SPH\n"
      "$    ncbs     boxid        dt      idim   nmneigh      form     start      maxv\n"
      "         5         7      0.05         3       300         3      1e-41.00000E10\n"
      "$    cont     deriv       ini     ishow     ierod     icont     iavis     isymp\n"
      "         1         1         1         1         1         1         0        20\n"
      "$    ithk     istab        ql    unused   sphsort    ishift\n"
      "         1         1      0.02                   1         0\n"));
  EXPECT_EQ(r.messages, "");
  const auto& c = r->model.control_sph;
  EXPECT_TRUE(c.given);
  EXPECT_EQ(c.ncbs, 5);
  EXPECT_EQ(c.boxid, 7);
  EXPECT_EQ(c.box, 0);
  EXPECT_DOUBLE_EQ(c.death, 0.05);
  EXPECT_EQ(c.idim, 3);
  EXPECT_EQ(c.nmneigh, 300);
  EXPECT_EQ(c.form, 3);
  EXPECT_DOUBLE_EQ(c.start, 1e-4);
  EXPECT_DOUBLE_EQ(c.maxv, 1e10);
  EXPECT_EQ(c.cont, 1);
  EXPECT_EQ(c.deriv, 1);
  EXPECT_EQ(c.ini, 1);
  EXPECT_EQ(c.ishow, 1);
  EXPECT_EQ(c.ierod, 1);
  EXPECT_EQ(c.icont, 1);
  EXPECT_EQ(c.iavis, 0);
  EXPECT_EQ(c.isymp, 20);
  EXPECT_EQ(c.ithk, 1);
  EXPECT_EQ(c.loc.line, 40);
  // Read, no effect: display, memory and the moving-least-squares and implicit-only fields.
  for (const char* f : {"ISHOW", "ISYMP", "ISTAB", "QL", "SPHSORT"}) EXPECT_NE(no_effect(r, "CONTROL_SPH", f), nullptr) << f;
  EXPECT_EQ(no_effect(r, "CONTROL_SPH", "QL")->note, "used by FORM 12 (moving least squares) only, which is not built");
  EXPECT_EQ(no_effect(r, "CONTROL_SPH", "FORM"), nullptr);
}

TEST(ControlSph, BlankAndZeroFieldsTakeTheDefaults) {
  // A blank card 1 (cards 2 and 3 are optional) and a card of zeros read the same.
  for (const char* cards : {"\n", "0,0,0,0,0,0,0,0\n0,0,0,0,0,0,0,0\n0,0,0,,0,0\n"}) {
    auto r = read_text(sph_deck(std::string("*CONTROL_SPH\n") + cards));
    EXPECT_EQ(r.messages, "");
    const auto& c = r->model.control_sph;
    EXPECT_TRUE(c.given);
    EXPECT_EQ(c.ncbs, 1);
    EXPECT_EQ(c.boxid, 0);
    EXPECT_EQ(c.box, kNone);
    EXPECT_DOUBLE_EQ(c.death, 1e20);
    EXPECT_EQ(c.idim, 3);
    EXPECT_EQ(c.nmneigh, 150);
    EXPECT_EQ(c.form, 0);
    EXPECT_DOUBLE_EQ(c.start, 0);
    EXPECT_DOUBLE_EQ(c.maxv, 1e15);
    EXPECT_EQ(c.cont, 0);
    EXPECT_EQ(c.deriv, 0);
    EXPECT_EQ(c.ini, 0);
    EXPECT_EQ(c.ierod, 0);
    EXPECT_EQ(c.ithk, 0);
  }
}

TEST(ControlSph, FormsZeroToThreeAreBuiltAndTheOthersRefusedByName) {
  for (int form : {0, 1, 2, 3}) {
    auto r = read_text(sph_deck("*CONTROL_SPH\n1,0,0,3,150," + std::to_string(form) + "\n"));
    EXPECT_EQ(r.messages, "") << form;
    EXPECT_EQ(r->model.control_sph.form, form);
  }
  const std::string refused =
      " is not built in crater yet (FORM 0 (standard), 1 (renormalized), 2 (symmetric) and 3 (symmetric "
      "renormalized) are built; LS-DYNA's 4 (tensor), 5-6 (fluid), 7-8 (total Lagrangian), 9-10 (adaptive ASPH), 12 "
      "(moving least squares), 13 (implicit incompressible) and 15-16 (enhanced fluid) are not); supported: 0, 1, 2, "
      "3\n";
  for (int form : {4, 13, 99, -1}) {
    auto r = read_text(sph_deck("*CONTROL_SPH\n1,0,0,3,150," + std::to_string(form) + "\n"));
    EXPECT_EQ(r.messages, "deck.k:37: error: *CONTROL_SPH: field FORM: FORM = " + std::to_string(form) + refused);
  }
}

TEST(ControlSph, TwoDimensionsShiftingAndOutOfRangeValuesAreRefused) {
  auto r = read_text(sph_deck("*CONTROL_SPH\n-1,,,2,,,,-5\n0,2,3,,4\n0,,,,,1\n"));
  EXPECT_EQ(r.messages,
            "deck.k:37: error: *CONTROL_SPH: field NCBS: -1 is out of range; expected NCBS >= 1\n"
            "deck.k:37: error: *CONTROL_SPH: field IDIM: IDIM = 2 is not built in crater yet (crater's SPH is 3D "
            "(IDIM 3, or 0 in a 3D model); 2D plane strain (2) and axisymmetric (-2) SPH are not built); supported: 3\n"
            "deck.k:37: error: *CONTROL_SPH: field MAXV: -5 is out of range; expected MAXV > 0\n"
            "deck.k:38: error: *CONTROL_SPH: field DERIV: 2 is out of range; expected 0 <= DERIV <= 1\n"
            "deck.k:38: error: *CONTROL_SPH: field INI: 3 is out of range; expected 0 <= INI <= 2\n"
            "deck.k:38: error: *CONTROL_SPH: field IEROD: 4 is out of range; expected 0 <= IEROD <= 3\n"
            "deck.k:39: error: *CONTROL_SPH: field ISHIFT: ISHIFT = 1 is not built in crater yet (the particle "
            "shifting algorithm (ISHIFT 1) is not built); supported: 0\n");
  r = read_text(sph_deck("*CONTROL_SPH\n\n\n\n1\n"));
  EXPECT_EQ(r.messages,
            "deck.k:40: error: *CONTROL_SPH: too many cards: this card follows the last card *CONTROL_SPH takes\n");
}

TEST(ControlSph, BoxidNamesADefineBox) {
  auto r = read_text(sph_deck("*CONTROL_SPH\n1,4\n"));
  EXPECT_EQ(r.messages, "deck.k:37: error: *CONTROL_SPH: field BOXID: box 4 is not defined (*DEFINE_BOX)\n");
  EXPECT_EQ(r->model.control_sph.box, kNone);
  // A box of a refused *DEFINE_BOX_ option is reported once, as unsupported.
  r = read_text(sph_deck("*DEFINE_BOX_LOCAL\n4,0,1,0,1,0,1\n*CONTROL_SPH\n1,4\n"));
  EXPECT_EQ(r.messages,
            "deck.k:36: error: 1 keyword that crater does not support:\n"
            "    *DEFINE_BOX_LOCAL at deck.k:36\n");
}

// ---------------------------------------------------------------------------------------------
// *DEFINE_BOX

TEST(DefineBox, FieldsTitleAndIndex) {
  auto r = read_text(sph_deck("*DEFINE_BOX_TITLE\ncore zone\n"
                              "$#   boxid       xmn       xmx       ymn       ymx       zmn       zmx\n"
                              "         5     -25.0      25.0     -30.0      30.0     -50.0       0.0\n"
                              "*DEFINE_BOX\n6\n"));
  EXPECT_EQ(r.messages, "");
  const auto& m = r->model;
  ASSERT_EQ(m.boxes.size(), 2u);
  const auto& b = m.boxes[0];
  EXPECT_EQ(b.id, 5);
  EXPECT_EQ(b.title, "core zone");
  EXPECT_DOUBLE_EQ(b.xmin, -25);
  EXPECT_DOUBLE_EQ(b.xmax, 25);
  EXPECT_DOUBLE_EQ(b.ymin, -30);
  EXPECT_DOUBLE_EQ(b.ymax, 30);
  EXPECT_DOUBLE_EQ(b.zmin, -50);
  EXPECT_DOUBLE_EQ(b.zmax, 0);
  EXPECT_TRUE(b.contains(0, 0, -50));
  EXPECT_FALSE(b.contains(0, 0, 0.5));
  // Blank bounds are 0: a box of one point.
  EXPECT_DOUBLE_EQ(m.boxes[1].xmin, 0);
  EXPECT_DOUBLE_EQ(m.boxes[1].zmax, 0);
  EXPECT_EQ(m.box_index.at(5), 0);
  EXPECT_EQ(m.box_index.at(6), 1);
}

TEST(DefineBox, EmptyBoxesAndDuplicateIdsAreErrors) {
  auto r = read_text(sph_deck("*DEFINE_BOX\n1,1,0,0,1,0,1\n*DEFINE_BOX\n2,0,1,2,1,3,-3\n*DEFINE_BOX\n1\n*DEFINE_BOX\n,0,1\n"));
  EXPECT_EQ(r.messages,
            "deck.k:37: error: *DEFINE_BOX: field XMX: XMN = 1 is above XMX = 0: the box is empty\n"
            "deck.k:39: error: *DEFINE_BOX: field YMX: YMN = 2 is above YMX = 1: the box is empty\n"
            "deck.k:39: error: *DEFINE_BOX: field ZMX: ZMN = 3 is above ZMX = -3: the box is empty\n"
            "deck.k:43: error: *DEFINE_BOX: field BOXID: required value is blank\n"
            "deck.k:41: error: *DEFINE_BOX: field BOXID: duplicate box id 1 (first defined at deck.k:37)\n");
}

// ---------------------------------------------------------------------------------------------
// *BOUNDARY_SPH_SYMMETRY_PLANE

TEST(BoundarySphSymmetryPlane, OnePlaneACardUntilTheNextKeyword) {
  auto r = read_text(sph_deck("*BOUNDARY_SPH_SYMMETRY_PLANE\n"
                              "$      vtx       vty       vtz       vhx       vhy       vhz\n"
                              "       0.0       0.0       0.0       1.0       0.0       0.0\n"
                              "\n"
                              "0,5,0,0,6,0\n"
                              "*BOUNDARY_SPH_SYMMETRY_PLANE\n1,2,3,1,2,4\n"));
  EXPECT_EQ(r.messages, "");
  const auto& p = r->model.sph_symmetry_planes;
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[0].tail, (std::array<double, 3>{0, 0, 0}));
  EXPECT_EQ(p[0].head, (std::array<double, 3>{1, 0, 0}));
  EXPECT_EQ(p[1].tail, (std::array<double, 3>{0, 5, 0}));
  EXPECT_EQ(p[1].head, (std::array<double, 3>{0, 6, 0}));
  EXPECT_EQ(p[2].tail, (std::array<double, 3>{1, 2, 3}));
  EXPECT_EQ(p[2].head, (std::array<double, 3>{1, 2, 4}));
  EXPECT_EQ(p[1].loc.line, 40);
}

// Generated includes (a plate's and an SPH projectile's) both state x = 0 and y = 0: a plane
// stated again is read once, whatever the point on it and the normal's length; the same plane
// facing the other way is another plane.
TEST(BoundarySphSymmetryPlane, APlaneStatedAgainIsOnePlane) {
  auto r = read_text(sph_deck("*BOUNDARY_SPH_SYMMETRY_PLANE\n0,0,0,1,0,0\n0,0,0,0,1,0\n"
                              "*BOUNDARY_SPH_SYMMETRY_PLANE\n0,0,0,1,0,0\n3,0,5,3,4,5\n0,0,0,-1,0,0\n0,0,1,1,0,1\n"));
  EXPECT_EQ(r.messages, "");
  const auto& p = r->model.sph_symmetry_planes;
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p[2].head, (std::array<double, 3>{-1, 0, 0}));
}

TEST(BoundarySphSymmetryPlane, AZeroLengthNormalIsAnError) {
  auto r = read_text(sph_deck("*BOUNDARY_SPH_SYMMETRY_PLANE\n1,1,1,1,1,1\n0,0,0\n"));
  const std::string msg =
      "error: *BOUNDARY_SPH_SYMMETRY_PLANE: field VHX: the normal from (VTX, VTY, VTZ) to (VHX, VHY, VHZ) has zero "
      "length: the plane has no orientation (the head must differ from the tail, on the body's side of the plane)\n";
  EXPECT_EQ(r.messages, "deck.k:37: " + msg + "deck.k:38: " + msg);
  EXPECT_TRUE(r->model.sph_symmetry_planes.empty());
}

// ---------------------------------------------------------------------------------------------
// *DATABASE_SPHOUT, *DATABASE_HISTORY_SPH, *DATABASE_HISTORY_SPH_SET

TEST(DatabaseSphout, IsAnAsciiDatabaseLikeTheOthers) {
  auto r = read_text(sph_deck("*DEFINE_CURVE\n3\n0,1e-3\n1,2e-3\n*DATABASE_SPHOUT\n$       dt    binary      lcur     ioopt\n"
                              "     1.e-4         3         3         2\n"));
  EXPECT_EQ(r.messages, "");
  const auto& o = r->model.outputs.sphout;
  EXPECT_TRUE(o.requested);
  EXPECT_DOUBLE_EQ(o.dt, 1e-4);
  EXPECT_EQ(o.lcur, 3);
  EXPECT_EQ(o.ioopt, 2);
  EXPECT_EQ(o.curve, 0);
  EXPECT_FALSE(r->model.outputs.glstat.requested);
  ASSERT_NE(no_effect(r, "DATABASE_SPHOUT", "BINARY"), nullptr);
  r = read_text(sph_deck("*DATABASE_SPHOUT\n1e-4,0,8\n"));
  EXPECT_EQ(r.messages, "deck.k:37: error: *DATABASE_SPHOUT: field LCUR: curve 8 is not defined (*DEFINE_CURVE)\n");
}

TEST(DatabaseHistorySph, IdsAndNodeSetsResolveToParticlesInRequestOrder) {
  auto r = read_text(sph_deck("*ELEMENT_SPH\n101,2,1e-3,108\n"
                              "*SET_NODE_LIST\n20\n107,102\n"
                              "*DATABASE_HISTORY_SPH\n"
                              "       105       101\n"
                              "       103       104       108       106       102       107       101       103\n"
                              "*DATABASE_HISTORY_SPH_SET\n20\n"));
  EXPECT_EQ(r.messages, "");
  const auto& o = r->model.outputs;
  ASSERT_EQ(o.history_sph.size(), 11u);
  EXPECT_FALSE(o.history_sph[0].is_set);
  EXPECT_EQ(o.history_sph[0].target, 105);
  EXPECT_TRUE(o.history_sph[10].is_set);
  EXPECT_EQ(o.history_sph[10].target, 20);
  // Particle indices (particle 101 is index 0), the set's in its own order; nothing goes to nodout.
  EXPECT_EQ(o.history_particles, (std::vector<model::Index>{4, 0, 2, 3, 7, 5, 1, 6, 0, 2, 6, 1}));
  EXPECT_TRUE(o.history_nodes.empty());
}

TEST(DatabaseHistorySph, AnIdThatIsNoParticleIsNamed) {
  auto r = read_text(sph_deck("*ELEMENT_SPH\n101,2,1e-3,104\n"
                              "*SET_NODE_LIST\n20\n101,105,1\n"
                              "*DATABASE_HISTORY_SPH\n101,105,999\n"
                              "*DATABASE_HISTORY_SPH_SET\n20,21\n"));
  EXPECT_EQ(r.messages,
            "deck.k:42: error: *DATABASE_HISTORY_SPH: field ID: node 105 is not an SPH particle (*ELEMENT_SPH)\n"
            "deck.k:42: error: *DATABASE_HISTORY_SPH: field ID: node 999 is not defined (*NODE)\n"
            "deck.k:44: error: *DATABASE_HISTORY_SPH_SET: field ID: node set 20: node 105 is not an SPH particle "
            "(*ELEMENT_SPH)\n"
            "deck.k:44: error: *DATABASE_HISTORY_SPH_SET: field ID: node set 20: node 1 is not an SPH particle "
            "(*ELEMENT_SPH)\n"
            "deck.k:44: error: *DATABASE_HISTORY_SPH_SET: field ID: node set 21 is not defined (*SET_NODE_...)\n");
  EXPECT_EQ(r->model.outputs.history_particles, (std::vector<model::Index>{0, 0}));
}

// ---------------------------------------------------------------------------------------------
// A public deck that uses them

TEST(SphKeywords, ThePublicIsphDeckIsReadUpToWhatIsNotBuilt) {
  // pydyna's incompressible-SPH example: its SPH cards are read, and what crater refuses in
  // them is the implicit incompressible form (the deck's other problems are its shells, rigid
  // parts and materials).
  auto r = read_deck(test::source_path("tests/public_decks/pydyna_isph/test_isph.k"));
  std::vector<std::string> other;
  for (const auto& g : r->diag.all())
    if (g.keyword.find("SPH") != std::string::npos || g.keyword == "DEFINE_BOX")
      other.push_back("*" + g.keyword + " " + g.field + ": " + g.message);
  EXPECT_EQ(other, (std::vector<std::string>{
                       "*CONTROL_SPH FORM: FORM = 13 is not built in crater yet (FORM 0 (standard), 1 (renormalized), "
                       "2 (symmetric) and 3 (symmetric renormalized) are built; LS-DYNA's 4 (tensor), 5-6 (fluid), 7-8 "
                       "(total Lagrangian), 9-10 (adaptive ASPH), 12 (moving least squares), 13 (implicit "
                       "incompressible) and 15-16 (enhanced fluid) are not); supported: 0, 1, 2, 3"}));
  EXPECT_EQ(r->model.sph_sections.size(), 3u);
  EXPECT_EQ(r->model.boxes.size(), 1u);
  EXPECT_EQ(r->model.control_sph.box, 0);
}

}  // namespace
}  // namespace crater::deck
