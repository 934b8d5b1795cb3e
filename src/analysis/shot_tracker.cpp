#include "analysis/shot_tracker.hpp"
#include "deck/number_text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace crater::analysis {
namespace {

double dot(const std::array<double, 3>& a, const std::array<double, 3>& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// A JSON number: null where there is none.
std::string num(double v) { return std::isfinite(v) ? deck::g_text(v, 10) : "null"; }

constexpr double kFullyDamaged = 0.99;

}  // namespace

ShotTracker::ShotTracker(const model::Model& m, const solver::ExplicitSolver& solver, const solver::State& s, const ShotOptions& o)
    : m_(m), solver_(solver), o_(o) {
  const auto& nd = s.nodes;
  std::vector<int> node_part(nd.n, -1);
  for (std::size_t e = 0; e < s.hexes.n; ++e)
    for (std::size_t a = 0; a < 8; ++a) {
      auto& p = node_part[static_cast<std::size_t>(s.hexes.conn[8 * e + a])];
      if (p < 0) p = s.hexes.part[e];
    }
  for (std::size_t k = 0; k < s.particles.n; ++k) node_part[static_cast<std::size_t>(s.particles.node[k])] = s.particles.part[k];

  is_projectile_part_.assign(m.parts.size(), 0);
  if (!o.projectile_parts.empty()) {
    for (long long id : o.projectile_parts) {
      std::size_t p = 0;
      while (p < m.parts.size() && m.parts[p].id != id) ++p;
      if (p == m.parts.size()) throw std::runtime_error("--projectile " + std::to_string(id) + ": no such part");
      is_projectile_part_[p] = 1;
    }
  } else {
    for (std::size_t i = 0; i < nd.n; ++i)
      if (node_part[i] >= 0 && (nd.vx[i] != 0 || nd.vy[i] != 0 || nd.vz[i] != 0)) is_projectile_part_[static_cast<std::size_t>(node_part[i])] = 1;
  }
  for (std::size_t p = 0; p < m.parts.size(); ++p)
    if (is_projectile_part_[p]) projectile_ids_.push_back(m.parts[p].id);
  if (projectile_ids_.empty()) {
    why_inactive_ = "no part moves at t = 0 (name the projectile with --projectile PART)";
    return;
  }
  std::array<double, 3> momentum{}, centre{};
  double mass = 0;
  bool any_target = false;
  for (std::size_t i = 0; i < nd.n; ++i) {
    if (node_part[i] < 0) continue;
    if (!is_projectile_part_[static_cast<std::size_t>(node_part[i])]) {
      any_target = true;
      continue;
    }
    projectile_nodes_.push_back(i);
    const double w = nd.mass[i];
    mass += w;
    momentum[0] += w * nd.vx[i], momentum[1] += w * nd.vy[i], momentum[2] += w * nd.vz[i];
    centre[0] += w * nd.x[i], centre[1] += w * nd.y[i], centre[2] += w * nd.z[i];
  }
  const double p = std::sqrt(dot(momentum, momentum));
  if (projectile_nodes_.empty() || !(mass > 0)) {
    why_inactive_ = "the projectile parts have no mass";
    return;
  }
  if (!any_target) {
    why_inactive_ = "every part is the projectile: there is no target";
    return;
  }
  if (!(p > 0) && !o.direction) {
    why_inactive_ = "the projectile does not move at t = 0: no line of flight (give --direction)";
    return;
  }
  const std::array<double, 3> flight = o.direction ? *o.direction : momentum;
  const double flight_length = std::sqrt(dot(flight, flight));
  if (!(flight_length > 0)) throw std::runtime_error("--direction: the line of flight has zero length");
  for (std::size_t a = 0; a < 3; ++a) {
    dir_[a] = flight[a] / flight_length, axis_point_[a] = centre[a] / mass;
    if (std::fabs(dir_[a]) < 1e-12) dir_[a] = 0;
  }
  // A symmetry plane along the line of flight holds the axis: a half or quarter projectile's
  // centre of mass is off it. (The generated plates state their planes for the particles.)
  for (const auto& sp : m.sph_symmetry_planes) {
    std::array<double, 3> nrm{sp.head[0] - sp.tail[0], sp.head[1] - sp.tail[1], sp.head[2] - sp.tail[2]};
    const double len = std::sqrt(dot(nrm, nrm));
    for (auto& c : nrm) c /= len;
    if (std::fabs(dot(nrm, dir_)) > 1e-9) continue;
    const double off = dot({axis_point_[0] - sp.tail[0], axis_point_[1] - sp.tail[1], axis_point_[2] - sp.tail[2]}, nrm);
    for (std::size_t a = 0; a < 3; ++a) axis_point_[a] -= off * nrm[a];
  }
  impact_speed_ = dot(momentum, dir_) / mass;
  projectile_mass_ = mass;
  double front = std::numeric_limits<double>::infinity(), rear = -front, lo = front, hi = -front;
  for (std::size_t i = 0; i < nd.n; ++i) {
    if (node_part[i] < 0) continue;
    const std::array<double, 3> x{nd.x[i], nd.y[i], nd.z[i]};
    const double sx = dot(x, dir_);
    if (is_projectile_part_[static_cast<std::size_t>(node_part[i])]) {
      lo = std::min(lo, sx), hi = std::max(hi, sx);
      const std::array<double, 3> d{x[0] - axis_point_[0], x[1] - axis_point_[1], x[2] - axis_point_[2]};
      const double along = dot(d, dir_);
      radius_ = std::max(radius_, std::sqrt(std::max(0.0, dot(d, d) - along * along)));
    } else {
      front = std::min(front, sx), rear = std::max(rear, sx);
      target_mass_ += nd.mass[i];
    }
  }
  front_ = o.impact_face ? *o.impact_face : front;
  thickness_ = rear - front_;
  length_ = hi - lo;
  ShotCriteria c;
  c.impact_speed = impact_speed_, c.thickness = thickness_, c.length = length_;
  c.stop_fraction = o.stop_fraction, c.stop_window = o.stop_window;
  judge_ = std::make_unique<ShotJudge>(c);
  tracer_dt_ = o.tracer_interval > 0 ? o.tracer_interval
               : m.outputs.glstat.requested && m.outputs.glstat.dt > 0 ? m.outputs.glstat.dt
                                                                        : m.termination.endtim / 1000;
  active_ = true;
}

ShotTracker::~ShotTracker() {
  if (tracers_) std::fclose(tracers_);
}

ShotSample ShotTracker::sample(const solver::State& s, std::array<double, 3>& nose, std::array<double, 3>& v) const {
  const auto& nd = s.nodes;
  ShotSample out;
  out.time = s.time;
  double deepest = -std::numeric_limits<double>::infinity(), rearmost = -deepest, mass = 0;
  v = {0, 0, 0};
  for (auto i : projectile_nodes_) {
    if (!nd.active[i]) continue;
    const std::array<double, 3> x{nd.x[i], nd.y[i], nd.z[i]};
    const double sx = dot(x, dir_) - front_;
    if (sx > deepest) deepest = sx, nose = x;
    rearmost = std::min(rearmost, sx);
    const auto vi = solver_.velocity_at_step(i);
    const double w = nd.mass[i];
    mass += w;
    for (std::size_t a = 0; a < 3; ++a) v[a] += w * vi[a];
  }
  if (mass > 0)
    for (auto& c : v) c /= mass;
  out.nose = std::isfinite(deepest) ? deepest : 0;
  out.tail = std::isfinite(rearmost) ? rearmost : 0;
  out.velocity = dot(v, dir_);
  return out;
}

std::string ShotTracker::on_step(const solver::State& s) {
  if (!active_) return {};
  std::array<double, 3> nose{}, v{};
  const ShotSample smp = sample(s, nose, v);
  const std::string over = judge_->feed(smp);
  if (tracers_ && (s.time >= next_tracer_ || !over.empty())) {
    std::fprintf(tracers_, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%.10g\n", s.time, nose[0], nose[1], nose[2],
                 std::max(0.0, smp.nose), smp.tail, smp.velocity, v[0], v[1], v[2]);
    std::fflush(tracers_);
    while (next_tracer_ <= s.time) next_tracer_ += tracer_dt_;
  }
  if (!over.empty() && over_.empty()) over_ = over;
  return o_.end_when_over ? over : std::string();
}

void ShotTracker::open_tracers(const std::string& dir, bool resume) {
  if (!active_) return;
  const std::string path = dir + "/tracers.csv";
  tracers_ = std::fopen(path.c_str(), resume ? "a" : "w");
  if (!tracers_) throw std::runtime_error("cannot write '" + path + "'");
  if (!resume) std::fprintf(tracers_, "time,nose_x,nose_y,nose_z,depth,tail,velocity,vx,vy,vz\n");
}

bool ShotTracker::perforated() const { return (judge_ && judge_->perforated()) || plug_; }

void ShotTracker::finish(const solver::State& s) {
  if (!active_ || finished_) return;
  finished_ = true;
  const auto& setup = solver_.setup();
  const auto& nd = s.nodes;
  int damage_name = -1;
  for (std::size_t k = 0; k < setup.part_history_names.size(); ++k)
    if (setup.part_history_names[k] == "damage") damage_name = static_cast<int>(k);
  auto damaged = [&](std::int32_t part, const std::vector<double>& history, std::size_t offset) {
    if (damage_name < 0) return false;
    const int slot = setup.history_slot[static_cast<std::size_t>(part)][static_cast<std::size_t>(damage_name)];
    return slot >= 0 && history[offset + static_cast<std::size_t>(slot)] >= kFullyDamaged;
  };
  auto initial = [&](std::size_t node) {
    const auto mi = static_cast<std::size_t>(setup.order.model_of_node[node]);
    return std::array<double, 3>{m_.nodes.x[mi], m_.nodes.y[mi], m_.nodes.z[mi]};
  };
  auto place = [&](const std::array<double, 3>& x0, double mass, bool gone) {
    const std::array<double, 3> d{x0[0] - axis_point_[0], x0[1] - axis_point_[1], x0[2] - axis_point_[2]};
    const double along = dot(d, dir_);
    TargetPoint t;
    t.s0 = dot(x0, dir_) - front_;
    t.r0 = std::sqrt(std::max(0.0, dot(d, d) - along * along));
    t.mass = mass, t.gone = gone;
    return t;
  };
  // Fragments among the target's active particles, where they are now.
  std::vector<std::array<double, 3>> x;  // the target's particles still computed
  std::vector<double> mass, volume;
  std::vector<std::uint8_t> anchored;
  double mean_volume = 0;
  for (std::size_t k = 0; k < s.particles.n; ++k) {
    if (is_projectile_part_[static_cast<std::size_t>(s.particles.part[k])] || !s.particles.active[k]) continue;
    const auto i = static_cast<std::size_t>(s.particles.node[k]);
    x.push_back({nd.x[i], nd.y[i], nd.z[i]});
    mass.push_back(nd.mass[i]);
    volume.push_back(s.particles.rho[k] > 0 ? nd.mass[i] / s.particles.rho[k] : 0.0);
    anchored.push_back(nd.owner[i] == solver::Nodes::kTiedSlave ? 1 : 0);
    mean_volume += volume.back();
  }
  if (!x.empty()) {
    mean_volume /= static_cast<double>(x.size());
    fragments_ = find_fragments(x, mass, volume, anchored, 1.5 * std::cbrt(mean_volume));
  }
  std::vector<TargetPoint> points;
  for (std::size_t e = 0; e < s.hexes.n; ++e) {
    if (is_projectile_part_[static_cast<std::size_t>(s.hexes.part[e])]) continue;
    std::array<double, 3> c{};
    for (std::size_t a = 0; a < 8; ++a) {
      const auto x0 = initial(static_cast<std::size_t>(s.hexes.conn[8 * e + a]));
      for (std::size_t k = 0; k < 3; ++k) c[k] += x0[k] / 8;
    }
    const bool gone = s.hexes.eroded[e] || damaged(s.hexes.part[e], s.hexes.history, s.hexes.history_offset[e]);
    points.push_back(place(c, s.hexes.mass[e], gone));
  }
  // A particle is gone when deactivated, fully damaged, or away from the plate: farther from
  // the target's original extent along the flight than a spacing (ejecta and fragments).
  const double spacing = std::cbrt(std::max(mean_volume, 0.0));
  double ejected = 0;
  for (std::size_t k = 0; k < s.particles.n; ++k) {
    if (is_projectile_part_[static_cast<std::size_t>(s.particles.part[k])]) continue;
    const auto i = static_cast<std::size_t>(s.particles.node[k]);
    const auto mp = static_cast<std::size_t>(setup.order.model_of_particle[k]);
    const double rho0 = setup.parts[static_cast<std::size_t>(s.particles.part[k])].material->reference_density();
    const double m0 = m_.particles.mass_of(mp, rho0);
    const double now = dot({nd.x[i], nd.y[i], nd.z[i]}, dir_) - front_;
    const bool away = now < -spacing || now > thickness_ + spacing;
    const bool gone = !s.particles.active[k] || away ||
                      damaged(s.particles.part[k], s.particles.history, s.particles.history_offset[k]);
    if (!s.particles.active[k] || away) ejected += m0;
    points.push_back(place(initial(i), m0, gone));
  }
  for (std::size_t e = 0; e < s.hexes.n; ++e)
    if (!is_projectile_part_[static_cast<std::size_t>(s.hexes.part[e])] && s.hexes.eroded[e]) ejected += s.hexes.mass[e];
  ejected_mass_ = ejected;
  craters_ = measure_craters(points, thickness_, radius_);
  plug_ = plug_through(fragments_, dir_, front_, thickness_, projectile_mass_);
}

std::string ShotTracker::json() const {
  if (!active_) return "\"shot\": {\"measured\": false, \"why\": \"" + why_inactive_ + "\"}";
  std::string parts;
  for (auto id : projectile_ids_) parts += (parts.empty() ? "" : ", ") + std::to_string(id);
  std::string o = "\"shot\": {\n    \"measured\": true,\n    \"projectile_parts\": [" + parts + "],\n";
  o += "    \"direction\": [" + num(dir_[0]) + ", " + num(dir_[1]) + ", " + num(dir_[2]) + "],\n";
  o += "    \"impact_speed\": " + num(impact_speed_) + ",\n    \"target_thickness\": " + num(thickness_) +
       ",\n    \"projectile_length\": " + num(length_) + ",\n    \"projectile_radius\": " + num(radius_) +
       ",\n    \"projectile_mass\": " + num(projectile_mass_) + ",\n    \"target_mass\": " + num(target_mass_) + ",\n";
  o += "    \"max_depth\": " + num(judge_->max_depth()) + ",\n    \"perforated\": " + (perforated() ? "true" : "false") +
       ",\n    \"plug\": " + (plug_ ? "true" : "false") + ",\n    \"residual_velocity\": " + num(judge_->residual_velocity()) +
       ",\n    \"over\": \"" + over_ + "\",\n";
  o += "    \"crater_radius\": " + num(craters_.crater_radius) + ",\n    \"crater_depth\": " + num(craters_.crater_depth) +
       ",\n    \"scab_radius\": " + num(craters_.scab_radius) + ",\n    \"scab_depth\": " + num(craters_.scab_depth) +
       ",\n    \"ejected_mass\": " + num(ejected_mass_) + ",\n";
  double fm = 0;
  for (const auto& f : fragments_.fragments) fm += f.mass;
  o += "    \"fragments\": {\"count\": " + std::to_string(fragments_.fragments.size()) + ", \"mass\": " + num(fm) +
       ", \"plate_mass\": " + num(fragments_.plate_mass) + ", \"sizes\": [";
  // Heaviest first, each with the number of fragments at least as heavy: the cumulative
  // distribution (up to 100 shown; fragments.csv would hold them all).
  for (std::size_t k = 0; k < fragments_.fragments.size() && k < 100; ++k) {
    const auto& f = fragments_.fragments[k];
    o += std::string(k ? ", " : "") + "{\"mass\": " + num(f.mass) + ", \"diameter\": " + num(f.equivalent_diameter) +
         ", \"extent\": " + num(f.extent) + ", \"particles\": " + std::to_string(f.particles) +
         ", \"cumulative\": " + std::to_string(k + 1) + "}";
  }
  o += "]}\n  }";
  return o;
}

void ShotTracker::visit(io::Archive& a) {
  if (!active_) return;
  std::vector<double> v(5);
  judge_->save(v.data());
  v[4] = next_tracer_;
  a.doubles("analysis/shot", v);
  judge_->restore(v.data());
  next_tracer_ = v[4];
}

}  // namespace crater::analysis
