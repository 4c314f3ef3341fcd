#include "scenes/run/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numeric>
#include <sstream>

#include "solver/timestep.hpp"
#include "scenes/files/input_error.hpp"

namespace tinydem {

std::string Spawner::state() const {
  std::ostringstream os;
  os << rng_;
  char r[40];
  std::snprintf(r, sizeof r, " %a", next_radius_);  // exact
  return os.str() + r;
}

bool Spawner::restore(int placed, const std::string& state) {
  std::istringstream is(state);
  std::mt19937_64 rng;
  if (!(is >> rng) || placed < 0 || placed > spec_.count) return false;
  std::string r;
  double next = -1;
  if (is >> r) {  // the radius waiting for a place
    char* end = nullptr;
    next = std::strtod(r.c_str(), &end);
    if (end != r.c_str() + r.size()) return false;
  }
  rng_ = rng;
  placed_ = placed;
  next_radius_ = next;
  return true;
}

double Spawner::uniform() { return double(rng_() >> 11) * 0x1.0p-53; }

void Spawner::attempt(World& world, std::vector<std::uint32_t>& species_by_id) {
  if (!active_) return;
  for (int k = 0; k < spec_.rate && !done(); ++k) {
    // The next particle's radius is drawn once and kept until a place is
    // found for it: drawing one per attempt would let small beads into a
    // crowded box more often than large ones, and the spawned radii would
    // not follow the uniform distribution asked for.
    if (next_radius_ < 0) next_radius_ = spec_.r_min + (spec_.r_max - spec_.r_min) * uniform();
    const double R = next_radius_;
    Vec3 x;
    for (int c = 0; c < 3; ++c) {
      // Whole sphere inside the box where the box is large enough.
      const double lo = spec_.box.lo[c] + R, hi = spec_.box.hi[c] - R;
      x[c] = lo < hi ? lo + (hi - lo) * uniform() : 0.5 * (spec_.box.lo[c] + spec_.box.hi[c]);
    }
    if (!world.is_free(x, R)) continue;
    const std::uint32_t id = world.add_particle(x, R, spec_.velocity, {}, {}, 0, spec_.material);
    if (species_by_id.size() <= id) species_by_id.resize(std::size_t(id) + 1, 0);
    species_by_id[id] = spec_.species;
    ++placed_;
    next_radius_ = -1;
  }
}

namespace {

// Several materials (or a mesh of a named one): the step, the Rayleigh time
// and the shortest contact over every material the particles and spawns are
// of, and every wall against each. The reference step of each material is
// that of its particles against themselves; a pair of two materials a, b is
// never stiffer for its mass than the stiffer of the two alone (with
// x = 1/E*, rho* = 1/(1/rho_a + 1/rho_b): (x_a + x_b) rho* >= min(x_a rho_a,
// x_b rho_b), the mediant), nor a particle against a wall, which does not
// move (rho* = rho_a, and the wall only softens E*): the smallest reference
// step over the materials is safe for every contact.
void estimate_materials(const Scene& s, StepEstimates& e) {
  std::vector<bool> used(s.material_count(), false);
  for (const ParticleRow& p : s.particles) used.at(p.material) = true;
  for (const SpawnSpec& sp : s.spawns) used.at(sp.material) = true;
  std::vector<bool> slots(s.material_count() + 1, false);  // the wall slots of groups with elements
  for (const Element& el : s.mesh.elements) slots.at(s.mesh.groups.at(el.group).material) = true;
  const auto material = [&](std::size_t a) -> const Material& { return s.materials.empty() ? s.material : s.materials[a]; };
  const auto slot_material = [&](std::size_t k) -> const Material& { return k == 0 ? s.wall : material(k - 1); };
  double dt = std::numeric_limits<double>::infinity();
  e.rayleigh = std::numeric_limits<double>::infinity();
  double contact = std::numeric_limits<double>::infinity();
  for (std::size_t a = 0; a < used.size(); ++a) {
    if (!used[a]) continue;
    const Material& ma = material(a);
    dt = std::min(dt, reference_dt(e.r_min, ma));
    e.rayleigh = std::min(e.rayleigh, rayleigh_time(e.r_min, ma));
    if (!(e.impact_speed > 0)) continue;
    const double m_a = sphere_mass(ma.density, e.r_min);
    for (std::size_t b = a; b < used.size(); ++b) {
      if (!used[b]) continue;
      const double m_b = sphere_mass(material(b).density, e.r_min);
      contact = std::min(contact, hertz_contact_time(m_a * m_b / (m_a + m_b), e.r_min / 2,
                                                     effective_young(ma, material(b)), e.impact_speed));
    }
    for (std::size_t k = 0; k < slots.size(); ++k)
      if (slots[k])
        contact = std::min(contact, hertz_contact_time(m_a, e.r_min, effective_young(ma, slot_material(k)), e.impact_speed));
  }
  if (!(s.dt > 0)) e.dt = dt;
  if (std::isfinite(contact)) e.contact_time = contact;
}

StepEstimates estimate_steps(const Scene& s) {
  StepEstimates e;
  e.r_min = std::numeric_limits<double>::infinity();
  double v_max = 0;
  for (const ParticleRow& p : s.particles) {
    e.r_min = std::min(e.r_min, p.R);
    e.r_max = std::max(e.r_max, p.R);
    v_max = std::max(v_max, norm(p.v));
  }
  for (const SpawnSpec& sp : s.spawns) {
    e.r_min = std::min(e.r_min, sp.r_min);
    e.r_max = std::max(e.r_max, sp.r_max);
    v_max = std::max(v_max, norm(sp.velocity));
  }
  if (!std::isfinite(e.r_min)) e.r_min = e.r_max = 0;
  // Falling the height of the domain is the fastest a particle gets from gravity.
  const double g = norm(s.gravity);
  const double height = g > 0 ? std::abs(dot(s.domain.hi - s.domain.lo, (1.0 / g) * s.gravity)) : 0.0;
  e.impact_speed = std::sqrt(v_max * v_max + 2 * g * height);
  e.dt = s.dt > 0 ? s.dt : (e.r_min > 0 ? reference_dt(e.r_min, s.material) : 0);
  if (e.r_min <= 0) return e;

  bool one_law = s.materials.size() <= 1;  // one material, and walls of [wall_material] only
  for (const MeshGroup& g : s.mesh.groups) one_law = one_law && g.material == 0;
  if (one_law) {
    e.rayleigh = rayleigh_time(e.r_min, s.material);
    // The shortest contact: the smallest particle on the stiffest partner.
    const double m = sphere_mass(s.material.density, e.r_min);
    const bool walls = !s.mesh.elements.empty();
    const double E_eff = walls ? effective_young(s.material, s.wall) : effective_young(s.material, s.material);
    const double m_eff = walls ? m : m / 2, R_eff = walls ? e.r_min : e.r_min / 2;
    if (e.impact_speed > 0) e.contact_time = hertz_contact_time(m_eff, R_eff, E_eff, e.impact_speed);
  } else {
    estimate_materials(s, e);
  }

  auto say = [&](const std::string& text) { e.warnings.push_back(text); };
  std::ostringstream os;
  if (e.dt > 0.5 * e.rayleigh) {
    os << "dt = " << e.dt << " s exceeds half the Rayleigh time (" << e.rayleigh << " s): expect instability";
    say(os.str());
    os.str("");
  }
  if (e.contact_time > 0 && e.dt > e.contact_time / 10) {
    os << "dt = " << e.dt << " s resolves the shortest contact (" << e.contact_time << " s at "
       << e.impact_speed << " m/s) with fewer than 10 steps";
    say(os.str());
    os.str("");
  }
  if (e.impact_speed * e.dt > 0.2 * e.r_min) {
    os << "a particle at " << e.impact_speed << " m/s moves " << e.impact_speed * e.dt / e.r_min
       << " of the smallest radius per step: it may tunnel";
    say(os.str());
  }
  return e;
}

// Once dt is known (the reference step depends on the particles): a step
// longer than a frame interval runs past the end of the run, and more frames
// than steps would share steps (a billion frames of a 1000-step run are
// written without end). Both are input errors, raised before the World is
// built; the scene reader refuses an explicit run.dt like this already, with
// its line.
void check_frames(const Scene& s, const StepEstimates& e) {
  if (!(e.dt > 0) || s.frames <= 0) return;
  const double interval = s.duration / s.frames;
  const std::int64_t steps = std::max<std::int64_t>(1, std::llround(s.duration / e.dt));
  std::ostringstream os;
  os << s.file << ": ";
  const std::string step = s.dt > 0 ? "run.dt" : "the reference step (run.dt omitted)";
  if (s.frames > steps) {
    os << "run.frames: " << s.frames << " frames are more than the " << steps << " steps of the run (run.duration "
       << s.duration << " s with " << step << " of " << e.dt << " s): frames would share steps; expected run.frames <= "
       << steps;
    throw InputError(os.str());
  }
  if (e.dt > interval * (1 + 1e-9)) {
    os << (s.dt > 0 ? "run.dt: " : "run.frames: the reference step (run.dt omitted) of ") << e.dt
       << " s is longer than one frame interval (run.duration / run.frames = " << s.duration << " s / " << s.frames
       << " = " << interval << " s): the run would overshoot its end; expected run.dt <= " << interval
       << " s, or run.duration >= " << e.dt * s.frames << " s";
    throw InputError(os.str());
  }
}

// Measures and probes sample at whole steps: an interval shorter than one
// step cannot be kept.
void check_intervals(const Scene& s, double dt) {
  for (const MeasureSpec& m : s.measures)
    if (m.interval > 0 && m.interval < dt * (1 - 1e-9)) {
      std::ostringstream os;
      os << s.file << ": " << (m.type == MeasureType::Series ? "probe '" : "measure '") << m.name
         << "'.interval: " << m.interval << " s is shorter than the time step (" << dt
         << " s); expected interval >= " << dt << " s";
      throw InputError(os.str());
    }
}

}  // namespace

// q feeds back into nothing (the particles are spheres), and tracking it
// costs 5-20% of a step: a run tracks it only when what it makes shows or
// reads it.
//  - pictures: the checker and beachball patterns turn with q; plain spheres
//    (render.pattern = "plain") look the same whatever q is, whatever they
//    are coloured by, and the run's render.toml keeps a redraw plain;
//  - a run without pictures (--no-render) leaves its CSV frames to be drawn
//    later (tinydem render, with the default pattern: no render.toml) or
//    read by other tools: they get q;
//  - VTK frames write q as their "orientation" array (ParaView's glyphs);
//  - measures and probes read positions, velocities, spins, species and
//    wall forces, never q; the restart file keeps q as it is, and a resumed
//    run, with the same picture flags, decides the same way.
// Without it the CSV frames hold each particle's orientation as set (the
// scene's, or the identity for spawned ones).
bool orientation_needed(const Scene& scene, const RunOutputs& outputs) {
  if (outputs.vtk || !outputs.pictures) return true;
  return scene.render.pattern != "plain";
}

Simulation::Simulation(const Scene& scene, bool track_orientation) : scene_(scene) {
  estimates_ = estimate_steps(scene_);
  check_frames(scene_, estimates_);
  // Frames at the times the scene asks for: a whole number of steps per
  // frame interval, the step at or below the one asked for (or the reference
  // step), so that frame k is written at k duration / frames to round-off.
  if (estimates_.dt > 0 && scene_.frames > 0) {
    const double interval = scene_.duration / scene_.frames;
    steps_per_frame_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(interval / estimates_.dt - 1e-9)));
    estimates_.dt = interval / double(steps_per_frame_);
  }
  check_intervals(scene_, estimates_.dt);
  WorldConfig c;
  c.material = scene_.material;
  c.materials = scene_.materials;  // empty: the one [material]
  c.overrides = scene_.pair_overrides;
  c.wall = scene_.wall;
  c.gravity = scene_.gravity;
  c.dt = estimates_.dt;
  c.effects = scene_.effects;
  c.domain = scene_.domain;
  c.periodic = scene_.periodic;
  c.skin = scene_.skin;
  c.radius_min = estimates_.r_min;
  c.radius_max = estimates_.r_max;
  c.orientation = track_orientation;
  world_ = std::make_unique<World>(c, scene_.mesh);
  for (const ParticleRow& p : scene_.particles) {
    const std::uint32_t id = world_->add_particle(p.x, p.R, p.v, p.w, p.q, 0, p.material);
    if (species_by_id_.size() <= id) species_by_id_.resize(std::size_t(id) + 1, 0);
    species_by_id_[id] = p.species;
  }
  for (const SpawnSpec& sp : scene_.spawns) spawners_.emplace_back(sp);
  initially_active_.assign(spawners_.size(), true);
  total_steps_ = steps_per_frame_ * scene_.frames;
  if (estimates_.dt > 0) build_schedule();
  for (std::size_t k = 0; k < spawners_.size(); ++k) spawners_[k].set_active(initially_active_[k]);
  fire_due_events();
  world_->prepare();
}

