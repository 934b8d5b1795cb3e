#pragma once
// The summary a generator writes beside its mesh: an ordered JSON object of numbers, text and
// nested objects (counts, volumes, masses, the smallest time step, what the checks found).
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace crater::meshes {

class SummaryJson {
 public:
  SummaryJson& num(const std::string& key, double v);
  SummaryJson& count(const std::string& key, std::int64_t v);
  SummaryJson& text(const std::string& key, const std::string& v);
  SummaryJson& flag(const std::string& key, bool v);
  // A nested object under `key`, created on first use.
  SummaryJson& object(const std::string& key);
  // The value written for `key` (nested keys as "a.b"), as JSON text; empty when absent.
  std::string value(const std::string& key) const;

  std::string dump(int indent = 0) const;
  // Throws std::runtime_error naming the path when it cannot be written.
  void write(const std::string& path) const;

 private:
  struct Entry {
    std::string key, json;                 // json: the value's text, for scalars
    std::shared_ptr<SummaryJson> nested;   // or a nested object
  };
  SummaryJson& put(const std::string& key, std::string json);
  std::vector<Entry> entries_;
};

}  // namespace crater::meshes
