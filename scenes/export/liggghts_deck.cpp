// A scene as a LIGGGHTS 3.8 input deck (liggghts_deck.hpp). The contact
// model is LIGGGHTS' nearest to docs/physics.md: Hertz with damping from
// restitution (the same c_n), tangential history (the same k_t = 8 G* a),
// rolling epsd3 with the rolling stiffness and damping of tinydem's rolling
// spring; what stays different is listed in LiggghtsDeck::differences.
#include "scenes/export/liggghts_deck.hpp"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstdarg>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>
#include <stdexcept>

#include "solver/effects.hpp"
#include "solver/material.hpp"
#include "scenes/export/epsd3_rolling.hpp"
#include "scenes/export/frame_meshes.hpp"
#include "scenes/export/pair_coefficients.hpp"
#include "scenes/export/spawn_placement.hpp"
#include "scenes/export/stl.hpp"
#include "scenes/files/atomic_file.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/files/numbered_files.hpp"
#include "scenes/output/mesh_csv.hpp"
#include "scenes/output/picture_settings.hpp"
#include "scenes/run/simulation.hpp"

namespace tinydem {

namespace {

std::string fmt(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char* format, ...) {
  char buf[1024];
  va_list ap;
  va_start(ap, format);
  std::vsnprintf(buf, sizeof buf, format, ap);
  va_end(ap);
  return buf;
}

std::string num(double x) { return fmt("%.10g", x); }
std::string vec(const Vec3& v) { return num(v.x) + " " + num(v.y) + " " + num(v.z); }

// LIGGGHTS wants its random seeds prime and above 10,000: the primes after
// 15,485,863 in turn, one for each seed the deck needs.
class Primes {
 public:
  long next() {
    for (++n_; !prime(n_); ++n_) {
    }
    return n_;
  }

 private:
  static bool prime(long n) {
    for (long d = 2; d * d <= n; ++d)
      if (n % d == 0) return false;
    return n > 1;
  }
  long n_ = 15485862;
};

// A rigid wall has no modulus LIGGGHTS takes: 1000 times the particles' (E* 0.1% low).
constexpr double kRigidWallFactor = 1000;
// Frozen spheres (mesh points) weigh 1000 times a particle of their size, so
// that the contact's effective mass is the particle's, as against a wall.
constexpr double kFrozenDensityFactor = 1000;
// The radius classes that stand for a spawn's radii.
constexpr int kRadiusClasses = 8;
// Particles one LIGGGHTS insertion places on average.
constexpr double kPerInsertion = 2.5;
// Attempts LIGGGHTS makes to place each particle of an insertion.
constexpr int kMaxAttempts = 1000;

[[noreturn]] void refuse(const Scene& s, const std::string& feature, const std::string& why) {
  throw InputError(s.file + ": " + feature + ": cannot be exported to LIGGGHTS: " + why);
}

struct GroupUse {
  int points = 0, segments = 0, faces = 0, triangles = 0;
  double point_radius = 0, segment_radius = 0, face_radius = 0;
  bool switched = false;  // removed or added by an event: a wall fix of its own
  bool moves = false;
};

std::vector<GroupUse> group_uses(const Scene& s) {
  std::vector<GroupUse> use(s.mesh.groups.size());
  for (const Element& e : s.mesh.elements) {
    GroupUse& u = use[e.group];
    u.triangles += stl_triangle_count(e);
    if (e.shape == Shape::Point) {
      ++u.points;
      u.point_radius = std::max(u.point_radius, e.radius);
      if (!(e.radius > 0))
        refuse(s, "mesh group '" + s.group_names[e.group] + "'", "a point of radius 0 (LIGGGHTS has no point walls)");
    } else if (e.shape == Shape::Segment) {
      ++u.segments;
      u.segment_radius = std::max(u.segment_radius, e.radius);
      if (!(e.radius > 0))
        refuse(s, "mesh group '" + s.group_names[e.group] + "'", "a segment of radius 0 (LIGGGHTS has no line walls)");
    } else {
      ++u.faces;
      u.face_radius = std::max(u.face_radius, e.radius);
    }
  }
  for (const EventSpec& e : s.events) {
    if (e.group < 0) continue;
    if (e.action == EventAction::Remove || e.action == EventAction::Add) use[e.group].switched = true;
    if (e.action == EventAction::Move && (norm2(e.velocity) > 0 || norm2(e.angular_velocity) > 0))
      use[e.group].moves = true;
  }
  for (std::size_t g = 0; g < use.size(); ++g)
    if (use[g].points > 0 && (use[g].switched || use[g].moves))
      refuse(s, "mesh group '" + s.group_names[g] + "'",
             "its points are frozen spheres in LIGGGHTS, which an event can neither move nor remove");
  return use;
}

void check_exportable(const Scene& s) {
  if ((s.effects & kDrag) && s.material.viscosity > 0)
    refuse(s, "effect drag", "LIGGGHTS has no Stokes drag on spheres of each radius");
  for (const EventSpec& e : s.events)
    if (e.action == EventAction::Move && norm2(e.velocity) > 0 && norm2(e.angular_velocity) > 0)
      refuse(s, "event move of '" + s.group_names[e.group] + "'",
             "a turn about a moving centre (LIGGGHTS' move/mesh turns about a fixed origin); move and turn in "
             "separate events");
  bool sticky = s.material.surface_energy > 0 || s.wall.surface_energy > 0;
  for (const Material& m : s.materials) sticky = sticky || m.surface_energy > 0;
  if ((s.effects & kCohesion) && sticky)
    refuse(s, "effect cohesion", "LIGGGHTS has no DMT adhesion (its sjkr cohesion is another law)");
  if ((s.effects & kRolling) && s.materials.empty() && s.material.rolling_friction > 1)
    refuse(s, "material.rolling_friction", "LIGGGHTS' epsd3 model needs rolling_friction <= 1");
}

// A spawn's radii for LIGGGHTS: kRadiusClasses bins of equal width over the
// scene's range, each class the radii tinydem placed in it (by their mean
// volume), with its share of their number. Without placed radii, the centres
// of the bins in equal shares.
struct RadiusClass {
  double r = 0, share = 0;
};

std::vector<RadiusClass> radius_classes(const SpawnSpec& sp, const std::vector<double>& placed) {
  if (sp.r_max <= sp.r_min) return {{sp.r_min, 1.0}};
  const double width = (sp.r_max - sp.r_min) / kRadiusClasses;
  std::vector<RadiusClass> out;
  if (placed.empty()) {
    for (int k = 0; k < kRadiusClasses; ++k) out.push_back({sp.r_min + (k + 0.5) * width, 1.0 / kRadiusClasses});
    return out;
  }
  std::vector<double> volume(kRadiusClasses, 0);
  std::vector<int> number(kRadiusClasses, 0);
  for (double r : placed) {
    const int k = std::clamp(static_cast<int>((r - sp.r_min) / width), 0, kRadiusClasses - 1);
    volume[k] += r * r * r;
    ++number[k];
  }
  for (int k = 0; k < kRadiusClasses; ++k)
    if (number[k] > 0) out.push_back({std::cbrt(volume[k] / number[k]), double(number[k]) / double(placed.size())});
  return out;
}

// How LIGGGHTS inserts a spawn: the rate tinydem's spawn placed at when it
// poured on its own, in small batches (kPerInsertion on average), as tinydem
// places a few at a time while its box clears.
struct Insertion {
  double rate = 0;        // particles per second
  long long every = 1;    // steps between insertions
  SpawnPlacement alone;   // what tinydem placed
};

Insertion insertion(const Scene& s, int k, double dt, long long max_steps) {
  Insertion ins;
  ins.alone = place_spawn_alone(s, k, dt, max_steps);
  ins.rate = ins.alone.rate(dt);
  // Nothing placed (a box that cannot hold a sphere of the range): try at tinydem's attempts a step.
  if (!(ins.rate > 0)) ins.rate = double(s.spawns[k].rate) / dt;
  ins.every = std::max<long long>(1, std::llround(kPerInsertion / (ins.rate * dt)));
  // Not longer between insertions than tinydem took for all of them.
  if (ins.alone.complete) ins.every = std::min<long long>(ins.every, ins.alone.steps.back() + 1);
  return ins;
}

std::string mesh_name(const Scene& s, int g) {
  std::string n = s.group_names[g];
  for (char& c : n)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') c = '_';
  return n;
}

class Deck {
 public:
  explicit Deck(const Scene& scene) : s_(scene), sim_(scene), use_(group_uses(scene)) {}

