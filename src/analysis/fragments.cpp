#include "analysis/fragments.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace crater::analysis {
namespace {

struct UnionFind {
  std::vector<std::size_t> up;
  explicit UnionFind(std::size_t n) : up(n) { std::iota(up.begin(), up.end(), std::size_t{0}); }
  std::size_t find(std::size_t i) {
    while (up[i] != i) i = up[i] = up[up[i]];
    return i;
  }
  void join(std::size_t a, std::size_t b) {
    a = find(a), b = find(b);
    if (a != b) up[std::max(a, b)] = std::min(a, b);  // the lower index roots: order-independent
  }
};

}  // namespace

FragmentResult find_fragments(const std::vector<std::array<double, 3>>& x, const std::vector<double>& mass,
                              const std::vector<double>& volume, const std::vector<std::uint8_t>& anchored, double link) {
  const std::size_t n = x.size();
  UnionFind uf(n);
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells;
  auto key = [](std::int64_t i, std::int64_t j, std::int64_t k) {
    return (static_cast<std::uint64_t>(i & 0x1fffff) << 42) | (static_cast<std::uint64_t>(j & 0x1fffff) << 21) |
           static_cast<std::uint64_t>(k & 0x1fffff);
  };
  auto cell = [&](double v) { return static_cast<std::int64_t>(std::floor(v / link)); };
  for (std::size_t p = 0; p < n; ++p) cells[key(cell(x[p][0]), cell(x[p][1]), cell(x[p][2]))].push_back(p);
  const double link2 = link * link;
  for (std::size_t p = 0; p < n; ++p) {
    const std::int64_t ci = cell(x[p][0]), cj = cell(x[p][1]), ck = cell(x[p][2]);
    for (std::int64_t di = -1; di <= 1; ++di)
      for (std::int64_t dj = -1; dj <= 1; ++dj)
        for (std::int64_t dk = -1; dk <= 1; ++dk) {
          auto it = cells.find(key(ci + di, cj + dj, ck + dk));
          if (it == cells.end()) continue;
          for (std::size_t q : it->second) {
            if (q <= p) continue;
            const double dx = x[p][0] - x[q][0], dy = x[p][1] - x[q][1], dz = x[p][2] - x[q][2];
            if (dx * dx + dy * dy + dz * dz < link2) uf.join(p, q);
          }
        }
  }
  // Groups by root, in order of their first particle.
  std::unordered_map<std::size_t, std::size_t> group_of_root;
  std::vector<Fragment> groups;
  std::vector<std::array<double, 6>> box;
  std::vector<std::uint8_t> anchor;
  for (std::size_t p = 0; p < n; ++p) {
    const std::size_t r = uf.find(p);
    auto [it, fresh] = group_of_root.emplace(r, groups.size());
    if (fresh) {
      groups.emplace_back();
      box.push_back({x[p][0], x[p][0], x[p][1], x[p][1], x[p][2], x[p][2]});
      anchor.push_back(0);
    }
    const std::size_t g = it->second;
    auto& f = groups[g];
    ++f.particles, f.mass += mass[p], f.volume += volume[p];
    for (std::size_t a = 0; a < 3; ++a) {
      f.centre[a] += mass[p] * x[p][a];
      box[g][2 * a] = std::min(box[g][2 * a], x[p][a]), box[g][2 * a + 1] = std::max(box[g][2 * a + 1], x[p][a]);
    }
    if (!anchored.empty() && anchored[p]) anchor[g] = 1;
  }
  FragmentResult out;
  std::size_t heaviest = 0;
  bool any_anchor = false;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    any_anchor = any_anchor || anchor[g];
    if (groups[g].mass > groups[heaviest].mass) heaviest = g;
  }
  for (std::size_t g = 0; g < groups.size(); ++g) {
    auto& f = groups[g];
    for (auto& c : f.centre) c /= f.mass > 0 ? f.mass : 1;
    f.extent = std::max({box[g][1] - box[g][0], box[g][3] - box[g][2], box[g][5] - box[g][4]});
    f.equivalent_diameter = std::cbrt(6 * f.volume / std::acos(-1.0));
    const bool plate = any_anchor ? anchor[g] != 0 : g == heaviest;
    if (plate) out.plate_mass += f.mass, out.plate_particles += f.particles;
    else out.fragments.push_back(f);
  }
  std::stable_sort(out.fragments.begin(), out.fragments.end(), [](const Fragment& a, const Fragment& b) { return a.mass > b.mass; });
  return out;
}

bool plug_through(const FragmentResult& r, const std::array<double, 3>& dir, double front, double thickness,
                  double projectile_mass) {
  for (const auto& f : r.fragments) {
    const double depth = f.centre[0] * dir[0] + f.centre[1] * dir[1] + f.centre[2] * dir[2] - front;
    if (depth > thickness && f.mass >= 0.5 * projectile_mass) return true;
  }
  return false;
}

}  // namespace crater::analysis
