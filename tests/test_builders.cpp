// Geometry builders (scenes/builder_*.cpp) against closed forms: surfaces of
// revolution have the area and volume of the inscribed polygonal solid, the
// hourglass is closed and oriented outwards with a free neck, boxes face
// inwards, tracks and bends lie where their parameters put them; bad
// parameters are InputErrors naming the key.
#include <catch2/catch.hpp>

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "input_errors.hpp"
#include "scenes/scene_file/builder_args.hpp"
#include "scenes/builders/builders.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/scene_file/scene.hpp"

using namespace tinydem;
using Catch::Contains;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Runs a builder on the keys of a TOML text, like a [[mesh]] entry, and
// rejects keys it did not read.
std::vector<BuiltPart> run(const std::string& builder, const std::string& keys) {
  const toml::table table = toml::parse(keys, std::string("t.toml"));
  const TomlBuilderArgs args(table, "t.toml", "mesh[0]", {"builder", "group"});
  std::vector<BuiltPart> parts = build(builder, args);
  args.check_all_used(builder);
  return parts;
}

const BuiltPart& part(const std::vector<BuiltPart>& parts, const std::string& name) {
  for (const BuiltPart& p : parts)
    if (p.name == name) return p;
  FAIL("no part '" << name << "'");
  return parts.front();
}

std::string error_of(const std::string& builder, const std::string& keys) {
  try {
    run(builder, keys);
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("expected an InputError from " << builder << " with " << keys);
  return {};
}

using tinydem_test::check_message;

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string profile_text(const std::vector<std::array<double, 2>>& p) {
  std::string s = "profile = [";
  for (const auto& q : p) s += "[" + num(q[0]) + ", " + num(q[1]) + "], ";
  return s + "]\n";
}

// --- geometry of element lists, by coordinates ---

// Triangles of the faces: a rectangle is (v0, v1, v2) and (v0, v2, v3).
std::vector<std::array<Vec3, 3>> triangles(const std::vector<Element>& elements) {
  std::vector<std::array<Vec3, 3>> out;
  for (const Element& e : elements) {
    if (e.shape == Shape::Triangle) out.push_back({e.v[0], e.v[1], e.v[2]});
    if (e.shape == Shape::Rectangle) {
      out.push_back({e.v[0], e.v[1], e.v[2]});
      out.push_back({e.v[0], e.v[2], e.v[3]});
    }
  }
  return out;
}

double area(const std::vector<Element>& elements) {
  double a = 0;
  for (const auto& t : triangles(elements)) a += 0.5 * norm(cross(t[1] - t[0], t[2] - t[0]));
  return a;
}

// Divergence theorem: the volume a closed surface encloses, > 0 when its
// normals point outwards.
double signed_volume(const std::vector<Element>& elements) {
  double v = 0;
  for (const auto& t : triangles(elements)) v += dot(t[0], cross(t[1], t[2])) / 6;
  return v;
}

using Key = std::array<double, 3>;
Key key(const Vec3& v) { return {v.x, v.y, v.z}; }

// Directed edges of the faces (v_k -> v_k+1 around each), counted.
std::map<std::pair<Key, Key>, int> directed_edges(const std::vector<Element>& elements) {
  std::map<std::pair<Key, Key>, int> edges;
  for (const Element& e : elements) {
    const int n = vertex_count(e.shape);
    if (n < 3) continue;
    for (int k = 0; k < n; ++k) ++edges[{key(e.v[k]), key(e.v[(k + 1) % n])}];
  }
  return edges;
}

// Every edge is shared by exactly two faces that run it in opposite
// directions: closed and consistently oriented.
bool closed_and_oriented(const std::vector<Element>& elements) {
  const auto edges = directed_edges(elements);
  for (const auto& [e, count] : edges) {
    const auto back = edges.find({e.second, e.first});
    if (count != 1 || back == edges.end() || back->second != 1) return false;
  }
  return !edges.empty();
}

// No edge runs the same way in two faces (consistent orientation where faces meet).
bool no_edge_twice(const std::vector<Element>& elements) {
  for (const auto& [e, count] : directed_edges(elements))
    if (count != 1) return false;
  return true;
}

// Whether the segment pq passes through the inside of triangle abc
// (Moller-Trumbore; touching an edge or a vertex within eps does not count).
bool pierces(const Vec3& p, const Vec3& q, const std::array<Vec3, 3>& t) {
  const double eps = 1e-9;
  const Vec3 d = q - p, e1 = t[1] - t[0], e2 = t[2] - t[0];
  const Vec3 h = cross(d, e2);
  const double det = dot(e1, h);
  if (std::abs(det) < 1e-14 * norm(d) * norm(e1) * norm(e2)) return false;  // parallel (coplanar overlaps are not sought)
  const Vec3 s = p - t[0];
  const double u = dot(s, h) / det;
  const Vec3 qv = cross(s, e1);
  const double v = dot(d, qv) / det, w = dot(e2, qv) / det;
  return u > eps && v > eps && u + v < 1 - eps && w > eps && w < 1 - eps;
}

// Brute force: a pair of faces that share no vertex must not meet, and no
// face's edge may pass through a face that shares only a vertex with it.
bool self_intersects(const std::vector<Element>& elements) {
  const auto tris = triangles(elements);
  for (std::size_t i = 0; i < tris.size(); ++i)
    for (std::size_t j = 0; j < tris.size(); ++j) {
      if (i == j) continue;
      int shared = 0;
      for (const Vec3& a : tris[i])
        for (const Vec3& b : tris[j]) shared += a == b;
      if (shared >= 2) continue;  // neighbours across an edge (or the two halves of a rectangle)
      for (int k = 0; k < 3; ++k)
        if (pierces(tris[i][k], tris[i][(k + 1) % 3], tris[j])) return true;
    }
  return false;
}

double axis_distance(const Vec3& p, const Vec3& centre) { return std::hypot(p.x - centre.x, p.y - centre.y); }

// --- closed forms of the polygonal solid of revolution ---
// Revolving with n segments inscribes a regular n-gon in every circle, so
// each band is a planar isosceles trapezoid, and in each wedge the surface is
// the profile scaled radially by cos(pi/n)/cos(psi): the volume is
// n sin(2 pi/n) times the integral of r dr dz over the profile region (Green:
// sum of dz (r1^2 + r1 r2 + r2^2) / 6 over the profile's edges).
double polygon_area(const std::vector<std::array<double, 2>>& p, int n) {
  double a = 0;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const double dr = p[i + 1][0] - p[i][0], dz = p[i + 1][1] - p[i][1];
    a += n * (p[i][0] + p[i + 1][0]) * std::sin(kPi / n) * std::hypot(dz, dr * std::cos(kPi / n));
  }
  return a;
}

