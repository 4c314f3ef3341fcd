// The mesh checks (scenes/mesh/check.cpp) on small meshes whose answer is
// known by construction: a cube is closed and encloses side^3, a face made of
// collinear points is degenerate, two triangles that pierce each other cross,
// a face whose vertex order is reversed is flipped. And `tinydem check-mesh`
// end to end: exit codes 0, 1 and 2 and what it prints.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "scenes/mesh/check.hpp"

using namespace tinydem;
using Catch::Contains;
using tinydem_test::check_one_line_error;
using tinydem_test::run_tinydem;
using tinydem_test::TempDir;

namespace {

Element tri(const Vec3& a, const Vec3& b, const Vec3& c, int group = 0, double radius = 0) {
  Element e;
  e.shape = Shape::Triangle;
  e.v = {a, b, c, Vec3{}};
  e.group = group;
  e.radius = radius;
  return e;
}

// The parallelogram v0, v1, v1 + v3 - v0, v3.
Element rect(const Vec3& v0, const Vec3& v1, const Vec3& v3, int group = 0, double radius = 0) {
  Element e;
  e.shape = Shape::Rectangle;
  e.v = {v0, v1, v1 + v3 - v0, v3};
  e.group = group;
  e.radius = radius;
  return e;
}

Element segment(const Vec3& a, const Vec3& b) {
  Element e;
  e.shape = Shape::Segment;
  e.v = {a, b, Vec3{}, Vec3{}};
  return e;
}

Element reversed(Element e) {
  if (e.shape == Shape::Triangle) std::swap(e.v[1], e.v[2]);
  else std::swap(e.v[1], e.v[3]);  // v0 v3 v2 v1: still a parallelogram
  return e;
}

// A cube of side s with its corner at o, normals outward: 6 rectangles
// (corners numbered as in an OFF file: bottom 0-3, top 4-7, counterclockwise).
std::vector<Element> cube_rectangles(double s, const Vec3& o, double radius = 0) {
  const Vec3 p[8] = {o + Vec3{0, 0, 0}, o + Vec3{s, 0, 0}, o + Vec3{s, s, 0}, o + Vec3{0, s, 0},
                     o + Vec3{0, 0, s}, o + Vec3{s, 0, s}, o + Vec3{s, s, s}, o + Vec3{0, s, s}};
  const int faces[6][3] = {{0, 3, 1}, {4, 5, 7}, {0, 1, 4}, {1, 2, 5}, {2, 3, 6}, {3, 0, 7}};  // v0, v1, v3
  std::vector<Element> e;
  for (const auto& f : faces) e.push_back(rect(p[f[0]], p[f[1]], p[f[2]], 0, radius));
  return e;
}

// The same cube as 12 triangles, each rectangle v0 v1 v2 v3 as (v0 v1 v2), (v0 v2 v3).
std::vector<Element> cube_triangles(double s, const Vec3& o) {
  std::vector<Element> e;
  for (const Element& r : cube_rectangles(s, o)) {
    e.push_back(tri(r.v[0], r.v[1], r.v[2]));
    e.push_back(tri(r.v[0], r.v[2], r.v[3]));
  }
  return e;
}

std::vector<MeshProblem> of_kind(const std::vector<MeshProblem>& list, const std::string& kind) {
  std::vector<MeshProblem> out;
  for (const MeshProblem& p : list)
    if (p.kind == kind) out.push_back(p);
  return out;
}

std::string text(const MeshReport& r) { return format_report(r, "test"); }

const Vec3 kCorner{0.2, -0.1, 0.5};  // away from the origin, so that the volume is not a sum of zeros

}  // namespace