  LiggghtsDeck build();

 private:
  void line(const std::string& l) { in_ += l + "\n"; }
  void comment(const std::string& l) { in_ += "# " + l + "\n"; }
  void differ(const std::string& l) { out_.differences.push_back(l); }
  std::string model() const {
    return std::string("model hertz tangential history") + (rolling_ ? " rolling_friction epsd3" : "");
  }
  // Atom types: 1 to M the particle materials (material m is type m + 1),
  // then one type per wall slot a mesh group with elements is of, slot 0
  // ([wall_material]) always, so that a scene of one material has types 1 and 2.
  void atom_types();
  unsigned slot_type(unsigned slot) const;
  unsigned types() const { return unsigned(materials_ + wall_slots_.size()); }
  bool particle_type(unsigned t) const { return t <= materials_; }
  // The coefficients of a pair of types (1-based). Two wall types never
  // touch (their frozen points are excluded from each other): a slot is
  // taken for the material it is of, [wall_material] for material 0.
  PairCoefficients coefficients(unsigned i, unsigned j) const;
  std::string type_list(const std::set<unsigned>& t) const;
  void header();
  void materials();
  void data_file();
  void meshes();
  void spawn_fix(int k, long long start);
  void print_inserted(int k);
  void walls();
  void events_and_runs();
  void readme();

