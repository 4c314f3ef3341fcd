// Reads and validates scene files (TOML, parsed with toml++); see scenes/scene_file/scene.hpp
// for the data and docs of the format in the brief of read_scene.
//
// Every error is an InputError with one line:
//   "<file>:<line>: <section.key>: <what was expected>"
// A value that came from a --set override is located as "<file>: --set <text>".
#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "scenes/files/particle_quantity.hpp"
#include "scenes/scene_file/builder_args.hpp"
#include "scenes/builders/builders.hpp"
#include "scenes/scene_file/scene.hpp"
#include "scenes/scene_file/sections.hpp"
#include "scenes/mesh/read_mesh.hpp"

namespace tinydem {

namespace {

using namespace scene_toml;


// --- overrides ---

const std::vector<std::string> kTableSections = {"run", "material", "wall_material", "camera", "render", "quick", "output"};
const std::vector<std::string> kArraySections = {"particle", "spawn", "mesh", "event", "measure", "probe", "pair"};
// "material" is both: one [material], or named [[material]] entries.

// "section.key=value" or "array[k].key=value": value is TOML; the new node
// keeps "<origin> <text>" as its source path (origin "--set" or "quick.set"),
// so that validation errors about it point at the override.
void apply_override(const Reader& r, toml::table& root, const std::string& text, const std::string& via = "--set") {
  const std::string origin = via + " " + one_line(text);  // messages are one line
  auto bad = [&](const std::string& what) { throw InputError(r.file() + ": " + origin + ": " + what); };

  const auto eq = text.find('=');
  if (eq == std::string::npos) bad("expected section.key=value");
  const std::string lhs = trim(text.substr(0, eq));
  const auto dot = lhs.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == lhs.size()) bad("expected section.key=value");
  std::string section = lhs.substr(0, dot);
  const std::string key = trim(lhs.substr(dot + 1));

  // "spawn[2]": an entry of an array of tables.
  long index = -1;
  if (const auto open = section.find('['); open != std::string::npos) {
    char* end = nullptr;
    const std::string digits = section.substr(open + 1);
    index = std::strtol(digits.c_str(), &end, 10);
    if (digits.empty() || !std::isdigit(static_cast<unsigned char>(digits[0])) || std::string(end) != "]")
      bad("expected array[index].key=value");
    section = section.substr(0, open);
  }
  const bool array = is_one_of(section, kArraySections) || (section == "material" && index >= 0);
  if (section == "material") {
    const toml::node* m = root.get("material");
    if (index < 0 && m && m->is_array())
      bad("the scene's materials are [[material]] entries; name one: material[0]." + key + "=...");
    if (index >= 0 && m && m->is_table())
      bad("the scene's material is one [material] table, not [[material]] entries: material." + key + "=...");
  }
  if (array && index < 0)
    bad("[[" + section + "]] is an array of tables; name an entry: " + section + "[0]." + key + "=...");
  if (!array && index >= 0) bad("[" + section + "] is a table, not an array of tables");
  if (!array && !is_one_of(section, kTableSections))
    bad("unknown section '" + section + "'; allowed: " + join(kTableSections) + ", or " + join(kArraySections) +
        " with an index");

  toml::table parsed;
  try {
    parsed = toml::parse("v = " + text.substr(eq + 1), origin);
  } catch (const toml::parse_error& e) {
    bad("malformed TOML value: " + one_line(e.description()));
  }
  if (parsed.size() != 1 || !parsed.contains("v")) bad("expected a single TOML value after '='");

