#include "deck/reader.hpp"

#include <algorithm>

#include "deck/deck_file.hpp"
#include "deck/fortran_number.hpp"
#include "deck/keyword.hpp"
#include "deck/number_text.hpp"
#include "model/resolve.hpp"

namespace crater::deck {

namespace {

// The family of ids an unsupported keyword defines, if its first field is such an id.
std::string id_family(const std::string& keyword) {
  for (const char* f :
       {"SET_NODE", "SET_PART", "SET_SOLID", "SET_SEGMENT", "DEFINE_CURVE", "DEFINE_BOX", "SECTION", "EOS", "PART", "MAT"})
    if (keyword.rfind(f, 0) == 0) return f;
  return "";
}

// Remembers the id an unsupported keyword defines, so that a part using an unsupported
// material is reported once (the keyword), not twice (the keyword and a "missing" material).
void note_refused_id(const Block& b, model::Model& m) {
  const std::string family = id_family(b.keyword);
  if (family.empty()) return;
  // *PART-like keywords and _TITLE options put a heading before the id card.
  std::size_t skip = (family == "PART" || b.keyword.ends_with("_TITLE")) ? 1 : 0;
  for (const auto& l : b.lines) {
    if (skip > 0) {
      --skip;
      continue;
    }
    std::string_view t = l.text;
    std::size_t comma = t.find(',');
    std::string_view first = comma != std::string_view::npos ? t.substr(0, comma) : t.substr(0, std::min<std::size_t>(10, t.size()));
    if (auto id = parse_integer(trim(first))) m.refused_ids[family].insert(*id);
    return;
  }
}

}  // namespace

std::unique_ptr<DeckResult> read_deck(const std::string& path, const Overrides& overrides) {
  auto r = std::make_unique<DeckResult>();
  r->path = path;
  for (const auto& [name, value] : overrides) r->params.add_override(name, value);

  const auto& registry = KeywordRegistry::instance();

  // Unknown keywords are gathered into one message, so a user sees at once everything a deck
  // needs that crater does not have.
  struct Unknown {
    std::string keyword;
    SourceLoc first;
    int count = 0;
  };
  std::vector<Unknown> unknown;
  // Each block is handled as it is read, so an *INCLUDE's file name sees the parameters
  // defined above it.
  const auto handle = [&](const Block& b) {
    auto match = registry.find(b.keyword);
    if (!match.spec) {
      note_refused_id(b, r->model);
      auto it = std::find_if(unknown.begin(), unknown.end(), [&](const Unknown& u) { return u.keyword == b.keyword; });
      if (it == unknown.end()) unknown.push_back({b.keyword, b.loc, 1});
      else ++it->count;
      return;
    }
    // A lone '+' or '%' after the keyword switches its cards to LS-DYNA's long (20-column) or
    // i10 layout; reading them in standard columns would misread every field.
    if (b.trailing == "+" || b.trailing == "%") {
      r->diag.error(b.loc, match.spec->name, "",
                    std::string("the '") + b.trailing + "' format suffix (" +
                        (b.trailing == "+" ? "long, 20-column fields" : "i10 ids") +
                        ") is not built; write the cards in standard columns or with commas");
      return;
    }
    KeywordContext ctx(b, *match.spec, match, r->model, r->params, r->diag, r->report, r->files);
    match.spec->handler(ctx);
    ctx.finish();
  };
  // A parameter in a file name as its value's text: a number as %.10g (the mesh cache's form).
  const auto lookup = [&](const std::string& name) -> std::optional<std::string> {
    const Parameter* p = r->params.find(name);
    if (!p) return std::nullopt;
    if (p->type == ParamType::Character) return p->text;
    return g_text(p->value, 10);
  };
  read_blocks(path, r->files, r->diag, handle, lookup);
  if (!unknown.empty()) {
    std::string msg = std::to_string(unknown.size()) + " keyword" + (unknown.size() > 1 ? "s" : "") +
                      " that crater does not support:";
    for (const auto& u : unknown) {
      msg += "\n    *" + u.keyword + " at " + r->files.where(u.first);
      if (u.count > 1) msg += " (and " + std::to_string(u.count - 1) + " more)";
    }
    r->diag.error(unknown.front().first, "", "", msg);
  }
  for (const auto& o : r->params.overrides())
    if (!o.used)
      r->diag.error(SourceLoc{}, "PARAMETER", o.name,
                    "--set " + o.name + "=" + o.value + ": the deck defines no parameter " + o.name);

  // References are checked even when cards had errors: all of a deck's problems in one pass.
  model::resolve(r->model, r->diag);
  return r;
}

}  // namespace crater::deck
