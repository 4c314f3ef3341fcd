// The checks of a scene as a whole, once every section is read: what each
// section allows alone but the scene cannot run as (a particle outside the
// domain, a spawn radius that fits no sphere in its box, a time step longer
// than a frame, rolling without rotation, particles deep inside each other),
// and the warnings (a friction coefficient set for an effect that is off).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <unordered_map>
#include <vector>

#include "scenes/scene_file/sections.hpp"

namespace tinydem::scene_toml {

namespace {

constexpr const char* kAxis[3] = {"x", "y", "z"};

std::string num(double x) {
  char s[32];
  std::snprintf(s, sizeof s, "%.6g", x);
  return s;
}

std::string point(const Vec3& p) { return "[" + num(p.x) + ", " + num(p.y) + ", " + num(p.z) + "]"; }
std::string box_text(const Box& b) { return "[" + point(b.lo) + ", " + point(b.hi) + "]"; }

// The node of key in the k-th entry of an array of tables (nullptr if absent).
const toml::node* entry_node(const toml::table& root, const char* array, std::size_t k, const char* key) {
  const toml::node* a = root.get(array);
  const toml::array* arr = a ? a->as_array() : nullptr;
  if (!arr || k >= arr->size()) return nullptr;
  const toml::table* t = arr->get(k)->as_table();
  if (!t) return arr->get(k);
  const toml::node* n = t->get(key);
  return n ? n : t;
}

const toml::node* key_node(const toml::table& root, const char* section, const char* key) {
  const toml::node* s = root.get(section);
  const toml::table* t = s ? s->as_table() : nullptr;
  return t ? t->get(key) : nullptr;
}

// Where the particles of the scene come from: [[particle]] entries first, then
// the rows of run.particles_file; messages name them as the file does.
struct ParticleNames {
  const Reader& r;
  const toml::table& root;
  std::size_t entries;   // [[particle]] entries
  std::string csv;       // run.particles_file as written, if any

