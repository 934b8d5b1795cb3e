#include "meshes/mesh_kind.hpp"

#include <cstdio>
#include <stdexcept>

#include "deck/fortran_number.hpp"
#include "deck/number_text.hpp"

namespace crater::meshes {
namespace {

std::vector<MeshKind>& registry() {
  static std::vector<MeshKind> kinds;
  return kinds;
}

std::string canonical_real(const std::string& name, const std::string& v) {
  const auto x = deck::parse_fortran_real(deck::trim(v));
  if (!x) throw std::invalid_argument("--" + name + " " + v + ": not a number");
  return deck::g_text(*x == 0 ? 0.0 : *x, 10);  // -0 names the same mesh as 0
}

// The value as the cache names it; throws naming the parameter when it does not parse.
std::string canonical_value(const ParamSpec& s, const std::string& v) {
  if (v == "auto" && s.fallback == "auto") return v;
  switch (s.type) {
    case ParamType::real: return canonical_real(s.name, v);
    case ParamType::integer: {
      const auto i = deck::parse_integer(deck::trim(v));
      if (!i) throw std::invalid_argument("--" + s.name + " " + v + ": not an integer");
      return std::to_string(*i);
    }
    case ParamType::choice:
      for (const auto& c : s.choices)
        if (c == v) return v;
      {
        std::string all;
        for (const auto& c : s.choices) all += (all.empty() ? "" : ", ") + c;
        throw std::invalid_argument("--" + s.name + " " + v + ": must be one of " + all);
      }
    case ParamType::reals3: {
      std::string out, rest = v;
      for (int k = 0; k < 3; ++k) {
        const auto x = rest.find('x');
        if ((k < 2) == (x == std::string::npos))
          throw std::invalid_argument("--" + s.name + " " + v + ": needs three numbers as AxBxC");
        out += (k ? "x" : "") + canonical_real(s.name, rest.substr(0, x));
        rest = x == std::string::npos ? "" : rest.substr(x + 1);
      }
      return out;
    }
    case ParamType::path:
      if (v.empty()) throw std::invalid_argument("--" + s.name + ": needs a file name");
      return v;
  }
  return v;
}

}  // namespace

RegisterMeshKind::RegisterMeshKind(MeshKind k) { registry().push_back(std::move(k)); }
const std::vector<MeshKind>& mesh_kinds() { return registry(); }
const MeshKind* find_mesh_kind(const std::string& name) {
  for (const auto& k : registry())
    if (k.name == name) return &k;
  return nullptr;
}

MeshParams::MeshParams(const std::vector<ParamSpec>& specs) : specs_(&specs) {
  for (const auto& s : specs) values_[s.name] = s.fallback;
}

const ParamSpec& MeshParams::spec(const std::string& name) const {
  for (const auto& s : *specs_)
    if (s.name == name) return s;
  throw std::invalid_argument("unknown parameter --" + name);
}

void MeshParams::set(const std::string& name, const std::string& value) { values_[name] = canonical_value(spec(name), value); }
bool MeshParams::is_default(const std::string& name) const { return text(name) == spec(name).fallback; }

const std::string& MeshParams::text(const std::string& name) const {
  spec(name);
  return values_.at(name);
}

double MeshParams::real(const std::string& name) const {
  if (is_auto(name)) throw std::logic_error("--" + name + " is auto: the generator resolves it");
  return *deck::parse_fortran_real(text(name));
}
std::int64_t MeshParams::integer(const std::string& name) const {
  if (is_auto(name)) throw std::logic_error("--" + name + " is auto: the generator resolves it");
  return *deck::parse_integer(text(name));
}
std::array<double, 3> MeshParams::reals3(const std::string& name) const {
  const std::string& t = text(name);
  const auto a = t.find('x'), b = t.find('x', a + 1);
  return {*deck::parse_fortran_real(t.substr(0, a)), *deck::parse_fortran_real(t.substr(a + 1, b - a - 1)),
          *deck::parse_fortran_real(t.substr(b + 1))};
}

std::string MeshParams::canonical() const {
  std::string o;
  for (const auto& s : *specs_) o += s.name + "=" + values_.at(s.name) + ";";
  return o;
}

}  // namespace crater::meshes
