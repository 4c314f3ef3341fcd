#include "scenes/output/restart_file.hpp"

#include <cstring>
#include <fstream>
#include <iterator>
#include <type_traits>
#include <utility>

#include "scenes/files/atomic_file.hpp"
#include "scenes/files/input_error.hpp"

namespace tinydem {

namespace {

// The format's tag: "TDMRST" and two digits of its version, raised whenever
// the layout changes (05: the species of each particle id; 06: the number
// of materials and each particle's material). Files of format 05 read too,
// as of one material.
constexpr char kMagic[8] = {'T', 'D', 'M', 'R', 'S', 'T', '0', '6'};
constexpr int kVersion = 6, kOldestVersion = 5;

std::uint64_t fnv1a(std::uint64_t h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t k = 0; k < n; ++k) h = (h ^ p[k]) * 1099511628211ull;
  return h;
}

// Little helpers that write plain values and vectors of plain values.
struct Writer {
  std::string bytes;
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void put(const std::vector<T>& v) {
    put(std::uint64_t(v.size()));
    if (!v.empty()) bytes.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void put(const std::string& s) {
    put(std::uint64_t(s.size()));
    bytes += s;
  }
  void put(const Element& e) {  // field by field: no padding bytes in the file
    put(std::uint8_t(e.shape));
    for (const Vec3& v : e.v) put(v);
    put(e.radius);
    put(std::int32_t(e.group));
  }
  void put(const std::vector<Element>& v) {
    put(std::uint64_t(v.size()));
    for (const Element& e : v) put(e);
  }
  void put(const MeshGroup& g) {
    put(g.centre);
    put(g.velocity);
    put(g.angular_velocity);
    put(std::uint8_t(g.active));
    put(std::int8_t(g.sides));
  }
  void put(const PairList& l) {
    put(l.start);
    put(l.other);
    put(l.u_s);
    put(l.u_r);
    put(l.u_t);
  }
};

struct Reader {
  const std::string& path;
  const std::string& bytes;
  std::size_t at = 0;
  int version = kVersion;  // of the file, once check_whole has read it

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path + ": restart file " + what + " (at byte " + std::to_string(at) + ")");
  }
  void need(std::size_t n) const {
    if (n > bytes.size() - at) fail("is truncated");
  }
  template <class T>
  void get(T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof v);
    std::memcpy(&v, bytes.data() + at, sizeof v);
    at += sizeof v;
  }
  std::uint64_t count(std::size_t item_size) {
    std::uint64_t n = 0;
    get(n);
    if (item_size > 0 && n > (bytes.size() - at) / item_size) fail("is truncated");
    return n;
  }
  template <class T>
  void get(std::vector<T>& v) {
    const std::uint64_t n = count(sizeof(T));
    v.resize(n);
    if (n > 0) std::memcpy(v.data(), bytes.data() + at, n * sizeof(T));
    at += n * sizeof(T);
  }
  void get(std::string& s) {
    const std::uint64_t n = count(1);
    s.assign(bytes, at, n);
    at += n;
  }
  void get(Element& e) {
    std::uint8_t shape = 0;
    get(shape);
    if (shape < 1 || shape > 4) fail("has an element of unknown shape");
    e.shape = Shape(shape);
    for (Vec3& v : e.v) get(v);
    get(e.radius);
    std::int32_t group = 0;
    get(group);
    e.group = group;
  }
  void get(std::vector<Element>& v) {
    v.resize(count(1 + 12 * 8 + 8 + 4));
    for (Element& e : v) get(e);
  }
  void get(MeshGroup& g) {
    get(g.centre);
    get(g.velocity);
    get(g.angular_velocity);
    std::uint8_t active = 0;
    get(active);
    g.active = active != 0;
    std::int8_t sides = 0;
    get(sides);
    if (sides < -1 || sides > 1) fail("has a mesh group of unknown sides");
    g.sides = sides;
  }
  void get(PairList& l) {
    get(l.start);
    get(l.other);
    get(l.u_s);
    get(l.u_r);
    get(l.u_t);
  }
};

void put_particles(Writer& w, const Particles& p) {
  w.put(p.x);
  w.put(p.v);
  w.put(p.w);
  w.put(p.q);
  w.put(p.R);
  w.put(p.inv_m);
  w.put(p.inv_I);
  w.put(p.id);
  w.put(p.material);
}

// materials: how many the scene has; each particle's must be one of them.
void get_particles(Reader& r, Particles& p, std::size_t materials) {
  r.get(p.x);
  r.get(p.v);
  r.get(p.w);
  r.get(p.q);
  r.get(p.R);
  r.get(p.inv_m);
  r.get(p.inv_I);
  r.get(p.id);
  const std::size_t n = p.x.size();
  if (r.version >= 6)
    r.get(p.material);
  else
    p.material.assign(n, 0);  // format 05: of one material
  if (p.v.size() != n || p.w.size() != n || p.q.size() != n || p.R.size() != n || p.inv_m.size() != n ||
      p.inv_I.size() != n || p.id.size() != n || p.material.size() != n)
    r.fail("has particle arrays of different lengths");
  for (std::uint8_t m : p.material)
    if (m >= materials) r.fail("has a particle of material " + std::to_string(m) + ", which the scene does not have");
}