TEST_CASE("a clean closed cube passes and encloses side^3", "[mesh_check]") {
  const double s = 0.3;
  for (const bool triangles : {true, false}) {
    const std::vector<Element> cube = triangles ? cube_triangles(s, kCorner) : cube_rectangles(s, kCorner);
    const MeshReport r = check_mesh(cube, 1, {});
    INFO(text(r));
    CHECK(r.errors.empty());
    CHECK(r.warnings.empty());
    CHECK(r.triangles == (triangles ? 12u : 0u));
    CHECK(r.rectangles == (triangles ? 0u : 6u));
    REQUIRE(r.group.size() == 1);
    CHECK(r.group[0].closed);
    CHECK(r.group[0].consistent);
    CHECK(r.group[0].components == 1);
    CHECK(r.group[0].boundary_edges == 0);
    CHECK(r.group[0].volume == Approx(s * s * s).epsilon(1e-12));
    CHECK(r.bounds.lo.x == Approx(kCorner.x).epsilon(1e-15));
    CHECK(r.bounds.hi.z == Approx(kCorner.z + s).epsilon(1e-15));
    CHECK_THAT(text(r), Contains("closed") && Contains("normals pointing outward") && Contains("ok: no errors"));

    // Every face turned: still consistent, the normals point inward.
    std::vector<Element> inward;
    for (const Element& e : cube) inward.push_back(reversed(e));
    const MeshReport in = check_mesh(inward, 1, {});
    CHECK(in.errors.empty());
    CHECK(in.group[0].closed);
    CHECK(in.group[0].volume == Approx(-s * s * s).epsilon(1e-12));
  }
}

TEST_CASE("degenerate and invalid elements are errors naming their index", "[mesh_check]") {
  std::vector<Element> m = cube_triangles(1, kCorner);
  const std::size_t collinear = m.size();
  m.push_back(tri({0, 0, 0}, {1, 1, 1}, {2, 2, 2}));
  const std::size_t nearly = m.size();
  m.push_back(tri({0, 0, 0}, {1, 0, 0}, {2, 1e-9, 0}));  // height 5e-10 of the longest side 2
  const std::size_t coincident = m.size();
  m.push_back(tri({0, 0, 0}, {0, 0, 0}, {0, 1, 0}));
  const std::size_t zero_segment = m.size();
  m.push_back(segment({3, 3, 3}, {3, 3, 3}));
  const std::size_t skew = m.size();
  m.push_back(rect({0, 0, 0}, {1, 0, 0}, {0, 1, 0}));
  m.back().v[2] = {1, 2, 0};  // not v1 + v3 - v0
  const std::size_t flat_rect = m.size();
  m.push_back(rect({5, 0, 0}, {6, 0, 0}, {7, 0, 0}));
  const std::size_t nan = m.size();
  m.push_back(tri({0, 0, 0}, {1, 0, 0}, {0, std::numeric_limits<double>::quiet_NaN(), 0}));
  const std::size_t negative = m.size();
  m.push_back(segment({4, 4, 4}, {5, 4, 4}));
  m.back().radius = -1;
  const std::size_t outside = m.size();
  m.push_back(segment({4, 4, 4}, {5, 4, 4}));
  m.back().group = 2;
  // Short, or a sliver, but not degenerate: height 1e-3 of the longest side 1 (in a group of its own).
  m.push_back(segment({6, 6, 6}, {6, 6, 6.001}));
  m.push_back(tri({10, 0, 0}, {11, 0, 0}, {10.5, 1e-3, 0}, 1));

  const MeshReport r = check_mesh(m, 2, {});
  INFO(text(r));
  std::vector<std::size_t> degenerate;
  for (const MeshProblem& p : of_kind(r.errors, "degenerate")) degenerate.push_back(p.element);
  CHECK(degenerate == std::vector<std::size_t>{collinear, nearly, coincident, zero_segment, skew, flat_rect});
  REQUIRE(of_kind(r.errors, "non_finite").size() == 1);
  CHECK(of_kind(r.errors, "non_finite")[0].element == nan);
  REQUIRE(of_kind(r.errors, "radius").size() == 1);
  CHECK(of_kind(r.errors, "radius")[0].element == negative);
  REQUIRE(of_kind(r.errors, "group").size() == 1);
  CHECK(of_kind(r.errors, "group")[0].element == outside);
  CHECK(r.errors.size() == 9);
  CHECK(r.group[0].closed);  // degenerate faces take no part in the surface
  CHECK(r.group[1].faces == 1);
  CHECK_THAT(text(r), Contains("face " + std::to_string(collinear) + ": degenerate: zero area"));
}