double polygon_volume(const std::vector<std::array<double, 2>>& p, int n) {
  double v = 0;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const double r1 = p[i][0], r2 = p[i + 1][0];
    v += (p[i + 1][1] - p[i][1]) * (r1 * r1 + r1 * r2 + r2 * r2) / 6;
  }
  return n * std::sin(2 * kPi / n) * v;
}

std::vector<std::array<double, 2>> sphere_profile(double R, int bands) {
  std::vector<std::array<double, 2>> p;
  for (int k = 0; k <= bands; ++k) {
    const double theta = kPi * k / bands;
    p.push_back({k == 0 || k == bands ? 0.0 : R * std::sin(theta), -R * std::cos(theta)});
  }
  return p;
}

}  // namespace

TEST_CASE("revolution: area and enclosed volume equal the inscribed polygonal solid's", "[builders]") {
  // Relative tolerance 1e-12: both sides are exact up to round-off.
  const double tol = 1e-12;
  struct Case {
    std::vector<std::array<double, 2>> profile;
    bool caps;
    std::vector<std::array<double, 2>> closed;  // the profile the surface has (with the caps)
  };
  const std::vector<Case> cases = {
      {{{0.05, 0}, {0.05, 0.1}}, true, {{0, 0}, {0.05, 0}, {0.05, 0.1}, {0, 0.1}}},          // cylinder
      {{{0, -0.02}, {0.03, 0}, {0.01, 0.05}, {0, 0.05}}, false, {}},                            // cone + cone + disc
      {{{0.1, 0}, {0.12, 0}, {0.12, 0.02}, {0.1, 0.02}, {0.1, 0}}, false, {}},                  // square torus
      {sphere_profile(0.02, 17), false, {}},
  };
  for (const Case& c : cases) {
    const auto& profile = c.closed.empty() ? c.profile : c.closed;
    for (int n : {3, 7, 48}) {
      const Vec3 centre{0.3, -0.2, 1.5};
      const auto parts = run("revolution", "centre = [0.3, -0.2, 1.5]\nsegments = " + std::to_string(n) + "\n" +
                                               profile_text(c.profile) + (c.caps ? "caps = true\n" : ""));
      REQUIRE(parts.size() == 1);
      const std::vector<Element>& s = parts[0].elements;
      CAPTURE(profile.size(), n);
      CHECK(closed_and_oriented(s));
      CHECK(area(s) == Approx(polygon_area(profile, n)).epsilon(tol));
      // Volume about the origin would add round-off of centre-sized terms; shift to the centre first.
      std::vector<Element> shifted = s;
      for (Element& e : shifted)
        for (Vec3& v : e.v) v -= centre;
      CHECK(signed_volume(shifted) == Approx(polygon_volume(profile, n)).epsilon(tol));
      CHECK(signed_volume(shifted) > 0);  // outward normals
    }
  }
}