  toml::table* table = nullptr;
  if (array) {
    toml::array* a = root.get(section) ? root.get(section)->as_array() : nullptr;
    const std::size_t count = a ? a->size() : 0;
    if (static_cast<std::size_t>(index) >= count)
      bad("the scene has " + std::to_string(count) + " [[" + section + "]] entries, no " + section + "[" +
          std::to_string(index) + "]");
    table = a->get(static_cast<std::size_t>(index))->as_table();
  } else {
    toml::node* target = root.get(section);
    if (!target) target = &root.insert(section, toml::table{}).first->second;
    table = target->as_table();
  }
  if (!table) bad("'" + section + "' in the scene file is not a table");
  // Move (not copy) the node: toml++ keeps the source region only on moves.
  parsed.get("v")->visit([&](auto&& node) { table->insert_or_assign(key, std::move(node)); });
}

// [quick]: set = ["section.key=value", ...], applied by tinydem run --quick.
void apply_quick(const Reader& r, toml::table& root) {
  const toml::node* q = root.get("quick");
  if (!q) throw InputError(r.file() + ": --quick: the scene has no [quick] table of overrides");
  const toml::table* t = q->as_table();
  if (!t) r.fail(q, "quick", "expected a table [quick]");
  const Section s{*t, "quick"};
  r.check_keys(s, {"set"});
  const toml::node* set = r.find(s, "set", true);
  const toml::array* a = set->as_array();
  if (!a) r.fail(set, "quick.set", "expected an array of \"section.key=value\" strings");
  std::vector<std::string> texts;
  for (std::size_t i = 0; i < a->size(); ++i) texts.push_back(r.string(*a->get(i), "quick.set[" + std::to_string(i) + "]"));
  for (const std::string& text : texts) apply_override(r, root, text, "quick.set");
}

// --- sections ---



void check_sections(const Reader& r, const toml::table& root) {
  for (auto&& [k, v] : root) {
    const std::string key(k.str());
    if (key == "material") {
      if (!v.is_table() && !v.is_array())
        r.fail(&v, key, "expected a table [material], or named [[material]] entries");
    } else if (is_one_of(key, kTableSections)) {
      if (!v.is_table()) r.fail(&v, key, "expected a table [" + key + "]");
    } else if (!is_one_of(key, kArraySections)) {
      r.fail(&v, key,
             "unknown section; allowed: [run], [material] or [[material]], [wall_material], [camera], [render], "
             "[output], [quick], [[pair]], [[particle]], [[spawn]], [[mesh]], [[event]], [[measure]], [[probe]]");
    }
  }
}

std::optional<Section> table_section(const Reader& r, const toml::table& root, const std::string& name,
                                     bool required) {
  const toml::node* n = root.get(name);
  if (!n) {
    if (required) throw InputError(r.file() + ": [" + name + "]: missing table");
    return std::nullopt;
  }
  return Section{*n->as_table(), name};  // check_sections made sure it is a table
}


void check_readable(const Reader& r, const toml::node& n, const std::string& key, const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) r.fail(&n, key, "no such file '" + path + "'");
  if (fs::is_directory(path, ec)) r.fail(&n, key, "'" + path + "' is a directory, expected a file");
  // Before opening it: a FIFO would block the open, a device never ends.
  if (const std::string why = input_file_problem(path); !why.empty()) r.fail(&n, key, "'" + path + "': " + why);
  if (!std::ifstream(path)) r.fail(&n, key, "cannot read '" + path + "'");
}

unsigned read_effects(const Reader& r, const Section& s) {
  const toml::node* n = r.find(s, "effects", false);
  if (!n) return kRotation | kSliding | kRolling | kTwisting | kDrag;
  const toml::array* a = n->as_array();
  if (!a) r.fail(n, "run.effects", "expected an array of effect names (" + all_effect_names() + ")");
  unsigned bits = 0;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    const std::string key = "run.effects[" + std::to_string(i) + "]";
    const std::string name = r.string(e, key);
    const unsigned bit = effect_from_name(name);
    if (!bit) r.fail(&e, key, "unknown effect '" + name + "'; allowed: " + all_effect_names());
    bits |= bit;
  }
  return bits;
}

// run.periodic: ["x", "y"] -> kPeriodicX | kPeriodicY.
unsigned read_periodic(const Reader& r, const Section& s) {
  const toml::node* n = r.find(s, "periodic", false);
  if (!n) return 0;
  const toml::array* a = n->as_array();
  if (!a) r.fail(n, "run.periodic", "expected an array of axes, e.g. [\"x\", \"y\"]");
  unsigned bits = 0;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = *a->get(i);
    const std::string key = "run.periodic[" + std::to_string(i) + "]";
    const std::string axis = r.string(e, key);
    const unsigned bit = axis == "x" ? kPeriodicX : axis == "y" ? kPeriodicY : axis == "z" ? kPeriodicZ : 0u;
    if (!bit) r.fail(&e, key, "unknown axis '" + axis + "'; allowed: x, y, z");
    if (bits & bit) r.fail(&e, key, "axis '" + axis + "' named twice");
    bits |= bit;
  }
  return bits;
}

// [run]; returns the node of particles_file, read later (after [[particle]]).
const toml::node* read_run(const Reader& r, const Section& s, Scene& scene) {
  r.check_keys(s, {"duration", "frames", "dt", "gravity", "effects", "domain", "particles_file", "skin", "periodic"});
  scene.duration = r.number(s, "duration", kPositive);
  scene.frames = static_cast<int>(r.integer(s, "frames", 1));
  scene.dt = r.number(s, "dt", kPositive, 0.0);  // 0 = the reference step (docs/physics.md section 11)
  scene.gravity = r.vec3(s, "gravity", Vec3{0, 0, -9.81});
  scene.effects = read_effects(r, s);
  scene.domain = r.box(s, "domain");
  scene.skin = r.number(s, "skin", kNonNegative, 0.0);
  scene.periodic = read_periodic(r, s);
  const toml::node* file = r.find(s, "particles_file", false);
  if (file) r.string(*file, "run.particles_file");
  return file;
}

