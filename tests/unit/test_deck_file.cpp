// Reading files into keyword blocks: comments, case, CRLF, *INCLUDE, *END, stray data.
#include <gtest/gtest.h>

#include "deck/deck_file.hpp"
#include "support/test_support.hpp"

namespace crater::deck {
namespace {

using test::cube_deck;
using test::read_text;
using test::TempDir;

TEST(DeckFile, CommentsCaseAndTextAfterKeywords) {
  auto r = read_text("$ a comment before *KEYWORD\n*keyword 100m\n$ comment\n*Node  the nodes\n"
                     "$    nid               x\n       1             1.5\n*END\n");
  EXPECT_EQ(r.messages, "");
  ASSERT_EQ(r->model.nodes.size(), 1u);
  EXPECT_DOUBLE_EQ(r->model.nodes.x[0], 1.5);
  EXPECT_EQ(r->report.keywords.count("NODE"), 1u);
}

TEST(DeckFile, CrlfLineEndings) {
  std::string text = cube_deck();
  std::string crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  auto r = read_text(crlf);
  EXPECT_EQ(r.messages, "");
  EXPECT_EQ(r->model.nodes.size(), 8u);
  EXPECT_EQ(r->model.hexes.size(), 1u);
  EXPECT_EQ(r->model.parts.at(0).title, "cube");  // no '\r' left in text fields
}

TEST(DeckFile, EndStopsReading) {
  auto r = read_text(cube_deck() + "this is not read\n*NODE\n       9\n");
  EXPECT_EQ(r.messages, "");
  EXPECT_EQ(r->model.nodes.size(), 8u);
}

TEST(DeckFile, DeckMustStartWithKeyword) {
  auto r = read_text("*NODE\n       1\n*END\n");
  EXPECT_EQ(r.messages, "deck.k:1: error: *NODE: a keyword deck must begin with *KEYWORD\n");
  r = read_text("");
  EXPECT_EQ(r.messages, "deck.k:1: error: no keywords found: a keyword deck begins with *KEYWORD\n");
}

TEST(DeckFile, DataBeforeTheFirstKeywordInAnInclude) {
  TempDir dir;
  dir.write("part.k", "       1       0.0\n*NODE\n       1\n");
  const auto main = dir.write("main.k", "*KEYWORD\n*INCLUDE\npart.k\n*END\n");
  auto r = read_deck(main);
  EXPECT_EQ(r->diag.format_all(), dir.path().string() + "/part.k:1: error: data line before the first keyword "
                                                      "(keyword lines start with '*' in column 1)\n");
}

TEST(DeckFile, ControlCharactersAreNotText) {
  auto r = read_text(std::string("*KEYWORD\n*NODE\n       1\x01\n*END\n"));
  EXPECT_EQ(r.messages, "deck.k:3: error: character code 1 in column 9 is not text\n");
  r = read_text(std::string("*KEYWORD\n*NODE\n   \0   1\n*END\n", 29));
  EXPECT_EQ(r.messages, "deck.k:3: error: character code 0 in column 4 is not text\n");
}

TEST(DeckFile, IncludeRelativeToTheIncludingFileAcrossThreeFiles) {
  // main.k includes mesh/nodes.k, which includes elements.k from its own folder, which
  // includes ../model.k: each relative to the file that names it.
  TempDir dir;
  const std::string cube = cube_deck();
  const auto nodes_begin = cube.find("*NODE"), elems_begin = cube.find("*ELEMENT_SOLID"), part_begin = cube.find("*PART");
  dir.write("mesh/nodes.k", "*KEYWORD\n" + cube.substr(nodes_begin, elems_begin - nodes_begin) + "*INCLUDE\nelements.k\n*END\n");
  dir.write("mesh/elements.k", cube.substr(elems_begin, part_begin - elems_begin) + "*INCLUDE\n../model.k\n");
  dir.write("model.k", cube.substr(part_begin));
  const auto main = dir.write("main.k", "*KEYWORD\n*INCLUDE\nmesh/nodes.k\n*END\n");
  auto r = read_deck(main);
  EXPECT_EQ(r->diag.format_all(), "");
  EXPECT_EQ(r->files.size(), 4u);
  EXPECT_EQ(r->model.nodes.size(), 8u);
  EXPECT_EQ(r->model.hexes.size(), 1u);
  EXPECT_EQ(r->model.materials.size(), 1u);
  // Locations name the file each card came from.
  EXPECT_EQ(r->files.where(r->model.hexes.loc[0]), (dir.path() / "mesh/elements.k").string() + ":2");
}

TEST(DeckFile, IncludeNameContinuedOnTheNextLine) {
  TempDir dir;
  dir.write("a_rather_long_folder_name/mesh.k", "*NODE\n       1\n");
  const auto main = dir.write("main.k", "*KEYWORD\n*INCLUDE\na_rather_long_folder_name/ +\nmesh.k\n*END\n");
  auto r = read_deck(main);
  EXPECT_EQ(r->diag.format_all(), "");
  EXPECT_EQ(r->model.nodes.size(), 1u);
}

TEST(DeckFile, IncludeNameTakesParametersDefinedAboveIt) {
  // "&NAME" in a file name is the parameter's value (a number as %.10g, --set overriding the
  // deck's); the name ends at the first character that is no letter or digit.
  TempDir dir;
  dir.write("mesh_dx=2_n=3.k", "*NODE\n       1\n");
  dir.write("mesh_dx=0.5_n=3.k", "*NODE\n       1\n       2\n");
  const auto main = dir.write("main.k", "*KEYWORD\n*PARAMETER\nR DX       2.0\nI N        3\n*INCLUDE\nmesh_dx=&DX_n=&N.k\n*END\n");
  auto r = read_deck(main);
  EXPECT_EQ(r->diag.format_all(), "");
  EXPECT_EQ(r->model.nodes.size(), 1u);
  auto s = read_deck(main, {{"DX", "5e-1"}});
  EXPECT_EQ(s->diag.format_all(), "");
  EXPECT_EQ(s->model.nodes.size(), 2u);
  // Used before it is defined: an error on the *INCLUDE line that names the parameter.
  const auto early = dir.write("early.k", "*KEYWORD\n*INCLUDE\nmesh_dx=&DX_n=3.k\n*PARAMETER\nR DX 2.0\n*END\n");
  auto e = read_deck(early);
  const std::string m = e->diag.format_all();
  EXPECT_NE(m.find("early.k:3: error: *INCLUDE: field FILENAME: parameter 'DX' in 'mesh_dx=&DX_n=3.k' is not "
                   "defined (before this line)"),
            std::string::npos)
      << m;
}

TEST(DeckFile, MissingIncludeNamesTheChain) {
  TempDir dir;
  dir.write("a.k", "*KEYWORD\n*INCLUDE\nmissing.k\n");
  const auto main = dir.write("main.k", "*KEYWORD\n*INCLUDE\na.k\n*END\n");
  auto r = read_deck(main);
  const std::string d = dir.path().string() + "/";
  EXPECT_EQ(r->diag.format_all(), d + "a.k:3: error: *INCLUDE: field FILENAME: cannot open '" + d +
                                      "missing.k' (include chain: " + d + "main.k:3 -> " + d + "a.k:3 -> " + d +
                                      "missing.k)\n");
}

TEST(DeckFile, IncludeCycleIsAnErrorNotAHang) {
  TempDir dir;
  dir.write("a.k", "*KEYWORD\n*INCLUDE\nb.k\n");
  dir.write("b.k", "*KEYWORD\n*INCLUDE\na.k\n");
  const auto main = dir.write("main.k", "*KEYWORD\n*INCLUDE\na.k\n*END\n");
  auto r = read_deck(main);
  const std::string d = dir.path().string() + "/";
  EXPECT_EQ(r->diag.format_all(), d + "b.k:3: error: *INCLUDE: field FILENAME: include cycle: " + d + "main.k:3 -> " + d +
                                      "a.k:3 -> " + d + "b.k:3 -> " + d + "a.k\n");
}

TEST(DeckFile, MissingMainDeck) {
  auto r = read_deck("/nonexistent/deck.k");
  EXPECT_EQ(r->diag.format_all(), "command line: error: cannot open '/nonexistent/deck.k'\n");
}

}  // namespace
}  // namespace crater::deck