  bool from_file(std::size_t i) const { return i >= entries; }
  std::string name(std::size_t i) const {
    if (!from_file(i)) return "particle[" + std::to_string(i) + "]";
    return "'" + csv + "' row " + std::to_string(i - entries + 1);  // the k-th particle row after the header
  }
  // The node a message about particle i points at, and the key it names.
  const toml::node* node(std::size_t i, const char* key) const {
    return from_file(i) ? key_node(root, "run", "particles_file") : entry_node(root, "particle", i, key);
  }
  std::string key(std::size_t i, const char* key) const {
    return from_file(i) ? "run.particles_file" : name(i) + "." + key;
  }
  [[noreturn]] void fail(std::size_t i, const char* key, const std::string& what) const {
    r.fail(node(i, key), this->key(i, key), from_file(i) ? name(i) + ": " + what : what);
  }
};

void check_particles_in_domain(const ParticleNames& names, const Scene& scene) {
  const Box& d = scene.domain;
  for (std::size_t i = 0; i < scene.particles.size(); ++i) {
    const ParticleRow& p = scene.particles[i];
    for (int c = 0; c < 3; ++c)
      if (2 * p.R > d.hi[c] - d.lo[c])
        names.fail(i, "radius",
                   "radius " + num(p.R) + " m: the sphere is wider than run.domain along " + kAxis[c] + " (" +
                       num(d.hi[c] - d.lo[c]) + " m); expected a radius <= " + num(0.5 * (d.hi[c] - d.lo[c])) + " m");
    for (int c = 0; c < 3; ++c)
      if (p.x[c] - p.R < d.lo[c] || p.x[c] + p.R > d.hi[c])
        names.fail(i, "position",
                   "the sphere at " + point(p.x) + " of radius " + num(p.R) + " m is not inside run.domain " +
                       box_text(d) + " (along " + kAxis[c] + "); expected a centre in [" + num(d.lo[c] + p.R) +
                       ", " + num(d.hi[c] - p.R) + "] along " + kAxis[c]);
  }
}

void check_spawns(const Reader& r, const toml::table& root, const Scene& scene) {
  const Box& d = scene.domain;
  for (std::size_t k = 0; k < scene.spawns.size(); ++k) {
    const SpawnSpec& s = scene.spawns[k];
    const std::string name = "spawn[" + std::to_string(k) + "]";
    for (int c = 0; c < 3; ++c)
      if (s.box.lo[c] < d.lo[c] || s.box.hi[c] > d.hi[c])
        r.fail(entry_node(root, "spawn", k, "box"), name + ".box",
               box_text(s.box) + " is not inside run.domain " + box_text(d) + " (along " + kAxis[c] +
                   "): its particles would be removed as they are placed");
    for (int c = 0; c < 3; ++c) {
      const double extent = s.box.hi[c] - s.box.lo[c];
      if (2 * s.r_max > extent)
        r.fail(entry_node(root, "spawn", k, "radius"), name + ".radius",
               "the largest radius " + num(s.r_max) + " m does not fit the box: its extent along " + kAxis[c] +
                   " is " + num(extent) + " m, less than the diameter " + num(2 * s.r_max) +
                   " m; expected radii <= " + num(0.5 * extent) + " m, or a larger box");
    }
  }
}

// An explicit run.dt longer than a frame interval runs past the end of the
// run and makes frames share steps. (With the reference step, which depends
// on the particles, Simulation checks the same.)
void check_time_step(const Reader& r, const toml::table& root, const Scene& scene) {
  if (!(scene.dt > 0)) return;
  const double interval = scene.duration / scene.frames;
  if (!(scene.dt > interval * (1 + 1e-9))) return;
  const toml::node* dt = key_node(root, "run", "dt");
  const toml::node* frames = key_node(root, "run", "frames");
  auto overridden = [&](const toml::node* n) {
    return n && n->source().path && *n->source().path != r.file();
  };
  const double steps = std::floor(scene.duration / scene.dt * (1 + 1e-9));
  if (overridden(frames) && !overridden(dt))
    r.fail(frames, "run.frames",
           std::to_string(scene.frames) + " frames in run.duration = " + num(scene.duration) + " s are " +
               num(interval) + " s apart, less than run.dt = " + num(scene.dt) +
               " s: frames would share steps; expected run.frames <= " + num(std::max(1.0, steps)) +
               (steps < 1 ? " and a smaller run.dt" : ""));
  r.fail(dt, "run.dt",
         num(scene.dt) + " s is longer than one frame interval (run.duration / run.frames = " + num(scene.duration) +
             " s / " + std::to_string(scene.frames) + " = " + num(interval) +
             " s): the run would overshoot its end and frames would share steps; expected run.dt <= " + num(interval) +
             " s");
}

// Rolling and twisting resistance act through torques: without rotation
// they would be dropped (solver/effects.hpp, canonical_effects).
void check_effects(const Reader& r, const toml::table& root, const Scene& scene) {
  if (scene.effects & kRotation) return;
  for (unsigned e : {kRolling, kTwisting})
    if (scene.effects & e)
      r.fail(key_node(root, "run", "effects"), "run.effects",
             std::string(effect_name(e)) + " needs rotation (its resistance acts through torques on spinning "
             "particles); add \"rotation\" or remove \"" + effect_name(e) + "\"");
}

// A coefficient written in [material], a [[material]] or a [[pair]] for an
// effect that is off does nothing: one warning each (not an error: the
// accuracy study switches effects off with --set run.effects=... on scenes
// that set them).
void warn_unused_coefficients(const Reader& r, const toml::table& root, Scene& scene) {
  const unsigned e = scene.effects;
  // t: the table, name: "material", "material[1]", "pair[0]"; fluid: its
  // viscosity is the fluid's ([material], material[0]: check_materials warns of the others').
  auto warn_table = [&](const toml::table& t, const std::string& name, bool material, bool fluid) {
    auto warn = [&](const char* key, const char* effect, bool unused) {
      const toml::node* n = t.get(key);
      if (!n || !unused) return;
      scene.warnings.push_back(r.where(n) + ": " + name + "." + key + ": set, but " + effect +
                               " is off (not in run.effects): it has no effect");
    };
    warn("rolling_friction", "rolling", !(e & kRolling));
    warn("twisting_friction", "twisting", !(e & kTwisting));
    // Without its own key, a material's twisting friction is 2/3 of its sliding friction.
    warn("sliding_friction", "sliding", !(e & kSliding) && (!material || !(e & kTwisting) || t.get("twisting_friction")));
    if (fluid) {
      const toml::node* v = t.get("viscosity");
      if (v && v->value_or(0.0) > 0) warn("viscosity", "drag", !(e & kDrag));
    }
  };
  const toml::node* m = root.get("material");
  if (const toml::table* t = m ? m->as_table() : nullptr) warn_table(*t, "material", true, true);
  if (const toml::array* a = m ? m->as_array() : nullptr)
    for (std::size_t k = 0; k < a->size(); ++k) warn_table(*a->get(k)->as_table(), "material[" + std::to_string(k) + "]", true, k == 0);
  if (const toml::node* p = root.get("pair"))
    for (std::size_t k = 0; k < p->as_array()->size(); ++k)
      warn_table(*p->as_array()->get(k)->as_table(), "pair[" + std::to_string(k) + "]", false, false);
}

// Several materials: each particles_file row of one the scene has; and the
// warnings of what a material sets that the run does not use (the viscosity
// of any but the first: the fluid is the first's; a material nothing is made of).
void check_materials(const Reader& r, const toml::table& root, const ParticleNames& names, Scene& scene) {
  const std::size_t count = scene.material_count();
  for (std::size_t i = names.entries; i < scene.particles.size(); ++i)
    if (scene.particles[i].material >= count)
      names.fail(i, "material",
                 "material " + std::to_string(scene.particles[i].material) + ", but the scene has " +
                     (scene.materials.empty() ? std::string("one material ([material]): expected 0")
                                              : std::to_string(count) + " materials (" + join(scene.material_names) +
                                                    "): expected 0.." + std::to_string(count - 1)));
  if (scene.materials.empty()) return;
  std::vector<bool> used(count, false);
  for (const ParticleRow& p : scene.particles) used[p.material] = true;
  for (const SpawnSpec& s : scene.spawns) used[s.material] = true;
  for (const MeshGroup& g : scene.mesh.groups)
    if (g.material > 0) used[g.material - 1u] = true;
  for (std::size_t k = 0; k < count; ++k) {
    const std::string name = "material[" + std::to_string(k) + "]";
    const toml::node* at = entry_node(root, "material", k, "name");
    if (!used[k])
      scene.warnings.push_back(r.where(at) + ": " + name + ": no particle, spawn or mesh is of material '" +
                               scene.material_names[k] + "': it has no effect");
    const toml::table* t = root.get("material")->as_array()->get(k)->as_table();
    const toml::node* v = t->get("viscosity");
    if (k > 0 && v && scene.materials[k].viscosity != scene.materials[0].viscosity)
      scene.warnings.push_back(r.where(v) + ": " + name + ".viscosity: set, but the fluid around every particle is "
                               "that of the first [[material]] (material[0].viscosity): it has no effect");
  }
}

// --- deep initial overlaps ---

// Two particles overlapping by more than half the smaller radius (coincident
// centres, say) are pushed apart by a contact force far beyond anything the
// run resolves: they are refused. The search uses one hash grid per band of
// radii (factor 2 apart, at most kBands bands): a pair that overlaps that much
// has the smaller centre within 1.5 of the larger radius of the larger
// centre, so a grid of cells 3 times its band's largest radius finds it in
// the 27 cells around the smaller one. Each band is checked within itself
// first (particle by particle against those before it, so that its cells hold
// only particles that do not overlap deeply: a few each), then each particle
// against the bands of larger radii: O(n) for any packing that passes.
constexpr int kBands = 24;

struct CellKey {
  std::int64_t x, y, z;
  bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z; }
};
struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(k.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(k.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};

class Band {
 public:
  void set_cell(double cell, const Vec3& origin) {
    cell_ = cell;
    origin_ = origin;
  }
  CellKey key(const Vec3& p) const {
    CellKey k{};
    std::int64_t* c[3] = {&k.x, &k.y, &k.z};
    for (int a = 0; a < 3; ++a) {
      const double f = std::floor((p[a] - origin_[a]) / cell_);
      *c[a] = f > 1e15 ? std::int64_t(1e15) : f < -1e15 ? std::int64_t(-1e15) : static_cast<std::int64_t>(f);
    }
    return k;
  }
  void insert(const Vec3& p, std::uint32_t i) { cells_[key(p)].push_back(i); }
  // Calls f(j) for every particle in the 27 cells around p; stops when f returns true.
  template <class F>
  bool any_near(const Vec3& p, F&& f) const {
    const CellKey c = key(p);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find({c.x + dx, c.y + dy, c.z + dz});
          if (it == cells_.end()) continue;
          for (std::uint32_t j : it->second)
            if (f(j)) return true;
        }
    return false;
  }
  bool empty() const { return cells_.empty(); }

 private:
  double cell_ = 1;
  Vec3 origin_;
  std::unordered_map<CellKey, std::vector<std::uint32_t>, CellHash> cells_;
};

void check_overlaps(const ParticleNames& names, const Scene& scene) {
  const ParticleTable& p = scene.particles;
  if (p.size() < 2) return;
  double r_min = std::numeric_limits<double>::infinity(), r_max = 0;
  for (const ParticleRow& q : p) r_min = std::min(r_min, q.R), r_max = std::max(r_max, q.R);
  // Bands of radii a factor f apart, f >= 2, at most kBands of them.
  const double f = std::max(2.0, std::pow(r_max / r_min, 1.0 / kBands) * (1 + 1e-12));
  const double log_f = std::log(f);
  std::vector<int> band(p.size());
  std::vector<double> band_r_max(kBands, 0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double level = std::floor(std::log(p[i].R / r_min) / log_f);
    band[i] = std::clamp(static_cast<int>(std::isfinite(level) ? level : 0.0), 0, kBands - 1);
    band_r_max[band[i]] = std::max(band_r_max[band[i]], p[i].R);
  }
  std::vector<Band> grids(kBands);
  for (int b = 0; b < kBands; ++b)
    if (band_r_max[b] > 0) grids[b].set_cell(3 * band_r_max[b], scene.domain.lo);

  auto deep = [&](std::size_t i, std::size_t j) {
    const double depth = p[i].R + p[j].R - norm(p[i].x - p[j].x);
    return depth > 0.5 * std::min(p[i].R, p[j].R);
  };
  auto refuse = [&](std::size_t i, std::size_t j) {
    if (i > j) std::swap(i, j);
    const double depth = p[i].R + p[j].R - norm(p[i].x - p[j].x);
    const double smaller = std::min(p[i].R, p[j].R);
    names.fail(j, "position",
               "overlaps " + names.name(i) + " by " + num(depth) + " m, " + num(100 * depth / smaller) +
                   "% of the smaller radius (" + num(smaller) + " m; more than 50% is refused): the contact would "
                   "throw them apart; place them apart (centres " + point(p[i].x) + " and " + point(p[j].x) + ")");
  };
  // Within each band.
  for (std::size_t i = 0; i < p.size(); ++i) {
    std::size_t other = 0;
    if (grids[band[i]].any_near(p[i].x, [&](std::uint32_t j) { return deep(i, j) ? (other = j, true) : false; }))
      refuse(i, other);
    grids[band[i]].insert(p[i].x, static_cast<std::uint32_t>(i));
  }
  // Each particle against the bands of larger radii.
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int b = band[i] + 1; b < kBands; ++b) {
      if (grids[b].empty()) continue;
      std::size_t other = 0;
      if (grids[b].any_near(p[i].x, [&](std::uint32_t j) { return deep(i, j) ? (other = j, true) : false; }))
        refuse(i, other);
    }
}