// [material], or one [[material]] entry (named: its `name` key too, read by read_materials).
Material read_material(const Reader& r, const Section& s, bool named = false) {
  std::vector<std::string> keys = {"density", "young", "poisson", "restitution", "sliding_friction", "rolling_friction",
                                   "twisting_friction", "viscosity", "normal_force", "surface_energy"};
  if (named) keys.insert(keys.begin(), "name");
  r.check_keys(s, keys);
  Material m;
  m.density = r.number(s, "density", kPositive);
  m.young = r.number(s, "young", kPositive);
  m.poisson = r.number(s, "poisson", kPoisson);
  m.restitution = r.number(s, "restitution", kRestitution);
  m.sliding_friction = r.number(s, "sliding_friction", kNonNegative, 0.3);
  m.rolling_friction = r.number(s, "rolling_friction", kNonNegative, 0.1);
  m.twisting_friction = r.number(s, "twisting_friction", kNonNegative, 2.0 / 3.0 * m.sliding_friction);
  m.viscosity = r.number(s, "viscosity", kNonNegative, 0.0);
  m.surface_energy = r.number(s, "surface_energy", kNonNegative, 0.0);  // docs/physics.md section 5.3
  // docs/physics.md section 5.2: keep the attractive end of a damped contact, or floor it at zero
  m.normal_force = choice(r, s, "normal_force", {"signed", "floored"}, "signed") == "floored" ? NormalForce::Floored
                                                                                             : NormalForce::Signed;
  return m;
}

// [material] (scene.material), or the [[material]] entries (scene.materials,
// scene.material_names; scene.material is the first).
void read_materials(const Reader& r, const toml::table& root, Scene& scene) {
  const toml::node* n = root.get("material");
  if (!n)
    throw InputError(r.file() + ": [material]: missing table (or named [[material]] entries, one per material)");
  if (const toml::table* t = n->as_table()) {
    scene.material = read_material(r, Section{*t, "material"});
    return;
  }
  const std::vector<Section> list = entries(r, root, "material");
  if (list.empty()) r.fail(n, "material", "expected at least one [[material]] entry");
  for (const Section& s : list) {
    if (scene.materials.size() == kMaxMaterials)
      r.fail(&s.table, s.name, "at most " + std::to_string(kMaxMaterials) + " [[material]] entries");
    const toml::node* name_node = r.find(s, "name", true);
    const std::string name = r.string(*name_node, s.name + ".name");
    if (name.empty()) r.fail(name_node, s.name + ".name", "expected a non-empty name");
    const auto dup = std::find(scene.material_names.begin(), scene.material_names.end(), name);
    if (dup != scene.material_names.end())
      r.fail(name_node, s.name + ".name",
             "duplicate material name '" + name + "' (also material[" +
                 std::to_string(dup - scene.material_names.begin()) + "])");
    scene.materials.push_back(read_material(r, s, true));
    scene.material_names.push_back(name);
  }
  scene.material = scene.materials.front();
}

// The index of the [[material]] a string node names, failing at it otherwise.
std::uint32_t material_index(const Reader& r, const toml::node& n, const std::string& key, const Scene& scene) {
  const std::string name = r.string(n, key);
  if (scene.material_names.empty())
    r.fail(&n, key,
           "the scene has no named materials (its one [material] is every particle's): name them in "
           "[[material]] entries to give '" + name + "'");
  const auto it = std::find(scene.material_names.begin(), scene.material_names.end(), name);
  if (it == scene.material_names.end())
    r.fail(&n, key, "unknown material '" + name + "'; the scene's materials: " + join(scene.material_names));
  return static_cast<std::uint32_t>(it - scene.material_names.begin());
}

// material = "<name>" of a [[particle]], [[spawn]] or [[mesh]]; nothing when absent.
std::optional<std::uint32_t> read_material_key(const Reader& r, const Section& s, const Scene& scene) {
  const toml::node* n = r.find(s, "material", false);
  if (!n) return std::nullopt;
  return material_index(r, *n, s.name + ".material", scene);
}