TEST_CASE("revolution: a sphere's area and volume converge to 4 pi R^2 and 4/3 pi R^3", "[builders]") {
  // The inscribed polyhedron's errors fall as 1/n^2: each doubling of the
  // segments (and of the profile's bands) divides them by more than 3, and
  // at 192 segments both are below 1e-3 relative.
  const double R = 0.03, area_exact = 4 * kPi * R * R, volume_exact = 4.0 / 3 * kPi * R * R * R;
  double last_area_error = 1, last_volume_error = 1;
  for (int n : {12, 24, 48, 96, 192}) {
    const auto parts = run("revolution", "segments = " + std::to_string(n) + "\n" + profile_text(sphere_profile(R, n / 2)));
    const double area_error = std::abs(area(parts[0].elements) / area_exact - 1);
    const double volume_error = std::abs(signed_volume(parts[0].elements) / volume_exact - 1);
    CAPTURE(n, area_error, volume_error);
    CHECK(area_error < last_area_error / 3);
    CHECK(volume_error < last_volume_error / 3);
    last_area_error = area_error;
    last_volume_error = volume_error;
  }
  CHECK(last_area_error < 1e-3);
  CHECK(last_volume_error < 1e-3);
}

TEST_CASE("hourglass: one closed outward surface, a free neck and a gate across it", "[builders]") {
  const Vec3 c{0.1, -0.2, 0.3};
  const double bulb = 0.04, neck = 0.005, height = 0.2;
  for (int n : {8, 48}) {
    const auto parts = run("hourglass", "centre = [0.1, -0.2, 0.3]\nbulb_radius = 0.04\nneck_radius = 0.005\n"
                                        "height = 0.2\nsegments = " + std::to_string(n) + "\n");
    REQUIRE(parts.size() == 2);
    const BuiltPart& glass = part(parts, "");
    const BuiltPart& gate = part(parts, "gate");
    CHECK(glass.centre == c);
    CHECK(gate.centre == c);
    CAPTURE(n);
    CHECK(closed_and_oriented(glass.elements));
    const double volume = signed_volume(glass.elements);
    CHECK(volume > kPi * neck * neck * height);  // outward, and between the neck's and the bulb's cylinders
    CHECK(volume < kPi * bulb * bulb * height);

    double r_max = 0, z_lo = 1e9, z_hi = -1e9, closest = 1e9;
    for (const Element& e : glass.elements) {
      for (int k = 0; k < vertex_count(e.shape); ++k) {
        r_max = std::max(r_max, axis_distance(e.v[k], c));
        z_lo = std::min(z_lo, e.v[k].z);
        z_hi = std::max(z_hi, e.v[k].z);
      }
      closest = std::min(closest, norm(closest_point(e, c) - c));
    }
    CHECK(r_max == Approx(bulb).epsilon(1e-12));
    CHECK(z_lo == Approx(c.z - height / 2).epsilon(1e-12));
    CHECK(z_hi == Approx(c.z + height / 2).epsilon(1e-12));
    // A sphere of the neck radius less the inscribed polygon's sag,
    // neck (1 - cos(pi/n)), is free of the glass; the neck ring touches it.
    CHECK(closest >= neck * std::cos(kPi / n) * (1 - 1e-12));
    CHECK(closest <= neck * (1 + 1e-12));

    // The gate: a flat disc at the neck on the glass's own neck ring.
    CHECK(area(gate.elements) == Approx(0.5 * n * neck * neck * std::sin(2 * kPi / n)).epsilon(1e-12));
    const auto glass_edges = directed_edges(glass.elements);
    int rim = 0;
    for (const Element& e : gate.elements) {
      REQUIRE(e.shape == Shape::Triangle);
      for (int k = 0; k < 3; ++k) {
        CHECK(e.v[k].z == c.z);
        CHECK(axis_distance(e.v[k], c) <= neck * (1 + 1e-12));
        if (glass_edges.count({key(e.v[k]), key(e.v[(k + 1) % 3])}) + glass_edges.count({key(e.v[(k + 1) % 3]), key(e.v[k])}))
          ++rim;
      }
    }
    CHECK(rim == n);  // every rim edge of the gate is an edge of the glass
  }
}

