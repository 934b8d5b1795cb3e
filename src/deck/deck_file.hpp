#pragma once
// The first stage of reading: files into keyword blocks. Handles what is common to every
// keyword — '*' lines, '$' comments, CRLF, *INCLUDE (in place, relative to the including
// file), *END — and nothing that depends on a keyword's meaning.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "deck/diagnostics.hpp"

namespace crater::deck {

struct CardLine {
  std::string text;  // without the line ending
  SourceLoc loc;
};

struct Block {
  std::string keyword;   // as written, uppercased, without '*': "SET_NODE_LIST_TITLE"
  std::string trailing;  // text after the keyword on its line
  SourceLoc loc;
  std::vector<CardLine> lines;  // data lines; comments dropped, blank lines kept
};

// A source of include files made on demand (meshes/mesh_cache.cpp registers one for cached mesh
// names). Asked before an *INCLUDE file is opened: returns false when `path` is not its kind of
// name; true when it made sure the file is there and current (`error` empty) or could not
// (`error` says why, and the *INCLUDE line gets the message).
using IncludeProvider = bool (*)(const std::string& path, std::string& error);
void set_include_provider(IncludeProvider provider);

// Reads `path` and everything it includes, in deck order. Problems (missing files, include
// cycles, data before the first keyword, characters that are not text) go to `diag`.
std::vector<Block> read_blocks(const std::string& path, SourceFiles& files, Diagnostics& diag);

// The same, handing each block to `sink` as soon as it is read, so that the blocks before an
// *INCLUDE have been handled when its file name is read: "&NAME" in a file name (NAME letters
// and digits) is replaced by `lookup(NAME)`, the parameter's value as text, and a name that
// `lookup` does not know is an error on the *INCLUDE line.
using BlockSink = std::function<void(const Block&)>;
using IncludeNameLookup = std::function<std::optional<std::string>(const std::string& name)>;
void read_blocks(const std::string& path, SourceFiles& files, Diagnostics& diag, const BlockSink& sink,
                 const IncludeNameLookup& lookup);

}  // namespace crater::deck