// [[pair]]: restitution and friction set for one pair of named materials.
void read_pairs(const Reader& r, const toml::table& root, Scene& scene) {
  for (const Section& s : entries(r, root, "pair")) {
    r.check_keys(s, {"materials", "restitution", "sliding_friction", "rolling_friction", "twisting_friction"});
    const toml::node* names = r.find(s, "materials", true);
    const std::string key = s.name + ".materials";
    if (scene.material_names.empty())
      r.fail(names, key, "the scene has no named materials: [[pair]] needs [[material]] entries");
    const toml::array* a = names->as_array();
    if (!a || a->size() != 2)
      r.fail(names, key, "expected two material names, [\"a\", \"b\"] (the same name twice: a material against itself)");
    PairOverride o;
    o.a = material_index(r, *a->get(0), key + "[0]", scene);
    o.b = material_index(r, *a->get(1), key + "[1]", scene);
    auto value = [&](const char* k, const Range& range) {
      return r.find(s, k, false) ? r.number(s, k, range) : -1.0;
    };
    o.restitution = value("restitution", kRestitution);
    o.sliding = value("sliding_friction", kNonNegative);
    o.rolling = value("rolling_friction", kNonNegative);
    o.twisting = value("twisting_friction", kNonNegative);
    if (o.restitution < 0 && o.sliding < 0 && o.rolling < 0 && o.twisting < 0)
      r.fail(&s.table, s.name,
             "expected at least one of restitution, sliding_friction, rolling_friction, twisting_friction");
    for (std::size_t k = 0; k < scene.pair_overrides.size(); ++k) {
      const PairOverride& p = scene.pair_overrides[k];
      if ((p.a == o.a && p.b == o.b) || (p.a == o.b && p.b == o.a))
        r.fail(names, key,
               "the pair '" + scene.material_names[o.a] + "', '" + scene.material_names[o.b] + "' is also pair[" +
                   std::to_string(k) + "]: expected each pair at most once");
    }
    scene.pair_overrides.push_back(o);
  }
}

// Walls share the particle material's restitution and friction (the contact
// law takes those from the particle); only the elastic constants differ,
// and the surface energy, which is the particles' unless set.
Material read_wall(const Reader& r, const std::optional<Section>& s, const Material& particle) {
  Material wall = particle;
  if (!s) {
    wall.young = kInf;  // rigid
    return wall;
  }
  r.check_keys(*s, {"young", "poisson", "surface_energy"});
  wall.young = r.number(*s, "young", kPositive);
  wall.poisson = r.number(*s, "poisson", kPoisson);
  wall.surface_energy = r.number(*s, "surface_energy", kNonNegative, particle.surface_energy);
  return wall;
}

// species = N of a [[particle]] or [[spawn]]: a whole number 0..255, default 0.
std::uint32_t read_species(const Reader& r, const Section& s) {
  const toml::node* n = r.find(s, "species", false);
  return n ? static_cast<std::uint32_t>(r.integer(*n, s.name + ".species", 0, kMaxSpecies)) : 0;
}

ParticleRow read_particle(const Reader& r, const Section& s, const Scene& scene) {
  r.check_keys(s, {"position", "radius", "velocity", "angular_velocity", "orientation", "species", "material"});
  ParticleRow p;
  p.species = read_species(r, s);
  p.material = read_material_key(r, s, scene).value_or(0);
  p.x = r.vec3(s, "position");
  p.R = r.number(s, "radius", kPositive);
  p.v = r.vec3(s, "velocity", Vec3{});
  p.w = r.vec3(s, "angular_velocity", Vec3{});
  if (const toml::node* n = r.find(s, "orientation", false)) {
    const auto q = r.numbers<4>(*n, s.name + ".orientation");
    const Quat quat{q[0], q[1], q[2], q[3]};
    if (!(norm2(quat) > 0)) r.fail(n, s.name + ".orientation", "expected a nonzero quaternion [w, x, y, z]");
    p.q = normalized(quat);
  }
  return p;
}

void read_particles_file(const Reader& r, const toml::node& n, Scene& scene) {
  const std::string path = r.resolve(r.string(n, "run.particles_file"));
  check_readable(r, n, "run.particles_file", path);
  ParticleTable rows;
  try {
    rows = read_particles_csv(path);
  } catch (const InputError& e) {  // it names the CSV file and line; add where the scene asked for it
    r.fail(&n, "run.particles_file", e.what());
  }
  scene.particles.insert(scene.particles.end(), rows.begin(), rows.end());
}

SpawnSpec read_spawn(const Reader& r, const Section& s, const Scene& scene) {
  r.check_keys(s, {"name", "box", "count", "radius", "velocity", "rate", "seed", "species", "material"});
  SpawnSpec sp;
  sp.species = read_species(r, s);
  sp.material = read_material_key(r, s, scene).value_or(0);
  sp.name = "spawn" + s.name.substr(s.name.find('[') + 1, s.name.find(']') - s.name.find('[') - 1);
  if (const toml::node* n = r.find(s, "name", false)) {
    sp.name = r.string(*n, s.name + ".name");
    if (sp.name.empty()) r.fail(n, s.name + ".name", "expected a non-empty name");
  }
  sp.box = r.box(s, "box");
  sp.count = static_cast<int>(r.integer(s, "count", 1));
  const toml::node* rad = r.find(s, "radius", true);
  const std::string key = s.name + ".radius";
  if (rad->is_array()) {
    const auto mm = r.numbers<2>(*rad, key);
    if (!(mm[0] > 0 && mm[0] <= mm[1])) r.fail(rad, key, "expected [min, max] with 0 < min <= max");
    sp.r_min = mm[0];
    sp.r_max = mm[1];
  } else {
    if (!rad->is_number()) r.fail(rad, key, "expected a number > 0 or [min, max]");
    sp.r_min = sp.r_max = r.number(*rad, key, kPositive);
  }
  sp.velocity = r.vec3(s, "velocity", Vec3{});
  sp.rate = static_cast<int>(r.integer(s, "rate", 1, 100));
  const toml::node* seed = r.find(s, "seed", false);
  if (seed) sp.seed = static_cast<std::uint64_t>(r.integer(*seed, s.name + ".seed", 0, LLONG_MAX));
  return sp;
}

