#include "deck/deck_file.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "deck/fortran_number.hpp"

namespace crater::deck {
namespace fs = std::filesystem;

namespace {

IncludeProvider g_include_provider = nullptr;

struct IncludeFrame {
  std::string canonical;
  SourceLoc from;  // the *INCLUDE line that opened this file; file -1 for the main deck
};

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

class Reader {
 public:
  Reader(SourceFiles& files, Diagnostics& diag, const BlockSink& sink, const IncludeNameLookup& lookup)
      : files_(files), diag_(diag), sink_(sink), lookup_(lookup) {}

  void read_file(const fs::path& path, SourceLoc from) {
    std::error_code ec;
    fs::path canon = fs::weakly_canonical(path, ec);
    std::string key = ec ? path.lexically_normal().string() : canon.string();
    for (const auto& frame : chain_) {
      if (frame.canonical == key) {
        diag_.error(from, "INCLUDE", "FILENAME", "include cycle: " + describe_chain(from, path.string()));
        return;
      }
    }
    if (from.file >= 0 && g_include_provider) {
      std::string why;
      if (g_include_provider(path.string(), why) && !why.empty()) {
        diag_.error(from, "INCLUDE", "FILENAME", why);
        return;
      }
    }
    std::ifstream in(path, std::ios::binary);
    if (!in || fs::is_directory(path, ec)) {
      std::string msg = "cannot open '" + path.string() + "'";
      if (from.file >= 0) msg += " (include chain: " + describe_chain(from, path.string()) + ")";
      diag_.error(from, from.file >= 0 ? "INCLUDE" : "", from.file >= 0 ? "FILENAME" : "", msg);
      return;
    }
    const std::int32_t file = files_.add(path.string());
    chain_.push_back({key, from});
    const bool main_file = chain_.size() == 1;
    std::vector<Block> local;
    bool saw_keyword_line = false, reported_stray = false;
    std::string line;
    std::int32_t lineno = 0;
    while (std::getline(in, line)) {
      ++lineno;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      const SourceLoc loc{file, lineno};
      if (!line.empty() && line[0] == '$') continue;
      if (auto bad = std::find_if(line.begin(), line.end(), [](char c) {
            auto u = static_cast<unsigned char>(c);
            return u < 32 && c != '\t';
          });
          bad != line.end()) {
        diag_.error(loc, "", "",
                    "character code " + std::to_string(static_cast<int>(static_cast<unsigned char>(*bad))) +
                        " in column " + std::to_string(bad - line.begin() + 1) + " is not text");
        continue;
      }
      if (!line.empty() && line[0] == '*') {
        std::size_t end = line.find_first_of(" \t,", 1);
        Block b;
        b.keyword = upper(line.substr(1, end == std::string::npos ? std::string::npos : end - 1));
        b.trailing = end == std::string::npos ? "" : std::string(trim(line.substr(end)));
        b.loc = loc;
        if (!saw_keyword_line && main_file && b.keyword != "KEYWORD")
          diag_.error(loc, b.keyword, "", "a keyword deck must begin with *KEYWORD");
        saw_keyword_line = true;
        if (b.keyword == "END") break;
        local.push_back(std::move(b));
        continue;
      }
      if (local.empty()) {
        if (!trim(line).empty() && !reported_stray) {
          diag_.error(loc, "", "", "data line before the first keyword (keyword lines start with '*' in column 1)");
          reported_stray = true;
        }
        continue;
      }
      local.back().lines.push_back({std::move(line), loc});
    }
    if (!saw_keyword_line && main_file) diag_.error({file, 1}, "", "", "no keywords found: a keyword deck begins with *KEYWORD");
    for (const auto& b : local) {
      sink_(b);
      if (b.keyword == "INCLUDE") expand_include(b, path);
    }
    chain_.pop_back();
  }

 private:
  // *INCLUDE: one file name per card; a name ending in " +" continues on the next card.
  void expand_include(const Block& b, const fs::path& including) {
    std::string name;
    SourceLoc name_loc = b.loc;
    std::vector<std::pair<std::string, SourceLoc>> names;
    for (const auto& l : b.lines) {
      std::string_view t = trim(l.text);
      if (t.empty()) continue;
      if (name.empty()) name_loc = l.loc;
      if (t.size() >= 2 && t.substr(t.size() - 2) == " +") {
        name += trim(t.substr(0, t.size() - 2));
        continue;
      }
      name += t;
      names.emplace_back(std::move(name), name_loc);
      name.clear();
    }
    if (!name.empty()) names.emplace_back(std::move(name), name_loc);
    if (names.empty()) diag_.error(b.loc, "INCLUDE", "FILENAME", "no file name given");
    for (auto& [n, loc] : names) {
      if (!substitute(n, loc)) continue;
      fs::path p(n);
      if (p.is_relative()) p = including.parent_path() / p;
      read_file(p, loc);
    }
  }

  // "&NAME" in a file name: the parameter's value. False (reported) when one is not defined.
  bool substitute(std::string& name, SourceLoc loc) {
    std::string out;
    for (std::size_t i = 0; i < name.size(); ++i) {
      if (name[i] != '&') {
        out += name[i];
        continue;
      }
      std::size_t j = i + 1;
      while (j < name.size() && std::isalnum(static_cast<unsigned char>(name[j]))) ++j;
      const std::string param = name.substr(i + 1, j - i - 1);
      const auto value = param.empty() || !lookup_ ? std::nullopt : lookup_(param);
      if (!value) {
        diag_.error(loc, "INCLUDE", "FILENAME",
                    param.empty() ? "'&' in '" + name + "' names no parameter"
                                  : "parameter '" + param + "' in '" + name + "' is not defined (before this line)");
        return false;
      }
      out += *value;
      i = j - 1;
    }
    name = out;
    return true;
  }

  // "main.k:5 -> sub.k:7 -> missing.k": every *INCLUDE line that led to `path`.
  std::string describe_chain(SourceLoc from, const std::string& path) const {
    std::string s;
    for (std::size_t i = 1; i < chain_.size(); ++i) s += files_.where(chain_[i].from) + " -> ";
    if (from.file >= 0) s += files_.where(from) + " -> ";
    return s + path;
  }

  SourceFiles& files_;
  Diagnostics& diag_;
  const BlockSink& sink_;
  const IncludeNameLookup& lookup_;
  std::vector<IncludeFrame> chain_;
};

}  // namespace

void set_include_provider(IncludeProvider provider) { g_include_provider = provider; }

std::vector<Block> read_blocks(const std::string& path, SourceFiles& files, Diagnostics& diag) {
  std::vector<Block> out;
  read_blocks(path, files, diag, [&](const Block& b) { out.push_back(b); }, nullptr);
  return out;
}

void read_blocks(const std::string& path, SourceFiles& files, Diagnostics& diag, const BlockSink& sink,
                 const IncludeNameLookup& lookup) {
  Reader(files, diag, sink, lookup).read_file(path, SourceLoc{});
}

}  // namespace crater::deck
