#pragma once
// Helpers of the mesh generators' tests: a registered kind, a parameter set, a summary number.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <string>
#include <utility>

#include "meshes/mesh_kind.hpp"

namespace crater::test {

inline const meshes::MeshKind& mesh_kind(const char* name) {
  const auto* k = meshes::find_mesh_kind(name);
  EXPECT_NE(k, nullptr) << name;
  return *k;
}

inline meshes::MeshParams mesh_params(const meshes::MeshKind& kind,
                                      std::initializer_list<std::pair<const char*, const char*>> set) {
  meshes::MeshParams p(kind.params);
  for (const auto& [k, v] : set) p.set(k, v);
  return p;
}

// A number of the summary ("volumes.model"): a test failure and NaN when it is absent.
inline double summary_number(const meshes::SummaryJson& s, const std::string& key) {
  const std::string v = s.value(key);
  EXPECT_FALSE(v.empty()) << key;
  return v.empty() ? NAN : std::stod(v);
}

}  // namespace crater::test