// --- mesh entries ---

// Empty when the element is usable, else what is wrong with its points.
std::string geometry_problem(const Element& e) {
  const int n = vertex_count(e.shape);
  double size = 0;  // the largest distance between two of its points
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) size = std::max(size, norm(e.v[i] - e.v[j]));
  const Vec3 e1 = e.v[1] - e.v[0];
  switch (e.shape) {
    case Shape::Point:
      return {};
    case Shape::Segment:
      return size > 0 ? "" : "the two points coincide (zero length)";
    case Shape::Triangle:
      return norm(cross(e1, e.v[2] - e.v[0])) > 1e-12 * size * size ? "" : "the points are collinear (zero area)";
    case Shape::Rectangle:
      if (norm(e.v[0] + e.v[2] - e.v[1] - e.v[3]) > 1e-9 * size)
        return "the 4 points are not a parallelogram in cyclic order (expected v0 + v2 = v1 + v3)";
      return norm(cross(e1, e.v[3] - e.v[0])) > 1e-12 * size * size ? "" : "the points are collinear (zero area)";
  }
  return {};
}

Element read_shape(const Reader& r, const Section& s, const toml::node& shape_node, double radius, int group) {
  static const std::vector<std::string> kShapes = {"point", "segment", "triangle", "rectangle"};
  const std::string name = r.string(shape_node, s.name + ".shape");
  const auto it = std::find(kShapes.begin(), kShapes.end(), name);
  if (it == kShapes.end()) r.fail(&shape_node, s.name + ".shape", "unknown shape '" + name + "'; expected " + join(kShapes));
  Element e;
  e.shape = static_cast<Shape>(1 + (it - kShapes.begin()));
  e.radius = radius;
  e.group = group;

  const toml::node* pts = r.find(s, "points", true);
  const std::string key = s.name + ".points";
  const int n = vertex_count(e.shape);
  const toml::array* a = pts->as_array();
  if (!a || static_cast<int>(a->size()) != n)
    r.fail(pts, key, "expected " + std::to_string(n) + " points [x, y, z] for a " + name);
  for (int k = 0; k < n; ++k) e.v[k] = r.vec3(*a->get(k), key + "[" + std::to_string(k) + "]");
  const std::string problem = geometry_problem(e);
  if (!problem.empty()) r.fail(pts, key, problem);
  return e;
}

std::vector<Element> read_mesh_entry_file(const Reader& r, const Section& s, const toml::node& file_node,
                                          double radius, int group) {
  std::vector<double> radii;
  if (const toml::node* n = r.find(s, "radii", false)) {
    const toml::array* a = n->as_array();
    if (!a || a->empty()) r.fail(n, s.name + ".radii", "expected a non-empty array of numbers >= 0");
    for (std::size_t k = 0; k < a->size(); ++k)
      radii.push_back(r.number(*a->get(k), s.name + ".radii[" + std::to_string(k) + "]", kNonNegative));
  }
  const std::string key = s.name + ".file";
  const std::string path = r.resolve(r.string(file_node, key));
  check_readable(r, file_node, key, path);
  try {
    return read_mesh_file(path, radius, radii, group);
  } catch (const InputError& e) {  // it names the mesh file and line; add where the scene asked for it
    r.fail(&file_node, key, e.what());
  }
}

// The mean of the distinct vertices (STL repeats shared vertices per triangle).
Vec3 centroid(const std::vector<Element>& elements) {
  std::vector<std::array<double, 3>> pts;
  for (const Element& e : elements)
    for (int k = 0; k < vertex_count(e.shape); ++k) pts.push_back({e.v[k].x, e.v[k].y, e.v[k].z});
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  Vec3 sum;
  for (const auto& p : pts) sum += Vec3{p[0], p[1], p[2]};
  return pts.empty() ? sum : (1.0 / static_cast<double>(pts.size())) * sum;
}

// Adds a mesh group named name, failing on a duplicate name (at node).
int add_group(const Reader& r, const Section& s, const toml::node* node, const std::string& name, const Vec3& centre,
              Scene& scene) {
  const auto dup = std::find(scene.group_names.begin(), scene.group_names.end(), name);
  if (dup != scene.group_names.end())
    r.fail(node ? node : &s.table, s.name + ".group",
           "duplicate group name '" + name + "' (also mesh group " + std::to_string(dup - scene.group_names.begin()) + ")");
  MeshGroup g;
  g.centre = centre;
  scene.mesh.groups.push_back(g);
  scene.group_names.push_back(name);
  return static_cast<int>(scene.mesh.groups.size()) - 1;
}