// Lists must index within the particles and the mesh, so that a damaged
// file cannot send the solver out of bounds.
void check_list(const Reader& r, const PairList& l, std::size_t rows, std::size_t partners) {
  if (l.start.empty() || l.start.front() != 0 || l.start.back() != l.other.size()) r.fail("has a broken pair list");
  if (l.start.size() - 1 > rows) r.fail("has a pair list longer than the particles");
  for (std::size_t i = 0; i + 1 < l.start.size(); ++i)
    if (l.start[i] > l.start[i + 1]) r.fail("has a broken pair list");
  for (std::uint32_t j : l.other)
    if (j >= partners) r.fail("has a pair list out of range");
  for (std::size_t h : {l.u_s.size(), l.u_r.size(), l.u_t.size()})
    if (h != 0 && h != l.other.size()) r.fail("has springs that do not match its pairs");
}

}  // namespace

std::uint64_t scene_fingerprint(const std::string& scene_file, const std::vector<std::string>& overrides) {
  std::uint64_t h = 14695981039346656037ull;
  const std::string text = read_file(scene_file);
  h = fnv1a(h, text.data(), text.size());
  for (const std::string& o : overrides) {
    h = fnv1a(h, "\n", 1);
    h = fnv1a(h, o.data(), o.size());
  }
  return h;
}

std::string encode_restart(const Simulation& sim, int frame, std::uint64_t fingerprint, const RestartRun& run) {
  const WorldState s = sim.world().state();
  Writer w;
  w.bytes.append(kMagic, sizeof kMagic);
  w.put(fingerprint);
  w.put(std::int32_t(frame));
  w.put(std::uint8_t(run.pictures));
  w.put(std::int32_t(run.size[0]));
  w.put(std::int32_t(run.size[1]));
  w.put(std::uint8_t(run.vtk));
  w.put(std::uint64_t(run.files.size()));
  for (const std::string& f : run.files) w.put(f);
  w.put(std::uint32_t(sim.world().material_count()));
  put_particles(w, s.particles);
  w.put(s.pairs);
  w.put(s.mesh_pairs);
  w.put(s.x_built);
  w.put(s.mesh.elements);
  w.put(std::uint64_t(s.mesh.groups.size()));
  for (const MeshGroup& g : s.mesh.groups) w.put(g);
  w.put(s.mesh_built);
  for (double d : {s.time, s.dt, s.skin, s.binned_r_max, s.max_speed, s.moved}) w.put(d);
  for (std::int64_t k : {s.step_count, s.rebuilds, s.last_sort, s.tunnelling_steps}) w.put(k);
  w.put(s.removed);
  w.put(s.removed_nonfinite);
  w.put(s.next_id);
  w.put(std::uint8_t(s.need_rebuild));
  w.put(std::uint8_t(s.mesh_dirty));
  w.put(std::uint64_t(sim.spawners().size()));
  for (const Spawner& sp : sim.spawners()) {
    w.put(std::int32_t(sp.placed()));
    w.put(sp.state());
  }
  w.put(sim.species_by_id());
  w.put(fnv1a(14695981039346656037ull, w.bytes.data(), w.bytes.size()));  // checksum of all before it
  return std::move(w.bytes);
}

void write_restart(const std::string& path, const std::string& bytes) {
  write_file_atomically(path, [&](std::FILE* f) {
    if (std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size())
      throw std::system_error(errno, std::generic_category());
  });
}

namespace {

// The version of a tag "TDMRSTnn" this build reads, or 0.
int version_of(const std::string& bytes) {
  if (bytes.size() < sizeof kMagic || std::memcmp(bytes.data(), kMagic, 6) != 0) return 0;
  for (int v = kOldestVersion; v <= kVersion; ++v) {
    const char digits[2] = {char('0' + v / 10), char('0' + v % 10)};
    if (std::memcmp(bytes.data() + 6, digits, 2) == 0) return v;
  }
  return 0;
}

// The magic and the checksum, and sets r.version; InputError naming the file otherwise.
void check_whole(Reader& r) {
  const std::string& bytes = r.bytes;
  r.version = version_of(bytes);
  if (bytes.size() >= sizeof kMagic && std::memcmp(bytes.data(), kMagic, 6) == 0 && r.version == 0) {
    std::string format = bytes.substr(6, 2);
    for (char& c : format)
      if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
    r.fail("is of format " + format + ", written by another version of tinydem (this one reads formats 0" +
           std::to_string(kOldestVersion) + " and " + std::string(kMagic + 6, 2) +
           "): run the scene again without --resume");
  }
  if (bytes.size() < sizeof kMagic + 8 || r.version == 0) r.fail("is not a tinydem restart file of this version");
  std::uint64_t sum = 0;
  std::memcpy(&sum, bytes.data() + bytes.size() - 8, 8);
  if (fnv1a(14695981039346656037ull, bytes.data(), bytes.size() - 8) != sum) r.fail("is damaged (checksum)");
}

RestartRun get_run(Reader& r) {
  RestartRun run;
  std::uint8_t pictures = 0, vtk = 0;
  std::int32_t w = 0, h = 0;
  r.get(pictures);
  r.get(w);
  r.get(h);
  r.get(vtk);
  run.pictures = pictures != 0;
  run.size = {w, h};
  run.vtk = vtk != 0;
  run.files.resize(r.count(8));
  for (std::string& f : run.files) r.get(f);
  return run;
}

}  // namespace