TEST_CASE("two triangles crossing in one group are a self-intersection naming both", "[mesh_check]") {
  const Element flat = tri({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  const Element pierce = tri({0.2, 0.2, -0.5}, {0.2, 0.2, 0.5}, {1, 1, 0});  // its edge x = y = 0.2 goes through flat
  std::vector<Element> m = {segment({5, 5, 5}, {6, 5, 5}), tri({5, 0, 0}, {6, 0, 0}, {5, 1, 0}), flat,
                            tri({0, 0, 3}, {1, 0, 3}, {0, 1, 3}), pierce};
  const MeshReport r = check_mesh(m, 1, {});
  INFO(text(r));
  const std::vector<MeshProblem> x = of_kind(r.errors, "self_intersection");
  REQUIRE(x.size() == 1);
  CHECK(x[0].element == 2);
  CHECK(x[0].other == 4);
  CHECK_THAT(text(r), Contains("faces 2 and 4: self_intersection"));

  SECTION("the same two in different groups pass") {
    m[4].group = 1;
    const MeshReport two = check_mesh(m, 2, {});
    INFO(text(two));
    CHECK(two.errors.empty());
  }
}

TEST_CASE("faces that share an edge or a vertex are not intersections unless they overlap", "[mesh_check]") {
  const Vec3 o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0};
  const Element base = tri(o, x, y);
  auto crossings = [](const std::vector<Element>& m) {
    const MeshReport r = check_mesh(m, 1, {});
    INFO(text(r));
    return of_kind(r.errors, "self_intersection").size();
  };
  CHECK(crossings({base, tri(o, y, {-1, 0, 1})}) == 0);            // a roof: shared edge, not coplanar
  CHECK(crossings({base, tri(o, {0, -1, 0}, x)}) == 0);            // coplanar, on the other side of the edge
  CHECK(crossings({base, tri(o, {-1, 0, 0}, {0, -1, 0})}) == 0);  // a shared vertex only
  CHECK(crossings({base, tri(o, {0.5, 0.2, 0}, y)}) == 1);        // folded back onto it: overlap
  CHECK(crossings({base, tri(o, {0.3, 0.3, 1}, {0.3, 0.3, -1})}) == 1);  // shared vertex, its far edge pierces
  CHECK(crossings({base, tri(o, y, x)}) == 1);                    // the same face twice
  // The two halves of a rectangle share its diagonal; neighbouring rectangles an edge.
  CHECK(crossings(cube_rectangles(1, kCorner)) == 0);
  CHECK(crossings({rect(o, x, y), rect(x, {2, 0, 0}, {1, 1, 0})}) == 0);
  CHECK(crossings({rect(o, x, y), rect({0.5, 0, 0}, {1.5, 0, 0}, {0.5, 1, 0})}) == 1);
}

TEST_CASE("a closed surface with one flipped face fails orientation naming that face", "[mesh_check]") {
  for (const bool triangles : {true, false}) {
    std::vector<Element> m = triangles ? cube_triangles(1, kCorner) : cube_rectangles(1, kCorner);
    const std::size_t k = triangles ? 7 : 1;
    m[k] = reversed(m[k]);
    const MeshReport r = check_mesh(m, 1, {});
    INFO(text(r));
    REQUIRE(r.errors.size() == 1);
    CHECK(r.errors[0].kind == "orientation");
    CHECK(r.errors[0].element == k);
    CHECK(r.group[0].closed);
    CHECK_FALSE(r.group[0].consistent);
    CHECK_THAT(text(r), Contains("face " + std::to_string(k) + ": orientation: flipped"));
  }
}

TEST_CASE("orientation on open surfaces is a warning, and a Moebius band is not orientable", "[mesh_check]") {
  const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{1, 1, 0}, d{0, 1, 0};
  const MeshReport square = check_mesh({tri(a, b, c), tri(a, d, c)}, 1, {});  // the second one reversed
  INFO(text(square));
  CHECK(square.errors.empty());
  REQUIRE(of_kind(square.warnings, "orientation").size() == 1);
  CHECK(of_kind(square.warnings, "orientation")[0].element == 1);
  CHECK_FALSE(square.group[0].closed);
  CHECK(square.group[0].boundary_edges == 4);

  // A band of n quads (as triangles) around the z axis whose cross-section
  // turns by half a turn: the last quad joins the first upside down.
  const int n = 16;
  std::vector<Vec3> top, bottom;
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n, h = 0.2;
    const Vec3 centre{std::cos(t), std::sin(t), 0};
    const Vec3 w = h * (std::cos(t / 2) * centre + std::sin(t / 2) * Vec3{0, 0, 1});
    top.push_back(centre + w);
    bottom.push_back(centre - w);
  }
  std::vector<Element> band;
  for (int i = 0; i < n; ++i) {
    const bool last = i + 1 == n;
    const Vec3 t1 = last ? bottom[0] : top[i + 1], b1 = last ? top[0] : bottom[i + 1];
    band.push_back(tri(top[i], bottom[i], b1));
    band.push_back(tri(top[i], b1, t1));
  }
  const MeshReport moebius = check_mesh(band, 1, {});
  INFO(text(moebius));
  CHECK(moebius.errors.empty());
  CHECK(moebius.group[0].components == 1);
  CHECK(moebius.group[0].boundary_edges == 2 * static_cast<std::size_t>(n));  // one boundary, twice around
  REQUIRE(of_kind(moebius.warnings, "orientation").size() == 1);
  CHECK_THAT(of_kind(moebius.warnings, "orientation")[0].what, Contains("cannot be oriented"));
}