// The entry's `group` key (and its node), or "mesh<k>" for the next group k.
std::pair<std::string, const toml::node*> group_name(const Reader& r, const Section& s, const Scene& scene) {
  const toml::node* n = r.find(s, "group", false);
  if (!n) return {"mesh" + std::to_string(scene.mesh.groups.size()), nullptr};
  const std::string name = r.string(*n, s.name + ".group");
  if (name.empty()) r.fail(n, s.name + ".group", "expected a non-empty name");
  return {name, n};
}

// builder = "<name>" with the builder's keys in the same table: one group
// per part of its output, "<group>" and "<group>.<part>".
void read_builder_entry(const Reader& r, const Section& s, const toml::node& builder_node, Scene& scene) {
  const std::string builder = r.string(builder_node, s.name + ".builder");
  const auto [name, name_node] = group_name(r, s, scene);
  const TomlBuilderArgs args(s.table, r.file(), s.name, {"builder", "group", "accept", "sides", "material"});
  const std::vector<BuiltPart> parts = build(builder, args);
  args.check_all_used(builder);
  for (const BuiltPart& part : parts) {
    if (part.elements.empty()) continue;
    const int group = add_group(r, s, name_node, part.name.empty() ? name : name + "." + part.name, part.centre, scene);
    for (Element e : part.elements) {
      bool finite = true;
      for (int k = 0; k < vertex_count(e.shape); ++k) finite = finite && is_finite(e.v[k]);
      const std::string problem = finite ? geometry_problem(e) : "coordinates beyond the range of double";
      if (!problem.empty())
        r.fail(&builder_node, s.name + ".builder",
               "builder '" + builder + "' made a degenerate element (" + problem + "); check its parameters");
      e.group = group;
      scene.mesh.elements.push_back(e);
    }
  }
}

// accept = [...]: mesh-check problems the run goes ahead with (docs/mesh-check.md).
std::vector<std::string> read_accept(const Reader& r, const Section& s) {
  static const std::vector<std::string> kinds = {"degenerate", "self_intersection", "orientation", "non_manifold"};
  std::vector<std::string> out;
  const toml::node* n = r.find(s, "accept", false);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) r.fail(n, s.name + ".accept", "expected an array of problem kinds (" + join(kinds) + ")");
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string key = s.name + ".accept[" + std::to_string(i) + "]";
    const std::string kind = r.string(*a->get(i), key);
    if (!is_one_of(kind, kinds)) r.fail(a->get(i), key, "unknown problem kind '" + kind + "'; allowed: " + join(kinds));
    out.push_back(kind);
  }
  return out;
}

void read_mesh_elements(const Reader& r, const Section& s, Scene& scene);

void read_mesh_entry(const Reader& r, const Section& s, Scene& scene) {
  const std::vector<std::string> accept = read_accept(r, s);
  // sides: which side of the faces the particles are on ("both": thin sheets).
  const std::string sides = choice(r, s, "sides", {"both", "front", "back"}, "both");
  // material: what every group of the entry is made of (MeshGroup::material:
  // the named material's index + 1); omitted: [wall_material] (slot 0).
  const std::optional<std::uint32_t> material = read_material_key(r, s, scene);
  const std::uint8_t slot = material ? static_cast<std::uint8_t>(*material + 1) : 0;
  const std::size_t first = scene.mesh.groups.size();
  read_mesh_elements(r, s, scene);
  scene.group_accepts.resize(scene.mesh.groups.size(), accept);
  for (std::size_t g = first; g < scene.mesh.groups.size(); ++g) {
    scene.mesh.groups[g].sides = sides == "front" ? 1 : sides == "back" ? -1 : 0;
    scene.mesh.groups[g].material = slot;
  }
}