std::optional<RestartRun> read_restart_run(const std::string& path) {
  try {
    const std::string bytes = read_file(path);
    Reader r{path, bytes};
    check_whole(r);
    r.at = sizeof kMagic + 8 + 4;  // past the fingerprint and the frame
    return get_run(r);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

int read_restart(const std::string& path, Simulation& sim, std::uint64_t fingerprint) {
  std::string bytes;
  try {
    bytes = read_file(path);
  } catch (const std::exception& e) {
    throw InputError(e.what());
  }
  Reader r{path, bytes};
  check_whole(r);
  r.at = sizeof kMagic;
  std::uint64_t print = 0;
  r.get(print);
  if (print != fingerprint) r.fail("was written for another scene file or other --set values");
  std::int32_t frame = 0;
  r.get(frame);
  if (frame < 0 || frame > sim.scene().frames) r.fail("names a frame outside the run");
  get_run(r);  // read_restart_run's

  // The scene's materials: a resume with a scene of other materials would
  // give particles materials they never had.
  std::uint32_t materials = 1;  // format 05: one
  if (r.version >= 6) r.get(materials);
  const std::size_t scene_materials = sim.world().material_count();
  if (materials != scene_materials)
    r.fail("was written for a scene of " + std::to_string(materials) + " material" + (materials == 1 ? "" : "s") +
           ", and this scene has " + std::to_string(scene_materials) + ": run the scene again without --resume");

  WorldState s;
  get_particles(r, s.particles, scene_materials);
  r.get(s.pairs);
  r.get(s.mesh_pairs);
  r.get(s.x_built);
  r.get(s.mesh.elements);
  s.mesh.groups.resize(r.count(1));
  for (MeshGroup& g : s.mesh.groups) r.get(g);
  r.get(s.mesh_built);
  for (double* d : {&s.time, &s.dt, &s.skin, &s.binned_r_max, &s.max_speed, &s.moved}) r.get(*d);
  for (std::int64_t* k : {&s.step_count, &s.rebuilds, &s.last_sort, &s.tunnelling_steps}) r.get(*k);
  r.get(s.removed);
  r.get(s.removed_nonfinite);
  r.get(s.next_id);
  std::uint8_t need = 0, dirty = 0;
  r.get(need);
  r.get(dirty);
  s.need_rebuild = need != 0;
  s.mesh_dirty = dirty != 0;

  const std::size_t n = s.particles.size();
  check_list(r, s.pairs, n, n);
  check_list(r, s.mesh_pairs, n, s.mesh.elements.size());
  if (s.x_built.size() > n || s.mesh.elements.size() != sim.world().mesh().elements.size() ||
      s.mesh.groups.size() != sim.world().mesh().groups.size() ||
      (!s.mesh_built.empty() && s.mesh_built.size() != s.mesh.elements.size()))
    r.fail("does not match the scene's mesh");
  for (const Element& e : s.mesh.elements)
    if (e.group < 0 || std::size_t(e.group) >= s.mesh.groups.size()) r.fail("has an element of no group");
  // What each group is made of is the scene's, never changed by a run.
  for (std::size_t g = 0; g < s.mesh.groups.size(); ++g) s.mesh.groups[g].material = sim.world().mesh().groups[g].material;

  std::uint64_t spawners = 0;
  r.get(spawners);
  if (spawners != sim.spawners().size()) r.fail("does not match the scene's spawns");
  for (Spawner& sp : sim.spawners()) {
    std::int32_t placed = 0;
    std::string state;
    r.get(placed);
    r.get(state);
    if (!sp.restore(placed, state)) r.fail("has a broken spawner state");
  }
  std::vector<std::uint32_t> species;
  r.get(species);
  if (species.size() != s.next_id) r.fail("has species for another number of particles");
  sim.world().restore(s);
  sim.restore_species(std::move(species));
  sim.sync_events();
  return frame;
}

}  // namespace tinydem
