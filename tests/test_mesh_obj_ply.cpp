// OBJ and PLY mesh files (scenes/mesh/obj.cpp, scenes/mesh/ply.cpp, through
// read_mesh_file): the elements they hold, exactly, and a one-line
// InputError naming the file and the line (binary PLY: the element) for
// every kind of malformed file. Also in a scene's [[mesh]] file key.
#include <catch2/catch.hpp>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/scene_file/scene.hpp"
#include "scenes/mesh/read_mesh.hpp"

using namespace tinydem;
using Catch::Contains;
using tinydem_test::TempDir;

namespace {

std::string error_of(const std::string& path) {
  try {
    read_mesh_file(path, 0, {}, 0);
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("expected an InputError reading " << path);
  return {};
}

void check_error(const TempDir& tmp, const std::string& name, const std::string& content,
                 const std::vector<std::string>& parts) {
  const std::string message = error_of(tmp.write(name, content));
  CAPTURE(content, message);
  CHECK(message.find('\n') == std::string::npos);
  for (const std::string& p : parts) CHECK_THAT(message, Contains(p));
}

bool same(const Vec3& a, const Vec3& b) { return a == b; }

// --- binary PLY ---

void put_bytes(std::string& out, const void* p, std::size_t n, bool big) {
  const unsigned char* b = static_cast<const unsigned char*>(p);
  for (std::size_t k = 0; k < n; ++k) out += static_cast<char>(b[big ? n - 1 - k : k]);  // the machine is little-endian
}
void put_float(std::string& out, float f, bool big) { put_bytes(out, &f, 4, big); }
void put_int(std::string& out, std::int32_t i, bool big) { put_bytes(out, &i, 4, big); }

// A unit square in z = 0.5 as two triangles, with an extra uchar property per vertex.
std::string binary_ply(bool big) {
  std::string s = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\ncomment two triangles\nelement vertex 4\nproperty float x\nproperty float y\n"
                  "property float z\nproperty uchar red\nelement face 2\nproperty list uchar int vertex_indices\n"
                  "end_header\n";
  const float v[4][2] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (const auto& p : v) {
    put_float(s, p[0], big);
    put_float(s, p[1], big);
    put_float(s, 0.5f, big);
    s += static_cast<char>(200);
  }
  for (const auto& f : {std::array<int, 3>{0, 1, 2}, std::array<int, 3>{0, 2, 3}}) {
    s += static_cast<char>(3);
    for (int i : f) put_int(s, i, big);
  }
  return s;
}

}  // namespace

TEST_CASE("OBJ files: faces, polylines and points in file order", "[mesh_check][mesh_io]") {
  TempDir tmp;
  const std::string path = tmp.write("m.OBJ",
                                     "# a mesh\n"
                                     "mtllib m.mtl\n"
                                     "o thing\n"
                                     "v 0 0 0\n"
                                     "v 1 0 0 1.0\n"
                                     "v 1 1 0 0.5 0.5 0.5\n"
                                     "v 0 1 0\n"
                                     "vt 0 0\n"
                                     "vn 0 0 1\n"
                                     "g side\n"
                                     "s off\n"
                                     "usemtl red\n"
                                     "f 1/1 2/1/1 3//1\n"
                                     "f -4 -3 -2 -1   # a square: a rectangle\n"
                                     "l 1 2 3\n"
                                     "p 4\n"
                                     "v 0 0 2\n"
                                     "f 1 2 5\n");
  const std::vector<Element> e = read_mesh_file(path, 0.25, {}, 2);
  REQUIRE(e.size() == 6);
  const Vec3 v0{0, 0, 0}, v1{1, 0, 0}, v2{1, 1, 0}, v3{0, 1, 0}, v4{0, 0, 2};
  CHECK(e[0].shape == Shape::Triangle);
  CHECK((same(e[0].v[0], v0) && same(e[0].v[1], v1) && same(e[0].v[2], v2)));
  CHECK(e[1].shape == Shape::Rectangle);
  CHECK((same(e[1].v[0], v0) && same(e[1].v[1], v1) && same(e[1].v[2], v2) && same(e[1].v[3], v3)));
  CHECK(e[2].shape == Shape::Segment);
  CHECK((same(e[2].v[0], v0) && same(e[2].v[1], v1)));
  CHECK(e[3].shape == Shape::Segment);
  CHECK((same(e[3].v[0], v1) && same(e[3].v[1], v2)));
  CHECK(e[4].shape == Shape::Point);
  CHECK(same(e[4].v[0], v3));
  CHECK(e[5].shape == Shape::Triangle);
  CHECK(same(e[5].v[2], v4));
  for (const Element& x : e) CHECK((x.radius == 0.25 && x.group == 2));
}

TEST_CASE("malformed OBJ files are one-line errors with the line", "[mesh_check][mesh_io]") {
  TempDir tmp;
  const std::string v = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";  // lines 1-4
  check_error(tmp, "a.obj", v + "f 1 2 x\n", {"a.obj:5:", "malformed vertex reference 'x'"});
  check_error(tmp, "a.obj", v + "f 1 2\n", {"a.obj:5:", "face 0", "3 or 4 vertices", "got 2"});
  check_error(tmp, "a.obj", v + "f 1 2 3\nf 1 2 3 4 1\n", {"a.obj:6:", "face 1", "got 5", "triangulate"});
  check_error(tmp, "a.obj", v + "f 1 2 4 3\n", {"a.obj:5:", "face 0", "not a parallelogram"});
  check_error(tmp, "a.obj", v + "f 0 1 2\n", {"a.obj:5:", "start at 1"});
  check_error(tmp, "a.obj", v + "f 1 2 9\n", {"a.obj:5:", "vertex reference 9 beyond the 4 vertices"});
  check_error(tmp, "a.obj", v + "f -5 1 2\n", {"a.obj:5:", "-5", "before the first vertex"});
  check_error(tmp, "a.obj", v + "l 1\n", {"a.obj:5:", "at least 2 vertices"});
  check_error(tmp, "a.obj", v + "p\n", {"a.obj:5:", "at least 1 vertex"});
  check_error(tmp, "a.obj", "v 0 0\n", {"a.obj:1:", "'v x y z'"});
  check_error(tmp, "a.obj", "v 0 zero 0\n", {"a.obj:1:", "malformed number 'zero'"});
  check_error(tmp, "a.obj", "v 0 nan 0\n", {"a.obj:1:", "must be finite"});
  check_error(tmp, "a.obj", v + "curv 0 1 1 2\n", {"a.obj:5:", "unknown statement 'curv'"});
  check_error(tmp, "a.obj", v + "# no faces\n", {"a.obj:5:", "zero faces"});
  check_error(tmp, "a.obj", "", {"a.obj: empty file"});
}

TEST_CASE("PLY files: ascii and binary of both byte orders", "[mesh_check][mesh_io]") {
  TempDir tmp;
  const std::string ascii = tmp.write("q.ply",
                                      "ply\r\n"
                                      "format ascii 1.0\r\n"
                                      "comment a square and a triangle\r\n"
                                      "element vertex 5\r\n"
                                      "property double x\r\n"
                                      "property double y\r\n"
                                      "property double z\r\n"
                                      "property float nx\r\n"
                                      "element face 2\r\n"
                                      "property list uchar int vertex_indices\r\n"
                                      "property uchar flags\r\n"
                                      "element edge 1\r\n"
                                      "property int vertex1\r\n"
                                      "property int vertex2\r\n"
                                      "end_header\r\n"
                                      "0 0 0 1\r\n1 0 0 1\r\n1 1 0 1\r\n0 1 0 1\r\n0.5 0.5 0.25 1\r\n"
                                      "4 0 1 2 3 7\r\n3 0 1 4 0\r\n"
                                      "0 1\r\n");
  const std::vector<Element> e = read_mesh_file(ascii, 0.5, {}, 1);
  REQUIRE(e.size() == 2);
  CHECK(e[0].shape == Shape::Rectangle);
  CHECK((same(e[0].v[0], {0, 0, 0}) && same(e[0].v[2], {1, 1, 0}) && same(e[0].v[3], {0, 1, 0})));
  CHECK(e[1].shape == Shape::Triangle);
  CHECK(same(e[1].v[2], {0.5, 0.5, 0.25}));
  CHECK((e[1].radius == 0.5 && e[1].group == 1));

  for (const bool big : {false, true}) {
    const std::vector<Element> b = read_mesh_file(tmp.write(big ? "be.ply" : "le.ply", binary_ply(big)), 0, {}, 0);
    REQUIRE(b.size() == 2);
    CHECK((same(b[0].v[0], {0, 0, 0.5}) && same(b[0].v[1], {1, 0, 0.5}) && same(b[0].v[2], {1, 1, 0.5})));
    CHECK((same(b[1].v[0], {0, 0, 0.5}) && same(b[1].v[1], {1, 1, 0.5}) && same(b[1].v[2], {0, 1, 0.5})));
  }
}

TEST_CASE("malformed PLY files are one-line errors with the line or the element", "[mesh_check][mesh_io]") {
  TempDir tmp;
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";  // lines 1-9
  const std::string verts = "0 0 0\n1 0 0\n0 1 0\n";                          // lines 10-12
  check_error(tmp, "b.ply", "plx\n", {"b.ply:1:", "'ply'"});
  check_error(tmp, "b.ply", "ply\nformat utf8 1.0\nend_header\n", {"b.ply:2:", "unknown format 'utf8'"});
  check_error(tmp, "b.ply", "ply\nformat ascii 2.0\nend_header\n", {"b.ply:2:", "1.0"});
  check_error(tmp, "b.ply", "ply\nend_header\n", {"b.ply:2:", "'format'"});
  check_error(tmp, "b.ply", "ply\nformat ascii 1.0\nproperty float x\n", {"b.ply:3:", "before any 'element'"});
  check_error(tmp, "b.ply", "ply\nformat ascii 1.0\nelement vertex -1\n", {"b.ply:3:", "COUNT >= 0"});
  check_error(tmp, "b.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\n",
              {"b.ply:4:", "unknown property type 'quad'"});
  check_error(tmp, "b.ply", "ply\nformat ascii 1.0\nelement face 1\nproperty list float int vertex_indices\n",
              {"b.ply:4:", "integer type"});
  check_error(tmp, "b.ply", "ply\nformat ascii 1.0\nbogus\n", {"b.ply:3:", "unknown header line 'bogus'"});
  check_error(tmp, "b.ply", "ply\nformat ascii 1.0\nelement vertex 1\n", {"b.ply:4:", "end_header"});
  check_error(tmp, "b.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nend_header\n",
              {"b.ply:5:", "'vertex' element with a property 'y'"});
  check_error(tmp, "b.ply",
              "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\n"
              "end_header\n",
              {"b.ply:7:", "no 'face' element", "vertex_indices"});
  check_error(tmp, "b.ply", head + "0 0 0\n1 zero 0\n0 1 0\n3 0 1 2\n", {"b.ply:11:", "vertex 1", "malformed number"});
  check_error(tmp, "b.ply", head + verts + "3 0 1 3\n", {"b.ply:13:", "face 0", "vertex index 3", "[0, 3)"});
  check_error(tmp, "b.ply", head + verts + "2 0 1\n", {"b.ply:13:", "face 0", "3 or 4 vertices", "got 2"});
  check_error(tmp, "b.ply", head + verts + "3 0 1\n", {"b.ply:13:", "file ends early", "face 0"});
  check_error(tmp, "b.ply", head + verts + "3 0 1 2\n4\n", {"b.ply:14:", "data after the last element"});
  check_error(tmp, "b.ply", head + "0 0 0\n1 0 0\n0 1 inf\n3 0 1 2\n", {"b.ply:12:", "vertex 2", "finite"});

  const std::string le = binary_ply(false);
  check_error(tmp, "c.ply", le.substr(0, le.size() - 3), {"c.ply: face 1", "ends early"});
  check_error(tmp, "c.ply", le + "xx", {"c.ply:", "2 bytes after the last element"});
  std::string bad_index = le;
  bad_index[bad_index.size() - 4] = 9;  // the last face's last index (little-endian int 3 -> 9)
  check_error(tmp, "c.ply", bad_index, {"c.ply: face 1", "vertex index 9", "[0, 4)"});
}

TEST_CASE("a scene's [[mesh]] file may be OBJ or PLY", "[mesh_check][mesh_io]") {
  TempDir tmp;
  tmp.write("plate.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
  tmp.write("plate.ply", binary_ply(false));
  const std::string scene = tmp.write("s.toml",
                                      "[run]\nduration = 0.01\nframes = 2\ndomain = [[-1, -1, -1], [2, 2, 2]]\n"
                                      "[material]\ndensity = 2500\nyoung = 1e7\npoisson = 0.3\nrestitution = 0.5\n"
                                      "[[mesh]]\nfile = \"plate.obj\"\n"
                                      "[[mesh]]\nfile = \"plate.ply\"\nradius = 0.01\n");
  const Scene s = read_scene(scene);
  REQUIRE(s.mesh.elements.size() == 3);
  CHECK(s.mesh.elements[0].shape == Shape::Rectangle);
  CHECK(s.mesh.elements[0].group == 0);
  CHECK(s.mesh.elements[2].shape == Shape::Triangle);
  CHECK((s.mesh.elements[2].group == 1 && s.mesh.elements[2].radius == 0.01));
}