TEST_CASE("an edge of three faces is non-manifold and leaves the group open", "[mesh_check]") {
  const Vec3 a{0, 0, 0}, b{0, 0, 1};
  const MeshReport r = check_mesh({tri(a, b, {1, 0, 0}), tri(b, a, {0, 1, 0}), tri(a, b, {-1, -1, 0})}, 1, {});
  INFO(text(r));
  CHECK(of_kind(r.warnings, "non_manifold").size() == 1);
  CHECK(r.group[0].non_manifold_edges == 1);
  CHECK_FALSE(r.group[0].closed);
}

TEST_CASE("thin faces warn when the step travel exceeds thickness plus particle diameter", "[mesh_check]") {
  const double R = 0.001, r_min = 0.002;
  const double band = 2 * R + 2 * r_min;  // a particle centre within R + r of the core touches it
  const std::vector<Element> cube = cube_rectangles(1, kCorner, R);
  const MeshReport large = check_mesh(cube, 1, {r_min, 1.2 * band});
  INFO(text(large));
  CHECK(large.errors.empty());
  const std::vector<MeshProblem> thin = of_kind(large.warnings, "thin");
  REQUIRE(thin.size() == 6);
  for (std::size_t k = 0; k < 6; ++k) CHECK(thin[k].element == k);
  CHECK_THAT(text(large), Contains("faces 0-5: thin: tunnelling hazard"));

  CHECK(of_kind(check_mesh(cube, 1, {r_min, 0.8 * band}).warnings, "thin").empty());
  CHECK(of_kind(check_mesh(cube, 1, {r_min, 0}).warnings, "thin").empty());  // travel 0: no check
  // Only the particles' size makes the wall thick enough: point-like particles tunnel.
  CHECK(of_kind(check_mesh(cube, 1, {0, 0.8 * band}).warnings, "thin").size() == 6);
}

// --- tinydem check-mesh ---

namespace {

const char* const kCubeOff =
    "OFF\n8 6 0\n"
    "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
    "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";

}  // namespace