// Periodic axes: each period at least 2 (2 r_max + skin), so that a pair is
// in reach through one image at most; and a mesh that comes within
// 2 r_max + skin of a periodic face (a particle's diameter and the skin)
// extends that far beyond it: meshes are not imaged, and a particle near
// the face, or up to a skin past it before it is brought back, must meet
// the mesh its image would.
void check_periodic(const Reader& r, const toml::table& root, const Scene& scene) {
  if (!scene.periodic) return;
  double r_min = std::numeric_limits<double>::infinity(), r_max = 0;
  for (const ParticleRow& q : scene.particles) r_min = std::min(r_min, q.R), r_max = std::max(r_max, q.R);
  for (const SpawnSpec& s : scene.spawns) r_min = std::min(r_min, s.r_min), r_max = std::max(r_max, s.r_max);
  if (r_max <= 0) return;
  const double skin = scene.skin > 0 ? scene.skin : 0.25 * r_min;
  const double reach = 2 * r_max + skin;
  const Box& d = scene.domain;
  const toml::node* at = key_node(root, "run", "periodic");
  for (int c = 0; c < 3; ++c) {
    if (!periodic_along(scene.periodic, c)) continue;
    const double L = d.hi[c] - d.lo[c];
    if (L < 2 * reach)
      r.fail(at, "run.periodic",
             std::string("the period along ") + kAxis[c] + " is " + num(L) +
                 " m; expected at least 2 (2 r_max + skin) = " + num(2 * reach) + " m (r_max " + num(r_max) +
                 " m, skin " + num(skin) + " m)");
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Element& e : scene.mesh.elements) {
      if (!scene.mesh.groups[e.group].active) continue;
      const Box b = element_bounds(e);
      lo = std::min(lo, b.lo[c] - e.radius);
      hi = std::max(hi, b.hi[c] + e.radius);
    }
    if (!(lo <= hi)) continue;  // no active mesh
    const bool near_lo = lo < d.lo[c] + reach, near_hi = hi > d.hi[c] - reach;
    if ((near_lo && lo > d.lo[c] - reach) || (near_hi && hi < d.hi[c] + reach))
      r.fail(at, "run.periodic",
             std::string("the mesh spans [") + num(lo) + ", " + num(hi) + "] along " + kAxis[c] +
                 ", which is periodic over [" + num(d.lo[c]) + ", " + num(d.hi[c]) +
                 "]: a mesh that comes within 2 r_max + skin = " + num(reach) +
                 " m of a periodic face must extend that far beyond it (meshes are not imaged)");
  }
}

}  // namespace

void validate_scene(const Reader& r, const toml::table& root, Scene& scene, std::size_t particle_entries) {
  const toml::node* csv = key_node(root, "run", "particles_file");
  const ParticleNames names{r, root, particle_entries, csv && csv->as_string() ? csv->as_string()->get() : ""};
  check_effects(r, root, scene);
  check_time_step(r, root, scene);
  check_particles_in_domain(names, scene);
  check_spawns(r, root, scene);
  check_periodic(r, root, scene);
  check_overlaps(names, scene);
  check_materials(r, root, names, scene);
  warn_unused_coefficients(r, root, scene);
}

}  // namespace tinydem::scene_toml