TEST_CASE("funnel: a frustum from the orifice to the top radius, plug, stand and plate", "[builders]") {
  const int n = 24;
  const double r_o = 0.008, r_t = 0.05, h = 0.06, bin = 0.03, plate_z = -0.1, leg = 0.002;
  const auto parts = run("funnel", "centre = [0, 0, 0.02]\norifice_radius = 0.008\ntop_radius = 0.05\ncone_height = 0.06\n"
                                   "bin_height = 0.03\nsegments = 24\nplate_z = -0.1\nplate_size = [0.3, 0.2]\n"
                                   "legs = 3\nleg_radius = 0.002\nradius = 0.001\n");
  REQUIRE(parts.size() == 4);
  const BuiltPart& hopper = part(parts, "");
  CHECK(area(hopper.elements) == Approx(polygon_area({{r_o, 0}, {r_t, h}, {r_t, h + bin}}, n)).epsilon(1e-12));
  double z_lo = 1e9, z_hi = -1e9;
  for (const Element& e : hopper.elements) {
    CHECK(e.radius == 0.001);
    for (int k = 0; k < vertex_count(e.shape); ++k) {
      z_lo = std::min(z_lo, e.v[k].z);
      z_hi = std::max(z_hi, e.v[k].z);
      const double r = axis_distance(e.v[k], {0, 0, 0});
      CHECK((r == Approx(r_o).epsilon(1e-12) || r == Approx(r_t).epsilon(1e-12)));
      if (r == Approx(r_o).epsilon(1e-12)) CHECK(e.v[k].z == Approx(0.02).epsilon(1e-12));
    }
  }
  CHECK(z_lo == Approx(0.02).epsilon(1e-12));
  CHECK(z_hi == Approx(0.02 + h + bin).epsilon(1e-12));

  const BuiltPart& plug = part(parts, "plug");
  CHECK(area(plug.elements) == Approx(0.5 * n * r_o * r_o * std::sin(2 * kPi / n)).epsilon(1e-12));
  std::vector<Element> both = hopper.elements;
  both.insert(both.end(), plug.elements.begin(), plug.elements.end());
  CHECK(no_edge_twice(both));  // the plug continues the hopper's orientation

  const BuiltPart& stand = part(parts, "stand");
  REQUIRE(stand.elements.size() == 3);
  for (const Element& e : stand.elements) {
    CHECK(e.shape == Shape::Segment);
    CHECK(e.radius == leg);
    CHECK(e.v[0].x == Approx(e.v[1].x));
    CHECK(e.v[0].y == Approx(e.v[1].y));
    CHECK(axis_distance(e.v[0], {0, 0, 0}) == Approx(r_t + leg).epsilon(1e-12));
    CHECK(std::min(e.v[0].z, e.v[1].z) == Approx(plate_z + leg).epsilon(1e-12));  // feet on the plate
    CHECK(std::max(e.v[0].z, e.v[1].z) == Approx(0.02 + h + bin).epsilon(1e-12));
  }
  const BuiltPart& plate = part(parts, "plate");
  REQUIRE(plate.elements.size() == 1);
  CHECK(plate.elements[0].shape == Shape::Rectangle);
  CHECK(area(plate.elements) == Approx(0.3 * 0.2).epsilon(1e-12));
  CHECK(face_normal(plate.elements[0]).z == Approx(1));
  for (int k = 0; k < 4; ++k) CHECK(plate.elements[0].v[k].z == plate_z);

  // Without plate_z there is neither plate nor stand.
  CHECK(run("funnel", "").size() == 2);
}

TEST_CASE("silo: a cylinder on an annulus, and a gate in the orifice", "[builders]") {
  const int n = 32;
  const double R = 0.05, H = 0.2, r_o = 0.012;
  const auto parts = run("silo", "silo_radius = 0.05\nheight = 0.2\norifice_radius = 0.012\nsegments = 32\n");
  REQUIRE(parts.size() == 2);
  const BuiltPart& silo = part(parts, "");
  const BuiltPart& gate = part(parts, "gate");
  double bottom = 0, wall = 0;
  for (const Element& e : silo.elements) {
    if (e.shape == Shape::Rectangle) wall += area({e});
    else bottom += area({e});
    if (e.shape == Shape::Triangle) CHECK(face_normal(e).z == Approx(-1));
  }
  CHECK(bottom == Approx(0.5 * n * std::sin(2 * kPi / n) * (R * R - r_o * r_o)).epsilon(1e-12));
  CHECK(wall == Approx(n * 2 * R * std::sin(kPi / n) * H).epsilon(1e-12));
  CHECK(area(gate.elements) == Approx(0.5 * n * std::sin(2 * kPi / n) * r_o * r_o).epsilon(1e-12));
  std::vector<Element> both = silo.elements;
  both.insert(both.end(), gate.elements.begin(), gate.elements.end());
  CHECK(no_edge_twice(both));
}

TEST_CASE("box: rectangles facing inwards, closed when open_top = false", "[builders]") {
  const Vec3 lo{-0.1, 0.2, 0}, hi{0.3, 0.5, 0.25}, mid = 0.5 * (lo + hi);
  for (bool open : {true, false}) {
    const auto parts = run("box", "lo = [-0.1, 0.2, 0]\nhi = [0.3, 0.5, 0.25]\nopen_top = " + std::string(open ? "true" : "false") + "\n");
    REQUIRE(parts.size() == 1);
    const auto& walls = parts[0].elements;
    CHECK(walls.size() == (open ? 5u : 6u));
    for (const Element& e : walls) {
      REQUIRE(e.shape == Shape::Rectangle);
      CHECK(norm(e.v[0] + e.v[2] - e.v[1] - e.v[3]) < 1e-15);
      const Vec3 face_centre = 0.25 * (e.v[0] + e.v[1] + e.v[2] + e.v[3]);
      const Vec3 inward = mid - face_centre;
      CHECK(dot(face_normal(e), inward) == Approx(norm(inward)).epsilon(1e-12));  // normal along the inward axis
      CHECK(e.v[0].z >= lo.z);
      if (open) CHECK(!(e.v[0].z == hi.z && e.v[1].z == hi.z && e.v[2].z == hi.z));
    }
    const Vec3 size = hi - lo;
    CHECK(area(walls) == Approx(2 * (size.x * size.y + size.y * size.z + size.z * size.x) - (open ? size.x * size.y : 0)).epsilon(1e-12));
    if (!open) {
      CHECK(closed_and_oriented(walls));
      CHECK(signed_volume(walls) == Approx(-size.x * size.y * size.z).epsilon(1e-12));  // inward normals
    }
  }
}