std::int64_t Simulation::frame_step(int k) const {
  return steps_per_frame_ * k;
}

std::int64_t Simulation::event_step(double t) const {
  const double steps = t / estimates_.dt;
  const double nearest = std::round(steps);
  // A time meant as a whole number of steps fires on that step despite round-off.
  const std::int64_t n = std::abs(steps - nearest) < 1e-6 ? std::llround(nearest) : std::llround(std::ceil(steps));
  return std::clamp<std::int64_t>(n, 0, total_steps_);
}

void Simulation::build_schedule() {
  for (const EventSpec& e : scene_.events) {
    ScheduledEvent s{event_step(e.time), e};
    if (e.action == EventAction::Move && e.duration > 0) {
      // Scale to the whole number of steps the move lasts, so that it covers
      // exactly the distance and angle asked for.
      const std::int64_t steps = std::max<std::int64_t>(1, std::llround(e.duration / estimates_.dt));
      const double scale = e.duration / (double(steps) * estimates_.dt);
      s.event.velocity = scale * e.velocity;
      s.event.angular_velocity = scale * e.angular_velocity;
      ScheduledEvent stop{s.step + steps, e};
      stop.event.action = EventAction::Stop;
      schedule_.push_back(s);
      schedule_.push_back(stop);
    } else {
      schedule_.push_back(s);
    }
  }
  std::stable_sort(schedule_.begin(), schedule_.end(),
                   [](const ScheduledEvent& a, const ScheduledEvent& b) { return a.step < b.step; });
  // A spawn whose first event starts it waits for that event.
  for (std::size_t k = 0; k < spawners_.size(); ++k)
    for (const ScheduledEvent& s : schedule_)
      if (s.event.spawn == int(k) &&
          (s.event.action == EventAction::StartSpawn || s.event.action == EventAction::StopSpawn)) {
        initially_active_[k] = s.event.action != EventAction::StartSpawn;
        break;
      }
}

