#include "meshes/summary_json.hpp"
#include "deck/number_text.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <unistd.h>

namespace crater::meshes {
namespace {

std::string quoted(const std::string& s) {
  std::string o = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') o += '\\', o += c;
    else if (c == '\n') o += "\\n";
    else if (static_cast<unsigned char>(c) < 0x20) o += ' ';
    else o += c;
  }
  return o + "\"";
}

}  // namespace

SummaryJson& SummaryJson::put(const std::string& key, std::string json) {
  for (auto& e : entries_)
    if (e.key == key) {
      e.json = std::move(json), e.nested.reset();
      return *this;
    }
  entries_.push_back({key, std::move(json), nullptr});
  return *this;
}

SummaryJson& SummaryJson::num(const std::string& key, double v) {
  if (!std::isfinite(v)) return put(key, "null");
  return put(key, deck::g_text(v, 10));
}
SummaryJson& SummaryJson::count(const std::string& key, std::int64_t v) { return put(key, std::to_string(v)); }
SummaryJson& SummaryJson::text(const std::string& key, const std::string& v) { return put(key, quoted(v)); }
SummaryJson& SummaryJson::flag(const std::string& key, bool v) { return put(key, v ? "true" : "false"); }

SummaryJson& SummaryJson::object(const std::string& key) {
  for (auto& e : entries_)
    if (e.key == key && e.nested) return *e.nested;
  entries_.push_back({key, "", std::make_shared<SummaryJson>()});
  return *entries_.back().nested;
}

std::string SummaryJson::value(const std::string& key) const {
  const auto dot = key.find('.');
  const std::string head = key.substr(0, dot);
  for (const auto& e : entries_) {
    if (e.key != head) continue;
    if (dot == std::string::npos) return e.nested ? e.nested->dump() : e.json;
    return e.nested ? e.nested->value(key.substr(dot + 1)) : "";
  }
  return "";
}

std::string SummaryJson::dump(int indent) const {
  const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
  std::string o = "{";
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const auto& e = entries_[i];
    o += (i ? ",\n" : "\n") + pad + quoted(e.key) + ": " + (e.nested ? e.nested->dump(indent + 2) : e.json);
  }
  return o + (entries_.empty() ? "}" : "\n" + std::string(static_cast<std::size_t>(indent), ' ') + "}");
}

void SummaryJson::write(const std::string& path) const {
  const std::string tmp = path + ".part" + std::to_string(getpid());
  {
    std::ofstream o(tmp, std::ios::binary);
    if (!o) throw std::runtime_error("cannot write '" + path + "'");
    o << dump() << "\n";
    if (!o.flush()) throw std::runtime_error("cannot write '" + path + "'");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw std::runtime_error("cannot write '" + path + "'");
}

}  // namespace crater::meshes