TEST_CASE("plate and disc: size, area and the tilted normal", "[builders]") {
  const double tilt = 30 * kPi / 180;
  const auto plate = run("plate", "centre = [0.1, 0, 0.2]\nsize = [0.4, 0.1]\ntilt = 30\naxis = [1, 0, 0]\n");
  REQUIRE(plate[0].elements.size() == 1);
  const Element& p = plate[0].elements[0];
  CHECK(area({p}) == Approx(0.04).epsilon(1e-12));
  const Vec3 normal = face_normal(p);
  CHECK(normal.x == Approx(0).margin(1e-12));
  CHECK(normal.y == Approx(-std::sin(tilt)).epsilon(1e-12));  // z turned about +x by +30 degrees
  CHECK(normal.z == Approx(std::cos(tilt)).epsilon(1e-12));
  const Vec3 mid = 0.25 * (p.v[0] + p.v[1] + p.v[2] + p.v[3]);
  CHECK(norm(mid - Vec3{0.1, 0, 0.2}) < 1e-12);
  CHECK(norm(p.v[1] - p.v[0]) == Approx(0.4).epsilon(1e-12));

  const auto disc = run("disc", "centre = [0, 0, 1]\ndisc_radius = 0.2\nsegments = 20\ntilt = -90\naxis = [0, 1, 0]\n");
  CHECK(area(disc[0].elements) == Approx(0.5 * 20 * 0.04 * std::sin(2 * kPi / 20)).epsilon(1e-12));
  for (const Element& e : disc[0].elements) {
    CHECK(face_normal(e).x == Approx(-1).epsilon(1e-12));  // z turned about +y by -90 degrees
    for (int k = 0; k < 3; ++k) CHECK(e.v[k].x == Approx(0).margin(1e-12));
  }
}

TEST_CASE("track: the floor at the slope of start to end, rails at rail_height above its edges", "[builders]") {
  const Vec3 start{0, 0, 0.1}, end{0.3, 0, 0};
  const double width = 0.05, rail_r = 0.004, rail_h = 0.012;
  const double slope = std::atan2(0.1, 0.3);  // descending along +x
  const auto parts = run("track", "start = [0, 0, 0.1]\nend = [0.3, 0, 0]\nwidth = 0.05\nrail_radius = 0.004\n"
                                  "rail_height = 0.012\nend_stop = true\nradius = 0.0005\n");
  REQUIRE(parts.size() == 2);
  const auto& track = part(parts, "").elements;
  REQUIRE(track.size() == 3);
  const Element& floor = track[0];
  REQUIRE(floor.shape == Shape::Rectangle);
  CHECK(floor.radius == 0.0005);
  const Vec3 n = face_normal(floor);
  CHECK(n.x == Approx(std::sin(slope)).epsilon(1e-12));
  CHECK(n.y == Approx(0).margin(1e-12));
  CHECK(n.z == Approx(std::cos(slope)).epsilon(1e-12));
  CHECK(area({floor}) == Approx(width * norm(end - start)).epsilon(1e-12));
  CHECK(norm(0.5 * (floor.v[0] + floor.v[3]) - start) < 1e-15);  // centred on the line
  CHECK(norm(0.5 * (floor.v[1] + floor.v[2]) - end) < 1e-15);

  std::vector<double> sides;
  for (int i = 1; i <= 2; ++i) {
    const Element& rail = track[i];
    REQUIRE(rail.shape == Shape::Segment);
    CHECK(rail.radius == rail_r);
    CHECK(norm(cross(rail.v[1] - rail.v[0], end - start)) < 1e-15);  // parallel to the floor's line
    for (int k = 0; k < 2; ++k) {
      CHECK(dot(rail.v[k] - start, n) == Approx(rail_h).epsilon(1e-12));  // above the floor plane
      sides.push_back(rail.v[k].y);
    }
  }
  std::sort(sides.begin(), sides.end());
  CHECK(sides.front() == Approx(-width / 2).epsilon(1e-12));
  CHECK(sides.back() == Approx(width / 2).epsilon(1e-12));

  const auto& stop = part(parts, "stop").elements;
  REQUIRE(stop.size() == 1);
  const Vec3 back = (1.0 / norm(start - end)) * (start - end);
  CHECK(dot(face_normal(stop[0]), back) == Approx(1).epsilon(1e-12));  // facing the marbles
}