void Simulation::sync_events() {
  const std::int64_t now = world_->step_count();
  for (std::size_t k = 0; k < spawners_.size(); ++k) spawners_[k].set_active(initially_active_[k]);
  next_event_ = 0;
  // The restored world holds what the events did to the mesh; only the
  // spawners' flags are not part of it.
  for (; next_event_ < schedule_.size() && schedule_[next_event_].step <= now; ++next_event_) {
    const EventSpec& e = schedule_[next_event_].event;
    if (e.action == EventAction::StartSpawn || e.action == EventAction::StopSpawn)
      spawners_[e.spawn].set_active(e.action == EventAction::StartSpawn);
  }
}

void Simulation::fire(const EventSpec& e) {
  switch (e.action) {
    case EventAction::Remove: world_->set_group_active(e.group, false); break;
    case EventAction::Add: world_->set_group_active(e.group, true); break;
    case EventAction::Move:
      if (e.centre) world_->set_group_centre(e.group, *e.centre);
      world_->set_group_motion(e.group, e.velocity, e.angular_velocity);
      break;
    case EventAction::Stop: world_->set_group_motion(e.group, {}, {}); break;
    case EventAction::StartSpawn: spawners_[e.spawn].set_active(true); break;
    case EventAction::StopSpawn: spawners_[e.spawn].set_active(false); break;
    case EventAction::Camera: break;  // the pictures follow the scene's camera events by time
  }
}

void Simulation::fire_due_events() {
  while (next_event_ < schedule_.size() && schedule_[next_event_].step <= world_->step_count())
    fire(schedule_[next_event_++].event);
}

void Simulation::advance_to(std::int64_t step) {
  while (world_->step_count() < step) {
    fire_due_events();
    for (Spawner& s : spawners_)
      if (!s.done()) s.attempt(*world_, species_by_id_);
    world_->step();
  }
  fire_due_events();
}

ParticleTable Simulation::table() const {
  const Particles& p = world_->particles();
  std::vector<std::uint32_t> order(p.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return p.id[a] < p.id[b]; });
  ParticleTable rows(p.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::uint32_t i = order[k];
    rows[k] = {p.id[i], p.x[i], p.R[i], p.v[i], p.q[i], p.w[i], species(p.id[i]), p.material[i]};
  }
  return rows;
}

}  // namespace tinydem