  const Scene& s_;
  Simulation sim_;
  std::vector<GroupUse> use_;
  LiggghtsDeck out_;
  std::string in_;
  Primes primes_;
  bool rolling_ = false, bumps_ = false;
  std::vector<bool> present_;  // per group: in the wall fix
  bool walls_defined_ = false;
  bool switched_ = false;      // an event removed or added a group
  std::vector<Vec3> centre_;  // per group: the point it turns about, as events move it
  unsigned materials_ = 1;            // M, the particle types
  std::vector<unsigned> wall_slots_;  // wall_slots_[k]: the wall slot of type M + 1 + k
  bool one_material_ = true;          // types 1 and 2: the deck's words as for one material
  std::set<unsigned> used_materials_;  // of the particles and spawns
  std::vector<std::pair<unsigned, unsigned>> touching_;  // type pairs (i <= j) that may touch
  std::set<unsigned> bump_types_;     // of the mesh's points in the data file
};

void Deck::atom_types() {
  materials_ = unsigned(s_.material_count());
  wall_slots_.assign(1, 0);
  std::set<unsigned> slots;
  for (std::size_t g = 0; g < use_.size(); ++g)
    if (use_[g].triangles > 0 || use_[g].points > 0) slots.insert(s_.mesh.groups[g].material);
  for (unsigned slot : slots)
    if (slot > 0) wall_slots_.push_back(slot);
  one_material_ = types() == 2;
  for (const ParticleRow& p : s_.particles) used_materials_.insert(p.material);
  for (const SpawnSpec& sp : s_.spawns) used_materials_.insert(sp.material);
  touching_.clear();
  for (unsigned a : used_materials_) {
    for (unsigned b : used_materials_)
      if (b >= a) touching_.emplace_back(a + 1, b + 1);
    for (unsigned slot : slots) touching_.emplace_back(a + 1, slot_type(slot));
  }
}

unsigned Deck::slot_type(unsigned slot) const {
  for (std::size_t k = 0; k < wall_slots_.size(); ++k)
    if (wall_slots_[k] == slot) return unsigned(materials_ + 1 + k);
  throw std::logic_error("liggghts_deck: a wall slot without a type");
}

PairCoefficients Deck::coefficients(unsigned i, unsigned j) const {
  if (i > j) std::swap(i, j);
  if (particle_type(j)) return pair_coefficients(s_, i - 1, j - 1);
  const unsigned sj = wall_slots_[j - materials_ - 1];
  if (particle_type(i)) return wall_coefficients(s_, i - 1, sj);
  const unsigned si = wall_slots_[i - materials_ - 1];
  if (si == 0) return wall_coefficients(s_, sj == 0 ? 0 : sj - 1, 0);
  return wall_coefficients(s_, si - 1, sj);
}

std::string Deck::type_list(const std::set<unsigned>& t) const {
  std::string out;
  for (unsigned k : t) out += (out.empty() ? "" : " ") + std::to_string(k);
  return out;
}

void Deck::header() {
  comment("LIGGGHTS 3.8 input of the tinydem scene '" + s_.name + "'" + (s_.quick ? " (its quick form)" : "") +
          ", written by tinydem export.");
  comment("Run: mpirun -np N liggghts -in in.tinydem (in this directory); README says what differs from tinydem.");
  line("atom_style      granular");
  line("atom_modify     map array");
  // Periodic axes are periodic in LIGGGHTS too; the others fixed.
  std::string boundary = "boundary       ";
  for (unsigned axis : {kPeriodicX, kPeriodicY, kPeriodicZ}) boundary += (s_.periodic & axis) ? " p" : " f";
  line(boundary);
  line("newton          off");
  line("communicate     single vel yes");
  line("units           si");
  line("soft_particles  yes");
  line("hard_particles  yes");
  comment("the domain (particles that leave it are lost, as tinydem removes them) and the particles");
  line("read_data       particles.data");
  double skin = sim_.world().skin();
  if (!(skin > 0)) skin = 0.25 * sim_.estimates().r_min;
  line("neighbor        " + num(skin) + " bin");
  // The frozen points do not touch each other.
  std::string exclude;
  for (unsigned a : bump_types_)
    for (unsigned b : bump_types_)
      if (b >= a) exclude += " exclude type " + std::to_string(a) + " " + std::to_string(b);
  line("neigh_modify    delay 0" + exclude);
}

// The key of a pair's value: the [[pair]] that set it, or the material whose it is (the smaller).
std::string pair_key(const Scene& s, unsigned a, unsigned b, const PairCoefficients& c, double PairOverride::*set,
                     double Material::*own, const std::string& key) {
  if (c.override_index >= 0 && s.pair_overrides[c.override_index].*set >= 0)
    return "pair[" + std::to_string(c.override_index) + "]." + key;
  const unsigned m = scene_material(s, b).*own < scene_material(s, a).*own ? b : a;
  return "material[" + std::to_string(m) + "]." + key;
}

void Deck::materials() {
  const Material& p = s_.material;
  const Material& w = s_.wall;
  const unsigned T = types();
  // The pairs of types that touch: their names and keys, for the refusals and the differences.
  auto pair_name = [&](unsigned i, unsigned j) {
    auto name = [&](unsigned t) {
      auto material = [&](unsigned m) {
        return m < s_.material_names.size() ? "'" + s_.material_names[m] + "'" : std::string("[material]");
      };
      if (particle_type(t)) return material(t - 1);
      const unsigned slot = wall_slots_[t - materials_ - 1];
      return slot == 0 ? std::string("[wall_material]") : "a mesh of " + material(slot - 1);
    };
    return name(i) + " against " + name(j);
  };
  auto rolling_key = [&](unsigned i, unsigned j) {
    const PairCoefficients c = coefficients(i, j);
    if (!particle_type(j) && wall_slots_[j - materials_ - 1] == 0)
      return "material[" + std::to_string(i - 1) + "].rolling_friction";
    const unsigned b = particle_type(j) ? j - 1 : wall_slots_[j - materials_ - 1] - 1;
    return pair_key(s_, i - 1, b, c, &PairOverride::rolling, &Material::rolling_friction, "rolling_friction");
  };
  // epsd3 takes one rollingStiffness: k_r = rollingStiffness k_n mu_r^2 R*^2
  // is tinydem's k_n R*^2 for one mu_r only (a pair of mu_r = 0 has no
  // rolling torque whatever its stiffness).
  double mur = touching_.empty() ? p.rolling_friction : 0;
  unsigned mur_i = 0, mur_j = 0;
  for (const auto& [i, j] : touching_) {
    const double r = coefficients(i, j).rolling;
    if (!one_material_ && (s_.effects & kRolling) && r > 1)
      refuse(s_, rolling_key(i, j), "LIGGGHTS' epsd3 model needs rolling_friction <= 1 (" + pair_name(i, j) + ")");
    if (!(r > 0)) continue;
    if (mur > 0 && r != mur && (s_.effects & kRolling) && (s_.effects & kRotation))
      refuse(s_, rolling_key(i, j),
             "LIGGGHTS' epsd3 model takes one rollingStiffness (k_r = rollingStiffness k_n mu_r^2 R*^2) for every "
             "pair, so every pair that touches needs the same rolling friction, or 0: " +
                 fmt("%g for %s, %g for %s", mur, pair_name(mur_i, mur_j).c_str(), r, pair_name(i, j).c_str()));
    if (!(mur > 0)) mur = r, mur_i = i, mur_j = j;
  }
  rolling_ = (s_.effects & kRolling) && (s_.effects & kRotation) && mur > 0;
  double stiffest = 0, young = 0;
  for (unsigned m = 0; m < materials_; ++m) stiffest = std::max(stiffest, scene_material(s_, m).young);
  const double e_wall = w.rigid() ? kRigidWallFactor * stiffest : w.young;
  const double nu_wall = w.rigid() ? p.poisson : w.poisson;
  std::string youngs, poissons;
  for (unsigned t = 1; t <= T; ++t) {
    const unsigned slot = particle_type(t) ? t : wall_slots_[t - materials_ - 1];
    const bool legacy = !particle_type(t) && slot == 0;
    young = legacy ? e_wall : scene_material(s_, slot - 1).young;
    youngs += " " + num(young);
    poissons += " " + num(legacy ? nu_wall : scene_material(s_, slot - 1).poisson);
  }
  // A per-type-pair matrix, row by row.
  auto matrix = [&](const std::string& fix, const std::string& name, auto value) {
    std::string l = "fix " + fix + " all property/global " + name + " peratomtypepair " + std::to_string(T);
    for (unsigned i = 1; i <= T; ++i)
      for (unsigned j = 1; j <= T; ++j) l += " " + num(value(i, j));
    line(l);
  };
  const bool sliding = s_.effects & kSliding;
  if (one_material_) {
    comment("materials: type 1 the particles, type 2 the walls (and the mesh's points, as frozen spheres)");
  } else {
    std::string types = "materials: types 1 to " + std::to_string(materials_) + " the particles of each material (";
    for (unsigned m = 0; m < materials_; ++m)
      types += (m ? ", " : "") + std::to_string(m + 1) + " '" + s_.material_names[m] + "'";
    types += "), then the walls (and the mesh's points, as frozen spheres): type " + std::to_string(materials_ + 1) +
             " [wall_material]";
    for (std::size_t k = 1; k < wall_slots_.size(); ++k)
      types += ", " + std::to_string(materials_ + 1 + k) + " meshes of '" + s_.material_names[wall_slots_[k] - 1] + "'";
    comment(types);
    comment("restitution and friction of each pair of types by tinydem's rule (docs/physics.md 4.4): the smaller "
            "of the two, a [[pair]]'s own, a particle's own against [wall_material]");
  }
  line("fix m1 all property/global youngsModulus peratomtype" + youngs);
  line("fix m2 all property/global poissonsRatio peratomtype" + poissons);
  matrix("m3", "coefficientRestitution", [&](unsigned i, unsigned j) { return coefficients(i, j).restitution; });
  matrix("m4", "coefficientFriction",
         [&](unsigned i, unsigned j) { return sliding ? coefficients(i, j).sliding : 0.0; });
  if (rolling_) {
    // tinydem's rolling stiffness and dashpot (epsd3_rolling.hpp).
    matrix("m5", "coefficientRollingFriction", [&](unsigned i, unsigned j) { return coefficients(i, j).rolling; });
    line("fix m6 all property/global rollingStiffness scalar " + num(epsd3_rolling_stiffness(mur)));
    matrix("m7", "coefficientRollingViscousDamping", [&](unsigned i, unsigned j) {
      return epsd3_rolling_damping(damping_ratio(coefficients(i, j).restitution), !(particle_type(i) && particle_type(j)));
    });
  }
  comment("the contact model");
  line("pair_style      gran " + model());
  line("pair_coeff      * *");
  line("timestep        " + fmt("%.17g", out_.dt));
  const double g = norm(s_.gravity);
  if (g > 0) line("fix gravi all gravity " + num(g) + " vector " + vec((1 / g) * s_.gravity));

  // The differences that follow from the model.
  if ((s_.effects & kSliding) && !one_material_) {
    // Over the pairs of particle materials that touch: LIGGGHTS' sqrt(4 G*/E*)
    // and tinydem's shear damping of the pair's law.
    double lo = 0, hi = 0, ratio = 0;
    bool any = false;
    for (const auto& [i, j] : touching_) {
      if (!particle_type(j)) continue;
      const Material &a = scene_material(s_, i - 1), &b = scene_material(s_, j - 1);
      const double liggghts = std::sqrt(4 * effective_shear(a, b) / effective_young(a, b));
      const double ours = make_pair_law(a, b).shear_damping;
      lo = any ? std::min(lo, liggghts) : liggghts;
      hi = any ? std::max(hi, liggghts) : liggghts;
      ratio = std::max(ratio, liggghts / ours);
      any = true;
    }
    if (any)
      differ(fmt("tangential damping: LIGGGHTS' c_t/c_n = sqrt(4 G*/E*) = %.3g to %.3g over the pairs of materials, "
                 "tinydem's sqrt(G*/(5 E*)) (%.1f times less); LIGGGHTS limits the spring force alone and adds its "
                 "dashpot, unlimited, while the spring is below the limit: at first touch its friction force exceeds "
                 "mu |F_n| (docs/physics.md 4.4, 15.2, 15.5; docs/scale-out.md)",
                 lo, hi, ratio));
  }
  if ((s_.effects & kSliding) && one_material_) {
    const double liggghts = std::sqrt(4 * effective_shear(p, p) / effective_young(p, p));
    const double ours = shear_damping_factor(p.poisson);
    differ(fmt("tangential damping: LIGGGHTS' c_t/c_n = sqrt(4 G*/E*) = %.3g, tinydem's sqrt((1-nu)/(10(2-nu))) = "
               "%.3g (%.1f times less); LIGGGHTS limits the spring force alone and adds its dashpot, unlimited, "
               "while the spring is below the limit: at first touch its friction force exceeds mu |F_n| "
               "(docs/physics.md 15.2, 15.5; docs/scale-out.md)",
               liggghts, ours, liggghts / ours));
  }
  if (rolling_)
    differ("rolling: epsd3 with tinydem's stiffness (k_n R*^2) and damping, but its dashpot is off while the "
           "torque is at its limit mu_r R* |F_n|, and its history is a torque, not a spring turned with the "
           "contact (docs/physics.md 7, 15.6)");
  if ((s_.effects & kRolling) && !rolling_ && mur > 0)
    differ("rolling: the effect needs rotation in tinydem too; left out");
  if ((s_.effects & kTwisting) && one_material_)
    differ(fmt("twisting friction (mu_t = %g): LIGGGHTS has none; left out", p.twisting_friction));
  if ((s_.effects & kTwisting) && !one_material_) {
    double lo = p.twisting_friction, hi = lo;
    for (std::size_t k = 0; k < touching_.size(); ++k) {
      const double t = coefficients(touching_[k].first, touching_[k].second).twisting;
      lo = k ? std::min(lo, t) : t;
      hi = k ? std::max(hi, t) : t;
    }
    differ(lo == hi ? fmt("twisting friction (mu_t = %g): LIGGGHTS has none; left out", lo)
                    : fmt("twisting friction (mu_t = %g to %g over the pairs): LIGGGHTS has none; left out", lo, hi));
  }
  if (w.rigid() && one_material_)
    differ(fmt("walls: rigid in tinydem; LIGGGHTS needs a modulus: E = %g (1000 times the particles'), E* 0.1%% "
               "lower",
               e_wall));
  bool legacy_walls = false;  // some mesh of [wall_material]
  for (const auto& [i, j] : touching_) legacy_walls |= j == materials_ + 1;
  if (w.rigid() && !one_material_ && legacy_walls)
    differ(fmt("walls: [wall_material] is rigid in tinydem; LIGGGHTS needs a modulus: E = %g (1000 times the "
               "stiffest particles'), E* at most 0.1%% lower",
               e_wall));
  if (s_.effects & kRotation)
    differ("orientation: LIGGGHTS' fix nve/sphere does not track it; the dump has none, and tinydem render draws "
           "those frames with each particle's texture unturned");
  else
    differ("rotation off: LIGGGHTS integrates with fix nve, which leaves the spin at 0 as tinydem does");
}

void Deck::data_file() {
  std::string d = "tinydem scene " + s_.name +
                  (one_material_ ? ": the particles (type 1) and the mesh's points (type 2, frozen)\n\n"
                                 : ": the particles (types 1 to " + std::to_string(materials_) +
                                       ", by material) and the mesh's points (their mesh's type, frozen)\n\n");
  std::vector<const Element*> points;
  // Along a periodic axis the mesh extends past the faces with copies of
  // itself (docs/scene-format.md): LIGGGHTS makes those images itself, and
  // takes only atoms inside the box.
  auto inside_period = [&](const Vec3& x) {
    for (int c = 0; c < 3; ++c)
      if ((s_.periodic & (kPeriodicX << c)) && !(x[c] >= s_.domain.lo[c] && x[c] < s_.domain.hi[c])) return false;
    return true;
  };
  for (const Element& e : s_.mesh.elements)
    if (e.shape == Shape::Point && inside_period(e.v[0])) points.push_back(&e);
  bumps_ = !points.empty();
  bump_types_.clear();
  for (const Element* e : points) bump_types_.insert(slot_type(s_.mesh.groups[e->group].material));
  // Frozen spheres 1000 times as heavy as a particle of the heaviest material.
  double densest = 0;
  for (unsigned m = 0; m < materials_; ++m) densest = std::max(densest, scene_material(s_, m).density);
  const std::size_t n = s_.particles.size() + points.size();
  d += fmt("%zu atoms\n%u atom types\n\n", n, types());
  d += fmt("%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n%.17g %.17g zlo zhi\n", s_.domain.lo.x, s_.domain.hi.x,
           s_.domain.lo.y, s_.domain.hi.y, s_.domain.lo.z, s_.domain.hi.z);
  if (n > 0) {
    d += "\nAtoms\n\n";
    std::size_t id = 0;
    for (const ParticleRow& p : s_.particles)
      d += fmt("%zu %u %.17g %.17g %.17g %.17g %.17g\n", ++id, unsigned(p.material + 1), 2 * p.R,
               scene_material(s_, p.material).density, p.x.x, p.x.y, p.x.z);
    for (const Element* e : points)
      d += fmt("%zu %u %.17g %.17g %.17g %.17g %.17g\n", ++id, slot_type(s_.mesh.groups[e->group].material),
               2 * e->radius, kFrozenDensityFactor * densest, e->v[0].x, e->v[0].y, e->v[0].z);
    d += "\nVelocities\n\n";
    id = 0;
    for (const ParticleRow& p : s_.particles)
      d += fmt("%zu %.17g %.17g %.17g %.17g %.17g %.17g\n", ++id, p.v.x, p.v.y, p.v.z, p.w.x, p.w.y, p.w.z);
    for (std::size_t k = 0; k < points.size(); ++k) d += fmt("%zu 0 0 0 0 0 0\n", ++id);
  }
  out_.files.push_back({"particles.data", d});
}

std::string liggghts_id(const Scene& s, int g) { return fmt("m%d_", g) + mesh_name(s, g); }

// LIGGGHTS takes one wall fix of meshes: the present groups'. An event that
// removes or adds a group defines it again.
void Deck::walls() {
  std::vector<int> groups;
  for (std::size_t g = 0; g < present_.size(); ++g)
    if (present_[g]) groups.push_back(int(g));
  if (walls_defined_) line("unfix walls");
  walls_defined_ = !groups.empty();
  if (groups.empty()) return;
  std::string l = "fix walls all wall/gran " + model() + " mesh n_meshes " + std::to_string(groups.size()) + " meshes";
  for (int g : groups) l += " " + liggghts_id(s_, g);
  line(l);
}

void Deck::meshes() {
  std::vector<int> fixed;
  bool any = false;
  for (std::size_t g = 0; g < use_.size(); ++g) {
    if (use_[g].triangles == 0) continue;
    if (!any) comment("the mesh: one STL file per group (tinydem's faces, rails and legs as triangles)");
    any = true;
    const std::string file = "meshes/" + mesh_name(s_, int(g)) + ".stl";
    const std::vector<StlTriangle> tris = group_triangles(s_.mesh, int(g));
    out_.files.push_back({file, stl_text(s_.group_names[g], tris)});
    // Rails and long tracks have slivers of triangles: accept them.
    line("fix " + liggghts_id(s_, int(g)) + " all mesh/surface file " + file + " type " +
         std::to_string(slot_type(s_.mesh.groups[g].material)) + " curvature_tolerant yes");
  }
  present_.assign(use_.size(), false);
  for (std::size_t g = 0; g < use_.size(); ++g) present_[g] = use_[g].triangles > 0 && s_.mesh.groups[g].active;
  walls();
  for (std::size_t g = 0; g < use_.size(); ++g) {
    const GroupUse& u = use_[g];
    const std::string name = "mesh group '" + s_.group_names[g] + "'";
    if (u.points > 0)
      differ(fmt("%s: its %d points (radius %g m) are frozen spheres: a contact against a sphere, R* = R r/(R+r), "
                 "where tinydem takes a wall's R* = R",
                 name.c_str(), u.points, u.point_radius));
    if (u.segments > 0)
      differ(fmt("%s: its %d segments (radius %g m) are %d-sided prisms with flat ends: edges where tinydem's are "
                 "round",
                 name.c_str(), u.segments, u.segment_radius, kStlTubeSides));
    if (u.faces > 0 && u.face_radius > 0)
      differ(fmt("%s: its faces' radius (%g m) is left out: LIGGGHTS' walls are the faces themselves", name.c_str(),
                 u.face_radius));
    if (s_.mesh.groups[g].sides != 0 && u.triangles > 0)
      differ(name + ": one-sided in tinydem; LIGGGHTS' walls are two-sided (the same while no particle is pushed "
                    "through)");
  }
}

void Deck::spawn_fix(int k, long long start) {
  const SpawnSpec& sp = s_.spawns[k];
  // The steps it may pour: to its stop or the end of the run.
  long long until = out_.steps;
  for (const ScheduledEvent& se : sim_.schedule())
    if (se.event.spawn == k && se.event.action == EventAction::StopSpawn && se.step > start) {
      until = std::min<long long>(until, se.step);
      break;
    }
  const Insertion ins = insertion(s_, k, out_.dt, std::max<long long>(1, until - start));
  const std::vector<RadiusClass> r = radius_classes(sp, ins.alone.radii);
  const std::string id = std::to_string(k);
  // The box, whole spheres inside it as tinydem places them; where it is
  // narrower than the largest sphere (tinydem then centres it in the middle),
  // the centres in a thin slab there (LIGGGHTS measures the region by
  // sampling: not too thin).
  Box region = sp.box;
  bool whole = true;
  const double thin = 0.2 * sp.r_min;
  for (int c = 0; c < 3; ++c)
    if (sp.box.hi[c] - sp.box.lo[c] - 2 * sp.r_max < thin) whole = false;
  if (!whole)
    for (int c = 0; c < 3; ++c) {
      const double lo = sp.box.lo[c] + sp.r_max, hi = sp.box.hi[c] - sp.r_max, mid = 0.5 * (sp.box.lo[c] + sp.box.hi[c]);
      region.lo[c] = lo < hi - thin ? lo : mid - thin / 2;
      region.hi[c] = lo < hi - thin ? hi : mid + thin / 2;
    }
  line("region sp" + id + " block " + num(region.lo.x) + " " + num(region.hi.x) + " " + num(region.lo.y) + " " +
       num(region.hi.y) + " " + num(region.lo.z) + " " + num(region.hi.z) + " units box");
  std::string dist = "fix pd" + id + " all particledistribution/discrete/numberbased " +
                     std::to_string(primes_.next()) + " " + std::to_string(r.size());
  for (std::size_t j = 0; j < r.size(); ++j) {
    const std::string t = "pt" + id + "_" + std::to_string(j);
    line("fix " + t + " all particletemplate/sphere " + std::to_string(primes_.next()) +
         " atom_type " + std::to_string(sp.material + 1) + " density constant " +
         num(scene_material(s_, sp.material).density) + " radius constant " + num(r[j].r));
    dist += " " + t + " " + num(r[j].share);
  }
  line(dist);
  line("fix ins" + id + " all insert/rate/region seed " + std::to_string(primes_.next()) + " distributiontemplate pd" +
       id + " verbose no nparticles " + std::to_string(sp.count) + " particlerate " + fmt("%.10g", ins.rate) +
       " insert_every " + std::to_string(ins.every) + " overlapcheck yes all_in " + (whole ? "yes" : "no") +
       " maxattempt " + std::to_string(kMaxAttempts) + " vel constant " + vec(sp.velocity) + " region sp" + id);
  line("variable n_ins" + id + " equal f_ins" + id + "[1]");
  double volume = 0, mean = 0;
  for (const RadiusClass& c : r) {
    volume += c.share * c.r * c.r * c.r;
    mean += c.share * c.r;
  }
  const double uniform = sp.r_max > sp.r_min
                             ? (std::pow(sp.r_max, 4) - std::pow(sp.r_min, 4)) / (4 * (sp.r_max - sp.r_min))
                             : sp.r_min * sp.r_min * sp.r_min;
  const std::size_t placed = ins.alone.radii.size();
  const std::string how =
      placed == 0 ? std::string("nothing placed")
                  : fmt("%zu%s in %.4g s", placed, ins.alone.complete ? "" : " (a sample)",
                        double(ins.alone.steps.back() + 1) * out_.dt);
  const std::string radii =
      sp.r_max > sp.r_min
          ? fmt(", radii in %zu classes of the placed ones (mean %.4g mm; their mean volume is %.3g of a uniform "
                "draw's: each attempt draws a radius of its own, and small ones fit a full box more often)",
                r.size(), 1000 * mean, volume / uniform)
          : std::string();
  differ(fmt("spawn '%s': LIGGGHTS inserts what tinydem's spawn places pouring alone (a tinydem run of the spawn "
             "by itself at export: %s): %.4g a second, %.3g every %lld steps%s; what a batch cannot place LIGGGHTS "
             "inserts later, until the count is in; where the scene's particles reach back into the box, tinydem "
             "pours slower than alone",
             sp.name.c_str(), how.c_str(), ins.rate, ins.rate * double(ins.every) * out_.dt, ins.every,
             radii.c_str()));
}

// Prints how many particles the insertion of spawn k has placed.
void Deck::print_inserted(int k) {
  const std::string id = std::to_string(k);
  line("print           \"inserted: spawn '" + s_.spawns[k].name + "' ${n_ins" + id + "} of " +
       std::to_string(s_.spawns[k].count) + "\"");
}

void Deck::events_and_runs() {
  // Spawns that no event starts pour from the start.
  std::vector<bool> started(s_.spawns.size(), true), defined(s_.spawns.size(), false);
  for (std::size_t k = 0; k < s_.spawns.size(); ++k)
    for (const EventSpec& e : s_.events)
      if (e.spawn == int(k) && (e.action == EventAction::StartSpawn || e.action == EventAction::StopSpawn)) {
        started[k] = e.action != EventAction::StartSpawn;
        break;
      }
  if (!s_.spawns.empty()) comment("the spawns: insertion regions");
  for (std::size_t k = 0; k < s_.spawns.size(); ++k)
    if (started[k]) {
      spawn_fix(int(k), 0);
      defined[k] = true;
    }

  comment("integration (the mesh's points stay where they are), output");
  line(std::string("fix integr all ") + ((s_.effects & kRotation) ? "nve/sphere" : "nve"));
  if (bumps_) {
    line("group bumps type " + type_list(bump_types_));
    line("fix frozen bumps freeze");
  }
  line("thermo_style    custom step atoms ke");
  line("thermo          " + std::to_string(out_.steps_per_frame));
  line("thermo_modify   lost ignore norm no");
  comment("one dump per frame, tinydem's CSV columns but the orientation: id x y z R v w");
  line("dump dmp all custom " + std::to_string(out_.steps_per_frame) +
       " post/particles*.dump id x y z radius vx vy vz omegax omegay omegaz");
  // The particles only: types 1 to M.
  line(std::string("dump_modify dmp sort id") +
       (!bumps_ ? "" : materials_ == 1 ? " thresh type == 1" : " thresh type <= " + std::to_string(materials_)));

  centre_.clear();
  for (const MeshGroup& g : s_.mesh.groups) centre_.push_back(g.centre);
  std::vector<long long> move_start(s_.mesh.groups.size(), -1);
  std::vector<Vec3> move_velocity(s_.mesh.groups.size());
  long long now = 0;
  bool restarted = false;
  for (const ScheduledEvent& se : sim_.schedule()) {
    if (se.step >= out_.steps) break;
    const EventSpec& e = se.event;
    if (e.action == EventAction::Camera) continue;
    // The run up to the event, once the event has a command (one that changes nothing has none).
    auto catch_up = [&] {
      if (se.step > now) line("run " + std::to_string(se.step - now));
      now = std::max<long long>(now, se.step);
    };
    const int g = e.group;
    const std::string when = fmt("t = %g s (step %lld): ", double(se.step) * out_.dt, static_cast<long long>(se.step));
    switch (e.action) {
      case EventAction::Remove:
        if (!present_[g]) break;
        catch_up();
        comment(when + "remove '" + s_.group_names[g] + "'");
        present_[g] = false;
        walls();
        switched_ = true;
        break;
      case EventAction::Add:
        if (use_[g].triangles == 0 || present_[g]) break;
        catch_up();
        comment(when + "add '" + s_.group_names[g] + "'");
        present_[g] = true;
        walls();
        switched_ = true;
        break;
      case EventAction::Move: {
        const bool turns = norm2(e.angular_velocity) > 0, shifts = norm2(e.velocity) > 0;
        if (move_start[g] >= 0) {  // a new motion replaces the one before
          catch_up();
          line("unfix mv" + std::to_string(g));
          centre_[g] += (double(se.step - move_start[g]) * out_.dt) * move_velocity[g];
          move_start[g] = -1;
        }
        if (e.centre) centre_[g] = *e.centre;
        if (use_[g].triangles == 0 || (!turns && !shifts)) break;
        catch_up();
        comment(when + "move '" + s_.group_names[g] + "'");
        if (turns) {
          const double w = norm(e.angular_velocity);
          line("fix mv" + std::to_string(g) + " all move/mesh mesh " + liggghts_id(s_, g) + " rotate origin " +
               vec(centre_[g]) + " axis " + vec((1 / w) * e.angular_velocity) + " period " +
               fmt("%.17g", 2 * M_PI / w));
        } else {
          line("fix mv" + std::to_string(g) + " all move/mesh mesh " + liggghts_id(s_, g) + " linear " + vec(e.velocity));
        }
        move_start[g] = se.step;
        move_velocity[g] = e.velocity;
        break;
      }
      case EventAction::Stop:
        if (move_start[g] < 0) break;
        catch_up();
        comment(when + "stop '" + s_.group_names[g] + "'");
        line("unfix mv" + std::to_string(g));
        centre_[g] += (double(se.step - move_start[g]) * out_.dt) * move_velocity[g];
        move_start[g] = -1;
        break;
      case EventAction::StartSpawn:
        if (defined[e.spawn]) break;
        catch_up();
        comment(when + "start spawn '" + s_.spawns[e.spawn].name + "'");
        spawn_fix(e.spawn, se.step);
        restarted |= started[e.spawn];
        defined[e.spawn] = started[e.spawn] = true;
        break;
      case EventAction::StopSpawn:
        if (!defined[e.spawn]) break;
        catch_up();
        comment(when + "stop spawn '" + s_.spawns[e.spawn].name + "'");
        print_inserted(e.spawn);
        line("unfix ins" + std::to_string(e.spawn));
        defined[e.spawn] = false;
        break;
      case EventAction::Camera: break;
    }
  }
  if (out_.steps > now) line("run " + std::to_string(out_.steps - now));
  for (std::size_t k = 0; k < s_.spawns.size(); ++k)
    if (defined[k]) print_inserted(int(k));
  if (switched_)
    differ("remove and add: LIGGGHTS takes one wall fix, defined again without (or with) the group: the springs "
           "of every wall contact start again at that step");
  if (restarted)
    differ("a spawn started again: LIGGGHTS' new insertion places up to the whole count again, tinydem only what "
           "was left");
  for (const MeasureSpec& m : s_.measures)
    differ("measure '" + m.name + "': tinydem's; LIGGGHTS does not compute it (the dump has what it needs)");
  if (s_.output_contacts) differ("[output] contacts: not written by the deck");
}

void Deck::readme() {
  std::string r = "# LIGGGHTS deck of the tinydem scene `" + s_.name + "`" + (s_.quick ? " (quick form)" : "") +
                  "\n\nWritten by `tinydem export`. Run it here with Debian's LIGGGHTS 3.8:\n\n"
                  "    mpirun -np 2 liggghts -in in.tinydem      # as root add --allow-run-as-root\n"
                  "    liggghts -in in.tinydem                   # one process\n\n"
                  "It writes one dump per frame, `post/particles<step>.dump` (id x y z radius vx vy vz omegax "
                  "omegay omegaz, the columns of tinydem's CSV frames but the orientation). Draw them as tinydem "
                  "draws its runs, with the scene's camera and the mesh of each frame (post/render.toml, "
                  "post/mesh%06d.csv):\n\n"
                  "    tinydem render post\n\n";
  r += fmt("Time step %.6g s, %lld steps, a frame every %lld steps (%d frames after frame 0).\n\n", out_.dt,
           out_.steps, out_.steps_per_frame, s_.frames);
  r += "Files: `in.tinydem` (the input), `particles.data` (the domain, the particles and the mesh's points as frozen "
       "spheres), `meshes/*.stl` (one per mesh group with faces), `post/` (the dumps).\n\n"
       "## What differs from tinydem\n\n"
       "The contact model is LIGGGHTS' nearest to tinydem's (docs/physics.md): `hertz` with damping from "
       "restitution (the same normal dashpot), `tangential history` (the same k_t = 8 G* a), `rolling_friction "
       "epsd3` with tinydem's rolling stiffness and damping. What the export cannot make the same:\n\n";
  for (const std::string& d : out_.differences) r += "- " + d + "\n";
  out_.files.push_back({"README", r});
}

LiggghtsDeck Deck::build() {
  out_.dt = sim_.estimates().dt;
  out_.steps = sim_.total_steps();
  out_.steps_per_frame = sim_.frame_step(1);
  atom_types();
  data_file();
  header();
  materials();
  meshes();
  events_and_runs();
  out_.files.insert(out_.files.begin(), {"in.tinydem", in_});
  readme();
  out_.meshes = frame_meshes(sim_);
  std::vector<EventSpec> camera;
  for (const EventSpec& e : s_.events)
    if (e.action == EventAction::Camera) camera.push_back(e);
  out_.pictures = picture_settings({s_.camera, s_.render, camera}, scene_defaults(s_), {0, 0}, s_.file);
  return out_;
}

}  // namespace

std::string liggghts_mesh_id(const Scene& scene, int group) { return liggghts_id(scene, group); }

LiggghtsDeck liggghts_deck(const Scene& scene) {
  check_exportable(scene);
  if (!(scene.frames > 0)) throw InputError(scene.file + ": run.frames: expected at least one frame to export");
  return Deck(scene).build();
}

void write_liggghts_deck(const LiggghtsDeck& deck, const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(dir + ": exists and is not a directory (expected the directory of the deck)");
  for (const char* sub : {"", "/meshes", "/post"}) {
    fs::create_directories(dir + sub, ec);
    if (ec) throw std::runtime_error(dir + sub + ": cannot create directory: " + ec.message());
  }
  for (const LiggghtsDeck::File& f : deck.files)
    write_file_atomically(dir + "/" + f.path, [&](std::FILE* out) { put(out, "%s", f.text.c_str()); });
  for (const auto& [k, mesh] : deck.meshes) write_mesh_csv(dir + "/post/" + numbered_name("mesh", k, "csv"), mesh);
  write_picture_keys(dir + "/post/render.toml", deck.pictures);
}

}  // namespace tinydem