TEST_CASE("bend: the floor between the angles with the drop, rails as chains of segments", "[builders]") {
  const Vec3 c{1, 2, 3};
  const double rc = 0.1, width = 0.04, drop = 0.02, rail_h = 0.01;
  for (const auto& [from, to] : {std::pair<double, double>{0, 90}, {90, 0}}) {
    CAPTURE(from, to);
    const auto parts = run("bend", "centre = [1, 2, 3]\ncurve_radius = 0.1\nfrom_angle = " + num(from) +
                                       "\nto_angle = " + num(to) + "\ndrop = 0.02\nwidth = 0.04\nsegments = 9\n");
    REQUIRE(parts.size() == 1);
    std::vector<Element> floor, rails;
    for (const Element& e : parts[0].elements) (e.shape == Shape::Triangle ? floor : rails).push_back(e);
    CHECK(floor.size() == 18);
    CHECK(rails.size() == 18);
    CHECK(no_edge_twice(floor));
    for (const Element& e : floor) {
      CHECK(face_normal(e).z > 0.9);
      for (int k = 0; k < 3; ++k) {
        const Vec3 d = e.v[k] - c;
        const double r = std::hypot(d.x, d.y), angle = std::atan2(d.y, d.x) * 180 / kPi;
        CHECK((r == Approx(rc - width / 2).epsilon(1e-12) || r == Approx(rc + width / 2).epsilon(1e-12)));
        CHECK(angle >= -1e-9);
        CHECK(angle <= 90 + 1e-9);
        // The height falls linearly from c.z at from_angle to c.z - drop at to_angle.
        CHECK(e.v[k].z == Approx(c.z - drop * (angle - from) / (to - from)).epsilon(1e-12));
      }
    }
    // Each rail is a chain: every segment starts where the previous one ended.
    int joints = 0;
    for (const Element& a : rails)
      for (const Element& b : rails) joints += a.v[1] == b.v[0];
    CHECK(joints == 16);
    // The first rail points: at from_angle, rail_height along the floor normal
    // of the helix, n ~ (r_c sweep) z + drop e_phi (turned to the sweep's sense).
    const double sweep = (to - from) * kPi / 180, phi = from * kPi / 180;
    const Vec3 e_r{std::cos(phi), std::sin(phi), 0}, e_phi{-std::sin(phi), std::cos(phi), 0};
    const Vec3 n_dir = (std::abs(rc * sweep) * Vec3{0, 0, 1} + (sweep > 0 ? drop : -drop) * e_phi);
    const Vec3 n = (1.0 / norm(n_dir)) * n_dir;
    for (double r : {rc - width / 2, rc + width / 2}) {
      const Vec3 expected = c + r * e_r + rail_h * n;
      double best = 1;
      for (const Element& e : rails) best = std::min(best, norm(e.v[0] - expected));
      CHECK(best < 1e-12);
    }
  }
}

TEST_CASE("builders: no face passes through another", "[builders]") {
  // Small meshes, so that the brute force over all pairs stays quick.
  auto with = [](std::vector<BuiltPart> parts) {
    std::vector<Element> all;
    for (const BuiltPart& p : parts) all.insert(all.end(), p.elements.begin(), p.elements.end());
    return all;
  };
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"hourglass", "segments = 10\nrings = 6\n"},
      {"hourglass", "segments = 5\nrings = 3\ndome = 0.9\nneck_radius = 0.039\n"},
      {"funnel", "segments = 9\nbin_height = 0.05\n"},
      {"silo", "segments = 7\n"},
      {"revolution", "segments = 6\ncaps = true\nprofile = [[0.02, 0], [0.05, 0.03], [0.01, 0.06], [0.04, 0.09]]\n"},
      {"revolution", "segments = 8\nprofile = [[0.1, 0], [0.12, 0], [0.12, 0.02], [0.1, 0.02], [0.1, 0]]\n"},
      {"box", "lo = [0, 0, 0]\nhi = [1, 2, 3]\nopen_top = false\n"},
      {"track", "start = [0, 0, 0.1]\nend = [0.3, 0.1, 0]\nend_stop = true\n"},
      {"bend", "from_angle = 0\nto_angle = 360\ndrop = 0.001\nsegments = 24\n"},
      {"bend", "from_angle = 30\nto_angle = -200\ndrop = -0.05\nsegments = 12\n"},
  };
  for (const auto& [builder, keys] : cases) {
    CAPTURE(builder, keys);
    CHECK_FALSE(self_intersects(with(run(builder, keys))));
  }
  // The check finds a crossing: a plate through the middle of a closed box.
  std::vector<Element> crossed = with(run("box", "lo = [0, 0, 0]\nhi = [1, 1, 1]\nopen_top = false\n"));
  const auto plate = run("plate", "centre = [0.5, 0.5, 0.5]\nsize = [2, 0.5]\n");
  crossed.push_back(plate[0].elements[0]);
  CHECK(self_intersects(crossed));
}

namespace {

// BuilderArgs without TOML: numbers and vectors from maps; anything else
// takes the fallback. Errors are InputErrors "<key>: <what>".
struct MapArgs final : BuilderArgs {
  std::map<std::string, double> numbers;
  std::map<std::string, Vec3> vectors;