TEST_CASE("tinydem check-mesh: exit 0 for a good mesh, 1 naming the face for a broken one", "[mesh_check]") {
  TempDir tmp;
  const tinydem_test::Run good = run_tinydem({"check-mesh", tmp.write("cube.off", kCubeOff)}, tmp.dir);
  INFO(good.out << good.err);
  CHECK(good.code == 0);
  CHECK(good.err.empty());
  CHECK_THAT(good.out, Contains("6 rectangles") && Contains("0 triangles") && Contains("closed") &&
                           Contains("bounds: [0, 0, 0] to [1, 1, 1] m") && Contains("ok: no errors"));

  // Face 6: three collinear vertices (0 0 0), (1 0 0), (2 0 0).
  std::string broken = kCubeOff;
  broken.replace(broken.find("8 6 0"), 5, "9 7 0");
  broken.replace(broken.find("4 0 3 2 1"), 0, "2 0 0\n");
  broken += "3 0 1 8\n";
  const tinydem_test::Run bad = run_tinydem({"check-mesh", tmp.write("broken.off", broken)}, tmp.dir);
  INFO(bad.out << bad.err);
  CHECK(bad.code == 1);
  CHECK_THAT(bad.out, Contains("face 6: degenerate"));

  const std::string crossing = tmp.write(
      "crossing.stl",
      "solid x\n"
      "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
      "facet normal 1 -1 0\nouter loop\nvertex 0.2 0.2 -0.5\nvertex 0.2 0.2 0.5\nvertex 1 1 0\nendloop\nendfacet\n"
      "endsolid x\n");
  const tinydem_test::Run cross = run_tinydem({"check-mesh", crossing}, tmp.dir);
  INFO(cross.out << cross.err);
  CHECK(cross.code == 1);
  CHECK_THAT(cross.out, Contains("faces 0 and 1: self_intersection") && Contains("2 triangles"));

  // Warnings alone: exit 0. The faces are 2 * 0.001 m thick, particles 2 * 0.001 m.
  const tinydem_test::Run thin = run_tinydem(
      {"check-mesh", tmp.path("cube.off"), "--radius", "0.001", "--particle-radius", "0.001", "--travel", "0.01"},
      tmp.dir);
  INFO(thin.out << thin.err);
  CHECK(thin.code == 0);
  CHECK_THAT(thin.out, Contains("faces 0-5: thin") && Contains("ok: no errors"));
}

TEST_CASE("tinydem check-mesh: bad input is one line and exit 2", "[mesh_check]") {
  TempDir tmp;
  const std::string cube = tmp.write("cube.off", kCubeOff);
  check_one_line_error(run_tinydem({"check-mesh", tmp.path("nope.off")}, tmp.dir), 2, {"nope.off", "no such file"});
  check_one_line_error(run_tinydem({"check-mesh", cube, "--bogus"}, tmp.dir), 2, {"--bogus"});
  check_one_line_error(run_tinydem({"check-mesh", cube, "--travel", "-1"}, tmp.dir), 2, {"--travel", "'-1'"});
  check_one_line_error(run_tinydem({"check-mesh", cube, "--radius", "x"}, tmp.dir), 2, {"--radius", "'x'"});
  check_one_line_error(run_tinydem({"check-mesh", cube, "--radius"}, tmp.dir), 2, {"--radius", "expected a value"});
  check_one_line_error(run_tinydem({"check-mesh"}, tmp.dir), 2, {"check-mesh", "expected one mesh file"});
  check_one_line_error(run_tinydem({"check-mesh", cube, cube}, tmp.dir), 2, {"expected one mesh file"});
  check_one_line_error(run_tinydem({"check-mesh", tmp.write("m.dae", "x")}, tmp.dir), 2, {"m.dae", ".obj"});
  check_one_line_error(run_tinydem({"check-mesh", tmp.write("bad.obj", "v 0 0 0\nf 1 2 x\n")}, tmp.dir), 2,
                       {"bad.obj:2:", "malformed vertex reference 'x'"});
  check_one_line_error(run_tinydem({"check-mesh", tmp.write("bad.ply", "ply\nformat ascii 1.0\nelement vertex 1\n")},
                                   tmp.dir),
                       2, {"bad.ply:", "end_header"});
}
