#include "scenes/output/picture_settings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "scenes/files/atomic_file.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/output/mesh_csv.hpp"

namespace tinydem {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
const Box kEmpty{{kInf, kInf, kInf}, {-kInf, -kInf, -kInf}};

void grow(Box& b, const Vec3& p, double r) {
  for (int k = 0; k < 3; ++k) {
    b.lo[k] = std::min(b.lo[k], p[k] - r);
    b.hi[k] = std::max(b.hi[k], p[k] + r);
  }
}

bool is_empty(const Box& b) { return !(b.lo.x <= b.hi.x && b.lo.y <= b.hi.y && b.lo.z <= b.hi.z); }

void grow_by_mesh(Box& b, const Mesh& mesh, std::vector<std::pair<Vec3, double>>& content) {
  for (const Element& e : active_elements(mesh))
    for (int k = 0; k < vertex_count(e.shape); ++k) {
      grow(b, e.v[k], e.radius);
      content.push_back({e.v[k], e.radius});
    }
}

// The smallest frame_cut in [1, 2] whose octagon (across up, when up is
// along an axis) holds every content sphere, as far as it lies in the frame.
double frame_cut(const Box& frame, const Vec3& up, const std::vector<std::pair<Vec3, double>>& content) {
  int axis = -1;
  for (int k = 0; k < 3; ++k)
    if (std::abs(up[k]) > 0.999 * norm(up)) axis = k;
  if (axis < 0 || content.empty()) return 2;
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  const double hi_ = 0.5 * (frame.hi[i] - frame.lo[i]), hj = 0.5 * (frame.hi[j] - frame.lo[j]);
  if (!(hi_ > 0 && hj > 0)) return 2;
  const double ci = 0.5 * (frame.hi[i] + frame.lo[i]), cj = 0.5 * (frame.hi[j] + frame.lo[j]);
  double cut = 1;
  for (const auto& [x, r] : content) {
    // The sphere's reach in the octagon's norm, clamped to the frame (a face
    // larger than the frame, such as a floor, covers its corners).
    const double di = std::abs(x[i] - ci), dj = std::abs(x[j] - cj);
    cut = std::max(cut, std::min(di + r, hi_) / hi_ + std::min(dj + r, hj) / hj);
  }
  // A little room, and a round figure for render.toml.
  return std::min(2.0, std::ceil(100 * cut * 1.01) / 100);
}

// A box no thinner than a thousandth of its largest side (a lone floor is flat).
Box thickened(Box b) {
  const double size = std::max({b.hi.x - b.lo.x, b.hi.y - b.lo.y, b.hi.z - b.lo.z, 1e-9});
  for (int k = 0; k < 3; ++k)
    if (b.hi[k] - b.lo[k] < 1e-3 * size) {
      b.lo[k] -= 0.5e-3 * size;
      b.hi[k] += 0.5e-3 * size;
    }
  return b;
}

// [lo, hi] for a colour map; a single value gets a band around it.
std::pair<double, double> band(double lo, double hi) {
  if (!(lo <= hi)) return {0, 1};
  if (lo == hi) return lo > 0 ? std::make_pair(0.9 * lo, 1.1 * lo) : std::make_pair(lo - 1, lo + 1);
  return {lo, hi};
}

// The spin of a particle of the smallest radius rolling at the top speed.
double spin_high(double speed_hi, double r_min) {
  const double w = speed_hi / r_min;
  return std::isfinite(w) && w > 0 ? w : speed_hi;
}

std::string number(double x) {  // round trip, and always a TOML float (so -0.0 stays -0.0)
  char s[40];
  std::snprintf(s, sizeof s, "%.17g", x);
  std::string t = s;
  if (t.find_first_of(".eEn") == std::string::npos) t += ".0";
  return t;
}

std::string vec(const Vec3& v) { return "[" + number(v.x) + ", " + number(v.y) + ", " + number(v.z) + "]"; }

std::string toml_string(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char u[8];
      std::snprintf(u, sizeof u, "\\u%04x", c);
      out += u;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

}  // namespace

std::array<int, 2> parse_size(const std::string& flag, const std::string& text) {
  const std::string expected = flag + ": expected WxH with each side an integer in [" + std::to_string(kImageSideMin) +
                               ", " + std::to_string(kImageSideMax) + "], got '" + text + "'";
  const auto x = text.find('x');
  if (x == std::string::npos) throw InputError(expected);
  std::array<int, 2> size{};
  const std::string parts[2] = {text.substr(0, x), text.substr(x + 1)};
  for (int k = 0; k < 2; ++k) {
    const std::string& p = parts[k];
    if (p.empty() || p.size() > 9 || p.find_first_not_of("0123456789") != std::string::npos) throw InputError(expected);
    const long v = std::strtol(p.c_str(), nullptr, 10);
    if (v < kImageSideMin || v > kImageSideMax) throw InputError(expected);
    size[k] = static_cast<int>(v);
  }
  return size;
}

PictureDefaults scene_defaults(const Scene& scene) {
  PictureDefaults d;
  d.material_names = scene.material_names;
  Box b = kEmpty;
  grow_by_mesh(b, scene.mesh, d.content);
  double r_lo = kInf, r_hi = -kInf, v0 = 0;
  std::uint32_t species = 0;
  for (const ParticleRow& p : scene.particles) {
    grow(b, p.x, p.R);
    d.content.push_back({p.x, p.R});
    r_lo = std::min(r_lo, p.R);
    r_hi = std::max(r_hi, p.R);
    v0 = std::max(v0, norm(p.v));
    species = std::max(species, p.species);
  }
  for (const SpawnSpec& s : scene.spawns) {
    grow(b, s.box.lo, s.r_max);
    grow(b, s.box.hi, s.r_max);
    for (int k = 0; k < 4; ++k)  // the corners of the box across z (the others repeat them)
      d.content.push_back({{k & 1 ? s.box.hi.x : s.box.lo.x, k & 2 ? s.box.hi.y : s.box.lo.y, s.box.hi.z}, s.r_max});
    r_lo = std::min(r_lo, s.r_min);
    r_hi = std::max(r_hi, s.r_max);
    v0 = std::max(v0, norm(s.velocity));
    species = std::max(species, s.species);
  }
  for (int k = 0; k < 3; ++k) {  // what lies outside the domain is removed anyway
    b.lo[k] = std::max(b.lo[k], scene.domain.lo[k]);
    b.hi[k] = std::min(b.hi[k], scene.domain.hi[k]);
  }
  d.frame = thickened(is_empty(b) ? scene.domain : b);
  const double g = norm(scene.gravity);
  d.up = g > 0 ? (-1.0 / g) * scene.gravity : Vec3{0, 0, 1};
  std::tie(d.radius_lo, d.radius_hi) = band(r_lo, r_hi);
  // The fastest a particle gets falling through the frame, from its start speed.
  double height = 0;  // of the frame along up
  for (int k = 0; k < 3; ++k) height += std::abs(d.up[k]) * (d.frame.hi[k] - d.frame.lo[k]);
  d.speed_hi = std::sqrt(v0 * v0 + 2 * g * height);
  if (!(d.speed_hi > 0)) d.speed_hi = 1;
  d.spin_hi = spin_high(d.speed_hi, r_lo);
  d.species_hi = std::max<std::uint32_t>(species, 1);
  d.clip_frame = true;
  constexpr double kPi = 3.14159265358979323846;
  const double weight = scene.material.density * 4.0 / 3.0 * kPi * std::pow(r_hi, 3) * (g > 0 ? g : 9.81);
  d.force_scale = std::isfinite(weight) && weight > 0 ? 10 * weight : 1;
  long long count = static_cast<long long>(scene.particles.size());
  for (const SpawnSpec& s : scene.spawns) count += s.count;
  d.layout.max_count = count;
  d.layout.max_frame = std::max(scene.frames, 0);
  d.layout.max_time = std::max(scene.duration, 0.0);
  d.layout.frame_interval = scene.frames > 0 && scene.duration > 0 ? scene.duration / scene.frames : 0;
  d.title = scene.name;
  return d;
}

PictureDefaults data_defaults(const std::vector<const ParticleTable*>& frames, const Mesh& mesh, std::string title) {
  PictureDefaults d;
  Box b = kEmpty;
  grow_by_mesh(b, mesh, d.content);
  double r_lo = kInf, r_hi = -kInf, v = 0;
  std::uint32_t species = 0;
  for (const ParticleTable* t : frames)
    for (const ParticleRow& p : *t) {
      grow(b, p.x, p.R);
      d.content.push_back({p.x, p.R});
      r_lo = std::min(r_lo, p.R);
      r_hi = std::max(r_hi, p.R);
      v = std::max(v, norm(p.v));
      species = std::max(species, p.species);
    }
  d.frame = thickened(is_empty(b) ? Box{{-1, -1, -1}, {1, 1, 1}} : b);
  std::tie(d.radius_lo, d.radius_hi) = band(r_lo, r_hi);
  d.speed_hi = v > 0 ? v : 1;
  d.spin_hi = spin_high(d.speed_hi, r_lo);
  d.species_hi = std::max<std::uint32_t>(species, 1);
  long long count = 0;
  for (const ParticleTable* t : frames) count = std::max(count, static_cast<long long>(t->size()));
  d.layout.max_count = count;
  d.title = std::move(title);
  return d;
}

namespace {

// The part of a that lies in b; empty boxes have lo > hi somewhere.
Box intersection(const Box& a, const Box& b) {
  Box out;
  for (int k = 0; k < 3; ++k) {
    out.lo[k] = std::max(a.lo[k], b.lo[k]);
    out.hi[k] = std::min(a.hi[k], b.hi[k]);
  }
  return out;
}

render::CameraSpec camera_spec(const CameraKeys& c, const PictureDefaults& d, const std::string& where) {
  render::CameraSpec s;
  s.frame = c.frame ? *c.frame : d.frame;
  if (c.frame && d.clip_frame && !is_empty(intersection(*c.frame, d.frame)))
    s.frame = thickened(intersection(*c.frame, d.frame));
  s.target = c.target ? *c.target : 0.5 * (s.frame.lo + s.frame.hi);
  const Vec3 up = c.up ? *c.up : d.up;
  s.up = (1.0 / norm(up)) * up;
  s.frame_cut = c.frame_cut ? *c.frame_cut : frame_cut(s.frame, s.up, d.content);
  s.automatic = !c.position;
  if (c.position) {
    s.position = *c.position;
    if (norm(cross(s.position - s.target, s.up)) == 0)
      throw InputError(where + ": camera.position: the line of sight to the target is parallel to camera.up (or zero)");
  }
  s.fov_deg = c.fov;
  s.orbit_deg_per_s = c.orbit;
  return s;
}

// The fixed range of colours by value (picture_settings.hpp).
std::pair<double, double> value_range(ParticleQuantity q, const Box& frame, const PictureDefaults& d) {
  switch (q) {
    case ParticleQuantity::X: return {frame.lo.x, frame.hi.x};
    case ParticleQuantity::Y: return {frame.lo.y, frame.hi.y};
    case ParticleQuantity::Z: return {frame.lo.z, frame.hi.z};
    case ParticleQuantity::Vx:
    case ParticleQuantity::Vy:
    case ParticleQuantity::Vz: return {-d.speed_hi, d.speed_hi};
    case ParticleQuantity::Speed: return {0, d.speed_hi};
    case ParticleQuantity::Wx:
    case ParticleQuantity::Wy:
    case ParticleQuantity::Wz: return {-d.spin_hi, d.spin_hi};
    case ParticleQuantity::Spin: return {0, d.spin_hi};
    case ParticleQuantity::Species: return {0, d.species_hi};
  }
  return {0, 1};
}

}  // namespace

ParticleQuantity value_quantity(const RenderKeys& keys, const std::string& where) {
  const std::optional<ParticleQuantity> q = particle_quantity_from_name(keys.value);
  if (!q) {
    std::string names;
    for (const std::string& n : particle_quantity_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError(where + ": render.value: unknown quantity '" + keys.value + "'; allowed: " + names);
  }
  return *q;
}

render::RenderSettings picture_settings(const PictureKeys& keys, const PictureDefaults& d, std::array<int, 2> size,
                                        const std::string& where) {
  const RenderKeys& k = keys.render;
  const ParticleQuantity quantity = value_quantity(k, where);
  render::RenderSettings s;
  s.camera = camera_spec(keys.camera, d, where);
  for (const EventSpec& e : keys.camera_events)
    s.cues.push_back({e.time, e.transition, camera_spec(e.camera, d, where)});

  const std::array<int, 2> wh = size[0] > 0 ? size : (k.size ? *k.size : std::array<int, 2>{1280, 720});
  s.width = wh[0];
  s.height = wh[1];
  s.color_by = k.color_by == "radius"     ? render::ColorBy::Radius
               : k.color_by == "speed"    ? render::ColorBy::Speed
               : k.color_by == "none"     ? render::ColorBy::Uniform
               : k.color_by == "force"    ? render::ColorBy::Force
               : k.color_by == "species"  ? render::ColorBy::Species
               : k.color_by == "value"    ? render::ColorBy::Value
               : k.color_by == "material" ? render::ColorBy::Material
                                          : render::ColorBy::Id;
  s.force_scale = k.force_scale ? *k.force_scale : d.force_scale;
  if (k.range) {
    s.range_lo = (*k.range)[0];
    s.range_hi = (*k.range)[1];
  } else if (s.color_by == render::ColorBy::Force) {
    s.range_lo = 0;
    s.range_hi = 2 * s.force_scale;
  } else if (s.color_by == render::ColorBy::Radius) {
    s.range_lo = d.radius_lo;
    s.range_hi = d.radius_hi;
  } else if (s.color_by == render::ColorBy::Speed) {
    s.range_lo = 0;
    s.range_hi = d.speed_hi;
  } else if (s.color_by == render::ColorBy::Value) {
    std::tie(s.range_lo, s.range_hi) = value_range(quantity, s.camera.frame, d);
  }
  s.pattern = k.pattern == "beachball" ? render::Pattern::BeachBall
              : k.pattern == "plain"   ? render::Pattern::Plain
                                       : render::Pattern::Checker;
  s.overlay = k.overlay;
  s.antialias = k.antialias;
  s.shadows = k.shadows;
  s.title = k.title ? *k.title : d.title;
  s.mesh_opacity = k.mesh_opacity;
  s.mesh_glass = k.mesh_glass;
  if (k.background) s.background = *k.background;
  s.force_network = k.force_network;
  s.value_name = k.value_name ? *k.value_name : particle_quantity_label(quantity);
  s.material_names = !k.material_names.empty() ? k.material_names : d.material_names;
  s.layout = d.layout;
  if (k.frame_interval) s.layout.frame_interval = *k.frame_interval;
  if (k.max_time) s.layout.max_time = *k.max_time;
  if (k.max_frame) s.layout.max_frame = static_cast<int>(*k.max_frame);
  if (k.max_count) s.layout.max_count = *k.max_count;
  return s;
}

void write_picture_keys(const std::string& path, const render::RenderSettings& s, const std::string& value) {
  write_file_atomically(path, [&](std::FILE* f) {
    put(f, "# How `tinydem render` draws the frames of this directory, written by `tinydem run`:\n");
    put(f, "# the scene's [camera] and [render] keys with every default filled in (docs/rendering.md).\n");
    put(f, "[camera]\n");
    if (!s.camera.automatic) put(f, "position = %s\n", vec(s.camera.position).c_str());
    put(f, "target = %s\n", vec(s.camera.target).c_str());
    put(f, "up = %s\n", vec(s.camera.up).c_str());
    put(f, "fov = %s\n", number(s.camera.fov_deg).c_str());
    put(f, "orbit = %s\n", number(s.camera.orbit_deg_per_s).c_str());
    put(f, "frame = [%s, %s]\n", vec(s.camera.frame.lo).c_str(), vec(s.camera.frame.hi).c_str());
    put(f, "frame_cut = %s\n", number(s.camera.frame_cut).c_str());
    put(f, "\n[render]\n");
    put(f, "size = [%d, %d]\n", s.width, s.height);
    put(f, "color_by = \"%s\"\n", render::color_by_name(s.color_by));
    if (s.range_lo < s.range_hi) put(f, "range = [%s, %s]\n", number(s.range_lo).c_str(), number(s.range_hi).c_str());
    put(f, "pattern = \"%s\"\n", render::pattern_name(s.pattern));
    put(f, "overlay = %s\n", s.overlay ? "true" : "false");
    put(f, "antialias = %s\n", s.antialias ? "true" : "false");
    put(f, "shadows = %s\n", s.shadows ? "true" : "false");
    put(f, "title = %s\n", toml_string(s.title).c_str());
    put(f, "mesh_opacity = %s\n", number(s.mesh_opacity).c_str());
    put(f, "mesh_glass = %s\n", s.mesh_glass ? "true" : "false");
    put(f, "background = %s\n", vec(s.background).c_str());
    put(f, "force_network = %s\n", s.force_network ? "true" : "false");
    put(f, "force_scale = %s\n", number(s.force_scale).c_str());
    put(f, "value = %s\n", toml_string(value).c_str());
    put(f, "value_name = %s\n", toml_string(s.value_name).c_str());
    if (!s.material_names.empty()) {
      std::string names;
      for (const std::string& n : s.material_names) names += (names.empty() ? "" : ", ") + toml_string(n);
      put(f, "material_names = [%s]\n", names.c_str());
    }
    put(f, "# the overlay's fixed layout: what it shows at most over the run\n");
    put(f, "frame_interval = %s\n", number(s.layout.frame_interval).c_str());
    put(f, "max_time = %s\n", number(s.layout.max_time).c_str());
    put(f, "max_frame = %d\n", s.layout.max_frame);
    put(f, "max_count = %lld\n", s.layout.max_count);
    for (const render::CameraCue& q : s.cues) {
      const render::CameraSpec& c = q.camera;
      put(f, "\n[[event]]\ntime = %s\naction = \"camera\"\ntransition = %s\n", number(q.time).c_str(),
          number(q.transition).c_str());
      put(f, "camera = { %starget = %s, up = %s, fov = %s, orbit = %s, frame = [%s, %s], frame_cut = %s }\n",
          c.automatic ? "" : ("position = " + vec(c.position) + ", ").c_str(), vec(c.target).c_str(),
          vec(c.up).c_str(), number(c.fov_deg).c_str(), number(c.orbit_deg_per_s).c_str(), vec(c.frame.lo).c_str(),
          vec(c.frame.hi).c_str(), number(c.frame_cut).c_str());
    }
  });
}

}  // namespace tinydem