  double number(const std::string& k, std::optional<double> fallback, const ParamRange& range) const override {
    const auto it = numbers.find(k);
    if (it == numbers.end()) return fallback ? *fallback : (fail(k, "missing"), 0.0);
    if (!range.contains(it->second)) fail(k, "must be " + range.text());
    return it->second;
  }
  int integer(const std::string& k, std::optional<int> fallback, int, int) const override {
    const auto it = numbers.find(k);
    return it != numbers.end() ? static_cast<int>(it->second) : fallback ? *fallback : (fail(k, "missing"), 0);
  }
  bool boolean(const std::string& k, std::optional<bool> fallback) const override {
    return fallback ? *fallback : (fail(k, "missing"), false);
  }
  Vec3 vec3(const std::string& k, std::optional<Vec3> fallback) const override {
    const auto it = vectors.find(k);
    return it != vectors.end() ? it->second : fallback ? *fallback : (fail(k, "missing"), Vec3{});
  }
  std::array<double, 2> pair(const std::string& k, std::optional<std::array<double, 2>> fallback) const override {
    return fallback ? *fallback : (fail(k, "missing"), std::array<double, 2>{});
  }
  std::vector<std::array<double, 2>> pairs(const std::string& k) const override { fail(k, "missing"); }
  bool has(const std::string& k) const override { return numbers.count(k) + vectors.count(k) > 0; }
  [[noreturn]] void fail(const std::string& k, const std::string& what) const override { throw InputError(k + ": " + what); }
};

}  // namespace

TEST_CASE("builders take their parameters through any BuilderArgs", "[builders]") {
  MapArgs args;
  args.vectors = {{"start", {0, 0, 0.2}}, {"end", {0, 0.4, 0}}};
  args.numbers = {{"width", 0.03}, {"rail_radius", 0.002}, {"radius", 0.001}};
  const auto parts = build("track", args);
  REQUIRE(parts.size() == 1);
  REQUIRE(parts[0].elements.size() == 3);
  CHECK(parts[0].elements[0].radius == 0.001);
  CHECK(parts[0].elements[1].radius == 0.002);
  CHECK(area({parts[0].elements[0]}) == Approx(0.03 * std::hypot(0.4, 0.2)).epsilon(1e-12));
  args.numbers["rail_radius"] = -1;
  check_message(tinydem_test::input_error([&] { build("track", args); }), {"rail_radius", "> 0"});
  check_message(tinydem_test::input_error([&] { build("spiral", args); }), {"builder", "unknown builder 'spiral'", "bend"});
  CHECK(builder_names() ==
        std::vector<std::string>{"revolution", "hourglass", "funnel", "silo", "box", "plate", "disc", "track", "bend", "rough_base", "drum"});
}

TEST_CASE("builders: bad parameters are input errors naming the key", "[builders]") {
  check_message(error_of("hourglass", "bulb_radius = 0.03\nneck_radius = 0.03\n"),
                {"t.toml:2:", "mesh[0].neck_radius", "< bulb_radius"});
  check_message(error_of("hourglass", "neck_radius = -0.01\n"), {"t.toml:1:", "mesh[0].neck_radius", "> 0"});
  check_message(error_of("hourglass", "radius = -0.001\n"), {"mesh[0].radius", ">= 0"});
  check_message(error_of("hourglass", "radius = 0.01\nneck_radius = 0.01\n"), {"mesh[0].radius", "< neck_radius"});
  check_message(error_of("funnel", "radius = 0.02\norifice_radius = 0.01\n"), {"mesh[0].radius", "< orifice_radius"});
  check_message(error_of("silo", "radius = 0.02\norifice_radius = 0.01\n"), {"mesh[0].radius", "< orifice_radius"});
  check_message(error_of("hourglass", "neck_radus = 0.01\n"),
                {"t.toml:1:", "mesh[0].neck_radus", "unknown key for builder 'hourglass'", "neck_radius"});
  check_message(error_of("hourglass", "segments = 2\n"), {"mesh[0].segments", "[3, 4096]"});
  check_message(error_of("hourglass", "segments = 4096\nrings = 1024\n"), {"mesh[0].segments", "elements"});
  check_message(error_of("hourglass", "height = \"tall\"\n"), {"mesh[0].height", "expected a number"});
  check_message(error_of("hourglass", "centre = [0, 0]\n"), {"mesh[0].centre", "3 numbers"});
  check_message(error_of("hourglas", "builder = \"hourglas\"\n"),
                {"t.toml:1:", "mesh[0].builder", "unknown builder 'hourglas'", "hourglass", "funnel", "track"});
  check_message(error_of("funnel", "orifice_radius = 0.05\ntop_radius = 0.04\n"), {"mesh[0].orifice_radius", "< top_radius"});
  check_message(error_of("funnel", "legs = 3\n"), {"mesh[0].legs", "plate_z"});
  check_message(error_of("funnel", "plate_z = 0.1\n"), {"mesh[0].plate_z", "<"});
  check_message(error_of("funnel", "plate_size = [1, 1]\n"), {"mesh[0].plate_size", "unknown key"});
  check_message(error_of("silo", "orifice_radius = 0.1\n"), {"mesh[0].orifice_radius", "< silo_radius"});
  check_message(error_of("box", "lo = [0, 0, 0]\nhi = [1, 0, 1]\n"), {"mesh[0].hi", "lo < hi"});
  check_message(error_of("box", "lo = [0, 0, 0]\n"), {"mesh[0]", "missing key 'hi'"});
  check_message(error_of("plate", "size = [0.1, 0]\n"), {"mesh[0].size", "a, b > 0"});
  check_message(error_of("plate", "axis = [0, 0, 0]\n"), {"mesh[0].axis", "nonzero"});
  check_message(error_of("track", "start = [0, 0, 0]\nend = [0, 0, 0]\n"), {"mesh[0].end", "differ"});
  check_message(error_of("track", "start = [0, 0, 0]\nend = [0, 0, -1]\n"), {"mesh[0].end", "vertical"});
  check_message(error_of("track", "start = [0, 0, 0]\nend = [1, 0, 0]\nrail_radius = 0\n"), {"mesh[0].rail_radius", "> 0"});
  check_message(error_of("track", "start = [0, 0, 0]\nend = [1, 0, 0]\nstop_height = 0.1\n"), {"mesh[0].stop_height", "unknown key"});
  check_message(error_of("bend", "curve_radius = 0.01\nwidth = 0.04\n"), {"mesh[0].width", "< 2 curve_radius"});
  check_message(error_of("bend", "from_angle = 10\nto_angle = 10\n"), {"mesh[0].to_angle", "|to_angle - from_angle|"});
  check_message(error_of("revolution", "segments = 8\n"), {"mesh[0]", "missing key 'profile'"});
  check_message(error_of("revolution", "profile = [[0, 0], [1, 1], [0, 2], [1, 3]]\n"), {"mesh[0].profile", "point 2", "pole"});
  check_message(error_of("revolution", "profile = [[1, 0], [2, 1], [2, 0], [1, 1]]\n"), {"mesh[0].profile", "crosses itself"});
  check_message(error_of("revolution", "profile = [[1, 0], [1, 1], [1, 0.5]]\n"), {"mesh[0].profile", "folds back"});
  check_message(error_of("revolution", "profile = [[1, 0], [-1, 1]]\n"), {"mesh[0].profile", "r must be >= 0"});
  check_message(error_of("revolution", "profile = [[1, 0], [1, 0]]\n"), {"mesh[0].profile", "repeats"});
  check_message(error_of("revolution", "profile = [[1, 0], [1, 1]]\ncaps = 1\n"), {"mesh[0].caps", "true or false"});
  check_message(error_of("revolution", "profile = [[1, 0], 3]\n"), {"mesh[0].profile[1]", "2 numbers"});
}