void read_mesh_elements(const Reader& r, const Section& s, Scene& scene) {
  if (const toml::node* builder = r.find(s, "builder", false)) {
    for (const char* other : {"shape", "file"})
      if (const toml::node* n = r.find(s, other, false))
        r.fail(n, s.name, std::string("expected one of 'shape', 'file' or 'builder', not both '") + other + "' and 'builder'");
    read_builder_entry(r, s, *builder, scene);
    return;
  }
  r.check_keys(s, {"shape", "points", "file", "radius", "radii", "group", "accept", "sides", "material"});
  const int group = static_cast<int>(scene.mesh.groups.size());
  const double radius = r.number(s, "radius", kNonNegative, 0.0);
  const toml::node* shape = r.find(s, "shape", false);
  const toml::node* file = r.find(s, "file", false);
  if (shape && file) r.fail(file, s.name, "expected either 'shape' or 'file', not both");
  if (!shape && !file) r.fail(&s.table, s.name, "missing key 'shape' or 'file' (or 'builder')");
  if (shape) {
    if (const toml::node* n = r.find(s, "radii", false)) r.fail(n, s.name + ".radii", "only allowed with 'file'");
  } else if (const toml::node* n = r.find(s, "points", false)) {
    r.fail(n, s.name + ".points", "only allowed with 'shape'");
  }
  std::vector<Element> elements =
      shape ? std::vector<Element>{read_shape(r, s, *shape, radius, group)} : read_mesh_entry_file(r, s, *file, radius, group);

  const auto [name, name_node] = group_name(r, s, scene);
  add_group(r, s, name_node, name, centroid(elements), scene);
  scene.mesh.elements.insert(scene.mesh.elements.end(), elements.begin(), elements.end());
}

// --- [camera] and [render]: how pictures look (docs/rendering.md) ---




RenderKeys read_render(const Reader& r, const Section& s) {
  r.check_keys(s, {"size", "color_by", "range", "pattern", "overlay", "antialias", "shadows", "title", "mesh_opacity",
                   "mesh_glass", "background", "force_network", "force_scale", "value", "value_name",
                   "material_names", "frame_interval", "max_time", "max_frame", "max_count"});
  RenderKeys k;
  if (const toml::node* n = r.find(s, "size", false)) {
    const toml::array* a = n->as_array();
    const std::string expected = "expected [width, height], integers in [" + std::to_string(kImageSideMin) + ", " +
                                 std::to_string(kImageSideMax) + "]";
    if (!a || a->size() != 2) r.fail(n, "render.size", expected);
    std::array<int, 2> size{};
    for (std::size_t i = 0; i < 2; ++i) {
      if (!a->get(i)->is_integer()) r.fail(a->get(i), "render.size", expected);
      size[i] = static_cast<int>(r.integer(*a->get(i), "render.size", kImageSideMin, kImageSideMax));
    }
    k.size = size;
  }
  k.color_by = choice(r, s, "color_by", {"id", "radius", "speed", "none", "force", "species", "value", "material"}, k.color_by);
  if (const toml::node* n = r.find(s, "range", false)) {
    const auto lh = r.numbers<2>(*n, "render.range");
    if (!(lh[0] < lh[1])) r.fail(n, "render.range", "expected [lo, hi] with lo < hi");
    k.range = lh;
  }
  k.pattern = choice(r, s, "pattern", {"checker", "beachball", "plain"}, k.pattern);
  k.overlay = boolean(r, s, "overlay", k.overlay);
  k.antialias = boolean(r, s, "antialias", k.antialias);
  k.shadows = boolean(r, s, "shadows", k.shadows);
  if (const toml::node* n = r.find(s, "title", false)) k.title = r.string(*n, "render.title");
  k.mesh_opacity = r.number(s, "mesh_opacity", Range{0, 1, false, false, "in [0, 1]"}, k.mesh_opacity);
  k.mesh_glass = boolean(r, s, "mesh_glass", k.mesh_glass);
  if (const toml::node* n = r.find(s, "background", false)) {
    const Vec3 c = r.vec3(s, "background");
    for (int i = 0; i < 3; ++i)
      if (!(c[i] >= 0 && c[i] <= 1)) r.fail(n, "render.background", "expected [r, g, b], each in [0, 1]");
    k.background = c;
  }
  k.force_network = boolean(r, s, "force_network", k.force_network);
  if (r.find(s, "force_scale", false))
    k.force_scale = r.number(s, "force_scale", Range{0, 1e300, true, false, "a force > 0, N"}, 1.0);
  k.value = choice(r, s, "value", particle_quantity_names(), k.value);  // the quantities of the CSV columns
  if (const toml::node* n = r.find(s, "value_name", false)) k.value_name = r.string(*n, "render.value_name");
  if (const toml::node* n = r.find(s, "material_names", false)) {
    const toml::array* a = n->as_array();
    if (!a) r.fail(n, "render.material_names", "expected an array of strings");
    for (std::size_t i = 0; i < a->size(); ++i) k.material_names.push_back(r.string(*a->get(i), "render.material_names"));
  }
  if (r.find(s, "frame_interval", false))
    k.frame_interval = r.number(s, "frame_interval", Range{0, 1e300, false, false, ">= 0, s"}, 0.0);
  if (r.find(s, "max_time", false)) k.max_time = r.number(s, "max_time", Range{0, 1e300, false, false, ">= 0, s"}, 0.0);
  if (r.find(s, "max_frame", false)) k.max_frame = r.integer(s, "max_frame", 0, 0);
  if (r.find(s, "max_count", false)) k.max_count = r.integer(s, "max_count", 0, 0);
  return k;
}

}  // namespace