TEST_CASE("a scene file builds groups '<group>' and '<group>.<part>' from a builder entry", "[builders][scene]") {
  tinydem_test::TempDir tmp;
  const std::string base =
      "[run]\nduration = 0.01\nframes = 2\ndomain = [[-1, -1, -1], [1, 1, 1]]\n"
      "[material]\ndensity = 2500\nyoung = 1e7\npoisson = 0.3\nrestitution = 0.5\n";
  const std::string hourglass =
      "[[mesh]]\n"                 // 10
      "builder = \"hourglass\"\n"  // 11
      "group = \"glass\"\n"        // 12
      "centre = [0, 0, 0.1]\n"     // 13
      "neck_radius = 0.005\n"      // 14
      "segments = 16\n";           // 15
  const Scene s = read_scene(tmp.write("glass.toml", base + hourglass + "[[mesh]]\nbuilder = \"funnel\"\n"));
  CHECK(s.group_names == std::vector<std::string>{"glass", "glass.gate", "mesh2", "mesh2.plug"});
  REQUIRE(s.mesh.groups.size() == 4);
  CHECK(s.mesh.groups[1].centre == Vec3{0, 0, 0.1});
  std::vector<int> count(4, 0);
  for (const Element& e : s.mesh.elements) ++count.at(static_cast<std::size_t>(e.group));
  CHECK(count[1] == 16);  // the gate: one triangle per segment
  CHECK(count[0] > 16);
  CHECK(count[3] == 48);

  auto error = [&](const std::string& text) {
    try {
      read_scene(tmp.write("bad.toml", text));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    FAIL("expected an InputError");
    return std::string();
  };
  check_message(error(base + hourglass + "neck_radius_ = 1\n"), {"bad.toml:16:", "mesh[0].neck_radius_", "unknown key"});
  check_message(error(base + hourglass + "bulb_radius = 0.004\n"), {"bad.toml:14:", "mesh[0].neck_radius", "< bulb_radius"});
  check_message(error(base + hourglass + "shape = \"point\"\n"), {"bad.toml:16:", "mesh[0]", "not both"});
  check_message(error(base + hourglass + "[[mesh]]\nbuilder = \"plate\"\ngroup = \"glass.gate\"\n"),
                {"bad.toml:18:", "mesh[1].group", "duplicate group name 'glass.gate'"});
  check_message(error(base + "[[mesh]]\nbuilder = \"disc\"\ncentre = [1.7e308, 0, 0]\ndisc_radius = 1e308\n"),
                {"bad.toml:11:", "mesh[0].builder", "range of double"});
  check_message(error(base + "[[mesh]]\nbuilder = 3\n"), {"bad.toml:11:", "mesh[0].builder", "expected a string"});
}