namespace scene_toml {
CameraKeys read_camera(const Reader& r, const Section& s) {
  r.check_keys(s, {"position", "target", "up", "fov", "orbit", "frame", "frame_cut"});
  CameraKeys c;
  if (r.find(s, "position", false)) c.position = r.vec3(s, "position");
  if (r.find(s, "target", false)) c.target = r.vec3(s, "target");
  if (const toml::node* n = r.find(s, "up", false)) {
    c.up = r.vec3(s, "up");
    if (!(norm(*c.up) > 0)) r.fail(n, s.name + ".up", "expected a nonzero vector");
  }
  c.fov = r.number(s, "fov", Range{0, 180, true, true, "in (0, 180) degrees"}, 35.0);
  c.orbit = r.number(s, "orbit", kAnyNumber, 0.0);
  if (r.find(s, "frame", false)) c.frame = r.box(s, "frame");
  if (r.find(s, "frame_cut", false)) c.frame_cut = r.number(s, "frame_cut", Range{1, 2, false, false, "in [1, 2]"}, 2.0);
  if (c.position && c.target) {
    const toml::node* n = r.find(s, "position", false);
    if (*c.position == *c.target) r.fail(n, s.name + ".position", "must differ from camera.target");
    if (c.up && norm(cross(*c.position - *c.target, *c.up)) == 0)
      r.fail(n, s.name + ".position", "the line of sight is parallel to camera.up");
  }
  return c;
}
}  // namespace scene_toml

PictureKeys read_picture_keys(const std::string& path, const std::vector<std::string>& overrides) {
  const Reader r(path);
  std::error_code ec;
  toml::table root;
  if (fs::exists(path, ec) && !(fs::is_regular_file(path, ec) && fs::file_size(path, ec) == 0)) root = r.parse();
  for (const std::string& o : overrides) apply_override(r, root, o);
  for (auto&& [k, v] : root) {
    const std::string key(k.str());
    if (key != "camera" && key != "render" && key != "event")
      r.fail(&v, key, "unknown section; allowed: [camera], [render], [[event]] (camera events)");
    if (key != "event" && !v.is_table()) r.fail(&v, key, "expected a table [" + key + "]");
  }
  PictureKeys keys;
  if (auto s = table_section(r, root, "camera", false)) keys.camera = read_camera(r, *s);
  if (auto s = table_section(r, root, "render", false)) keys.render = read_render(r, *s);
  keys.camera_events = read_camera_events(r, root);
  return keys;
}

Scene read_scene(const std::string& path, const std::vector<std::string>& overrides, bool quick) {
  const Reader r(path);
  toml::table root = r.parse();
  if (quick) apply_quick(r, root);
  for (const std::string& o : overrides) apply_override(r, root, o);
  check_sections(r, root);

  Scene scene;
  scene.file = path;
  scene.name = fs::path(path).stem().string();
  scene.quick = quick;

  const toml::node* particles_file = read_run(r, *table_section(r, root, "run", true), scene);
  read_materials(r, root, scene);
  read_pairs(r, root, scene);
  scene.wall = read_wall(r, table_section(r, root, "wall_material", false), scene.material);

  for (const Section& s : entries(r, root, "particle")) scene.particles.push_back(read_particle(r, s, scene));
  const std::size_t particle_entries = scene.particles.size();
  if (particles_file) read_particles_file(r, *particles_file, scene);
  for (const Section& s : entries(r, root, "spawn")) {
    scene.spawns.push_back(read_spawn(r, s, scene));
    for (std::size_t k = 0; k + 1 < scene.spawns.size(); ++k)
      if (scene.spawns[k].name == scene.spawns.back().name)
        r.fail(s.table.get("name"), s.name + ".name", "duplicate spawn name '" + scene.spawns[k].name + "'");
  }
  for (const Section& s : entries(r, root, "mesh")) read_mesh_entry(r, s, scene);
  if (auto s = table_section(r, root, "camera", false)) scene.camera = read_camera(r, *s);
  if (auto s = table_section(r, root, "render", false)) scene.render = read_render(r, *s);
  if (auto s = table_section(r, root, "output", false)) {
    r.check_keys(*s, {"contacts"});
    if (const toml::node* n = r.find(*s, "contacts", false)) {
      if (!n->is_boolean()) r.fail(n, "output.contacts", "expected true or false");
      scene.output_contacts = n->value_or(false);
    }
  }
  read_events(r, root, scene);
  read_measures(r, root, scene);
  read_probes(r, root, scene);
  validate_scene(r, root, scene, particle_entries);

  if (!scene.mesh.elements.empty()) scene.effects |= kMesh;
  if (scene.material.viscosity == 0) scene.effects &= ~kDrag;  // drag with eta = 0 would cost and do nothing
  scene.effects = canonical_effects(scene.effects);
  return scene;
}

}  // namespace tinydem
