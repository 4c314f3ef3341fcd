// The renderer in process: textures turn with the quaternion, depth is per
// pixel, the overlay switches off, pictures are reproducible; and the
// CPU-side pieces (packing, colour maps, framing, image comparison, PNG).
#include <catch2/catch.hpp>
#include <cmath>
#include <algorithm>
#include <cstdint>
#include <cstring>
#include <vector>

#include "render/camera.hpp"
#include "render/colormap.hpp"
#include "render/image_compare.hpp"
#include "render/mesh_pass.hpp"
#include "render/png.hpp"
#include "render/renderer.hpp"
#include "render/sphere_pass.hpp"
#include "test_render_util.hpp"

using namespace tinydem;
using namespace tinydem::render;

namespace {

// A sphere scene seen from -y: the eye at (0, -6, 0) looking at the origin, z up.
RenderSettings close_up(int size = 200) {
  RenderSettings s;
  s.width = s.height = size;
  s.camera.automatic = false;
  s.camera.position = {0, -6, 0};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 0, 1};
  s.camera.fov_deg = 35;
  s.camera.frame = {{-1.5, -1.5, -1.5}, {1.5, 1.5, 1.5}};
  s.overlay = false;
  s.shadows = false;
  s.color_by = ColorBy::Uniform;
  return s;
}

struct Spheres {
  std::vector<Vec3> x, v;
  std::vector<double> R;
  std::vector<Quat> q;
  std::vector<std::uint32_t> id;
  void add(const Vec3& p, double r, const Quat& o = {}, std::uint32_t i = 0) {
    x.push_back(p);
    v.push_back({});
    R.push_back(r);
    q.push_back(o);
    id.push_back(i);
  }
  FrameInput input() const {
    FrameInput f;
    f.x = x;
    f.v = v;
    f.R = R;
    f.q = q;
    f.id = id;
    return f;
  }
};

// The rotation that takes the unit vector a onto the unit vector b.
Quat turning(const Vec3& a, const Vec3& b) {
  const Vec3 axis = cross(a, b);
  const double angle = std::atan2(norm(axis), dot(a, b));
  return norm(axis) > 0 ? rotation((angle / norm(axis)) * axis) : Quat{};
}

glm::dvec3 g(const Vec3& v) { return {v.x, v.y, v.z}; }

// The pixel of img nearest to the picture point p (x right, y down).
const std::uint8_t* at(const Image& img, const glm::dvec3& p) {
  const int x = static_cast<int>(std::floor(p.x)), y = static_cast<int>(std::floor(p.y));
  REQUIRE(x >= 0);
  REQUIRE(y >= 0);
  REQUIRE(x < img.width);
  REQUIRE(y < img.height);
  return img.pixel(x, y);
}

double luminance(const std::uint8_t* c) { return 0.3 * c[0] + 0.59 * c[1] + 0.11 * c[2]; }
// The pole mark: dark and grey (the sphere is blue, or blue-white where lighter).
bool dark(const std::uint8_t* c) {
  return luminance(c) < 60 && std::max({c[0], c[1], c[2]}) - std::min({c[0], c[1], c[2]}) < 15;
}

// Distance of a pixel's chromaticity (colour over brightness) to that of c.
double hue_distance(const std::uint8_t* p, const glm::vec3& c) {
  const double sp = double(p[0]) + p[1] + p[2] + 1e-9, sc = double(c.r) + c.g + c.b;
  double d = 0;
  for (int k = 0; k < 3; ++k) d += std::abs(p[k] / sp - c[k] / sc);
  return d;
}

}  // namespace

TEST_CASE("render: the pole mark turns with the quaternion", "[render]") {
  Renderer renderer(close_up());
  const View view = renderer.view(0);
  for (const Vec3 pole : {Vec3{0.5, -1, 0.6}, Vec3{-0.7, -1, -0.3}, Vec3{0.2, -1, -0.8}}) {
    const Vec3 d = (1.0 / norm(pole)) * pole;
    Spheres s;
    s.add({0, 0, 0}, 1, turning({0, 0, 1}, d));
    const Image turned = renderer.render(s.input());
    // Where the rotation puts the body's +z pole on the surface, seen from the eye.
    const glm::dvec3 p = project(view, turned.width, turned.height, g(d));
    const std::uint8_t* mark = at(turned, p);
    INFO("pole " << d.x << " " << d.y << " " << d.z << " at pixel " << p.x << ", " << p.y << ": " << int(mark[0])
                 << " " << int(mark[1]) << " " << int(mark[2]));
    CHECK(dark(mark));

    // Not turned, the pole is at the top: the same pixel shows the checker, lit.
    Spheres plain;
    plain.add({0, 0, 0}, 1);
    const Image upright = renderer.render(plain.input());
    CHECK(luminance(at(turned, p)) < 0.4 * luminance(at(upright, p)));
  }
  // Turned away from the eye the mark is hidden: nothing dark on the sphere.
  Spheres away;
  away.add({0, 0, 0}, 1, turning({0, 0, 1}, {0, 1, 0}));
  const Image img = renderer.render(away.input());
  for (double t = -0.8; t <= 0.8; t += 0.1)
    CHECK_FALSE(dark(at(img, project(view, img.width, img.height, {t, -std::sqrt(1 - t * t), 0}))));
}

TEST_CASE("render: a sphere in front hides the one behind it, per pixel", "[render]") {
  RenderSettings s = close_up();
  s.color_by = ColorBy::Id;
  s.pattern = Pattern::Plain;
  Renderer renderer(s);
  const View view = renderer.view(0);
  const glm::vec3 big = id_color(0), small = id_color(1);
  REQUIRE(glm::length(big - small) > 0.3f);

  // The small sphere's centre is nearer the eye than the big one's, but the
  // small sphere lies inside the big one: with depth per quad (at the
  // centres) it would show; with depth per pixel it is hidden. It is also
  // drawn second (higher id).
  Spheres inside;
  inside.add({0, 0, 0}, 1, {}, 0);
  inside.add({0.1, -0.45, 0.1}, 0.3, {}, 1);
  const Image hidden = renderer.render(inside.input());
  const std::uint8_t* c = at(hidden, project(view, hidden.width, hidden.height, {0.1, -1, 0.1}));
  CHECK(hue_distance(c, big) < hue_distance(c, small));

  // Moved out in front of the big sphere, it shows.
  Spheres front;
  front.add({0, 0, 0}, 1, {}, 0);
  front.add({0.1, -1.5, 0.1}, 0.3, {}, 1);
  const Image shown = renderer.render(front.input());
  c = at(shown, project(view, shown.width, shown.height, {0.1, -1.8, 0.1}));
  CHECK(hue_distance(c, small) < hue_distance(c, big));

  // Half sunk into the big sphere: the big one's surface cuts it, left of the
  // cut the small colour, right of it the big one.
  Spheres cut;
  cut.add({0, 0, 0}, 1, {}, 0);
  cut.add({0.9, -0.6, 0}, 0.5, {}, 1);
  const Image both = renderer.render(cut.input());
  CHECK(hue_distance(at(both, project(view, both.width, both.height, {1.3, -0.85, 0})), small) <
        hue_distance(at(both, project(view, both.width, both.height, {1.3, -0.85, 0})), big));
  CHECK(hue_distance(at(both, project(view, both.width, both.height, {0.3, -0.95, 0})), big) <
        hue_distance(at(both, project(view, both.width, both.height, {0.3, -0.95, 0})), small));
}

TEST_CASE("render: the overlay is part of the picture and switches off", "[render]") {
  RenderSettings s = close_up(160);
  s.overlay = true;
  s.title = "overlay";
  Spheres one;
  one.add({0, 0, 0}, 0.5);
  FrameInput f = one.input();
  f.time = 0.125;
  f.frame = 3;
  Renderer with(s);
  const Image a = with.render(f);
  s.overlay = false;
  Renderer without(s);
  const Image b = without.render(f);
  // The top holds the text, the rest of the picture is the same.
  std::size_t corner = 0, elsewhere = 0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const bool differs = std::memcmp(a.pixel(x, y), b.pixel(x, y), 3) != 0;
      (y < a.height / 3 ? corner : elsewhere) += differs;
    }
  CHECK(corner > 100);
  CHECK(elsewhere == 0);
  // A different time is a different picture only with the overlay on.
  f.time = 0.25;
  CHECK(with.render(f).data != a.data);
  CHECK(without.render(f).data == b.data);
}

TEST_CASE("render: the same input gives the same bytes, frame after frame", "[render]") {
  RenderSettings s = close_up(160);
  s.shadows = true;
  s.overlay = true;
  s.color_by = ColorBy::Speed;
  s.range_lo = 0;
  s.range_hi = 2;
  Spheres many;
  for (int k = 0; k < 50; ++k)
    many.add({-1 + 0.04 * k, 0.02 * (k % 7), -0.5 + 0.02 * (k % 5)}, 0.1 + 0.002 * k,
             normalized(Quat{1, 0.1 * k, 0.05 * k, -0.02 * k}), static_cast<std::uint32_t>(k));
  many.v[10] = {1, 0, 0};
  Mesh floor;
  Element e;
  e.shape = Shape::Rectangle;
  e.v = {Vec3{-1.5, -1.5, -0.6}, Vec3{1.5, -1.5, -0.6}, Vec3{1.5, 1.5, -0.6}, Vec3{-1.5, 1.5, -0.6}};
  floor.elements.push_back(e);
  FrameInput f = many.input();
  f.mesh = &floor;
  Renderer renderer(s);
  const Image a = renderer.render(f);
  CHECK(renderer.render(f).data == a.data);
  CHECK(encode_png(a) == encode_png(renderer.render(f)));
  // The columns in another order, with their ids: drawn in id order all the same.
  Spheres shuffled;
  for (int k = 49; k >= 0; --k) shuffled.add(many.x[k], many.R[k], many.q[k], many.id[k]);
  shuffled.v = many.v;
  std::reverse(shuffled.v.begin(), shuffled.v.end());
  FrameInput g2 = shuffled.input();
  g2.mesh = &floor;
  CHECK(renderer.render(g2).data == a.data);
}

TEST_CASE("render: spheres are packed in id order, relative to the origin", "[render]") {
  Spheres s;
  s.add({1, 2, 3}, 0.5, {}, 7);
  s.add({4, 5, 6}, 0.25, {}, 2);
  s.add({7, 8, 9}, 0.125, {}, 5);
  RenderSettings settings;
  settings.color_by = ColorBy::Radius;
  settings.range_lo = 0.125;
  settings.range_hi = 0.5;
  const std::vector<SphereInstance> p = pack_spheres(s.input(), settings, {1, 1, 1});
  REQUIRE(p.size() == 3);
  CHECK(p[0].centre_radius[0] == 3.0f);  // id 2
  CHECK(p[1].centre_radius[0] == 6.0f);  // id 5
  CHECK(p[2].centre_radius[0] == 0.0f);  // id 7
  CHECK(p[2].centre_radius[3] == 0.5f);
  const glm::vec3 hi = viridis(1), lo = viridis(0);
  CHECK(p[2].color[0] == hi.r);
  CHECK(p[1].color[2] == lo.b);
}

TEST_CASE("render: viridis, id colours and ranges", "[render]") {
  CHECK(viridis(0).r == Approx(0x44 / 255.0));
  CHECK(viridis(1).g == Approx(0xE7 / 255.0));
  CHECK(viridis(-3) == viridis(0));
  CHECK(viridis(7) == viridis(1));
  CHECK(viridis(0.5).g > viridis(0.25).g);  // brightness rises along the map
  CHECK(normalized(5, 0, 10) == 0.5);
  CHECK(normalized(20, 0, 10) == 1);
  CHECK(normalized(1, 1, 1) == 0.5);
  int distinct = 0;
  for (std::uint32_t id = 1; id < 10; ++id) distinct += id_color(id) != id_color(id - 1);
  CHECK(distinct >= 7);
}

TEST_CASE("render: automatic framing puts the whole frame box in the picture", "[render]") {
  CameraSpec c;
  c.frame = {{-0.05, -0.05, 0}, {0.05, 0.05, 0.3}};
  c.target = {0, 0, 0.15};
  for (double aspect : {16.0 / 9.0, 1.0, 0.5}) {
    const int w = static_cast<int>(400 * aspect), h = 400;
    const View v = camera_view(c, aspect, 0);
    double lo_x = 1e9, hi_x = -1e9, lo_y = 1e9, hi_y = -1e9;
    for (int k = 0; k < 8; ++k) {
      const glm::dvec3 p = project(v, w, h, {k & 1 ? 0.05 : -0.05, k & 2 ? 0.05 : -0.05, k & 4 ? 0.3 : 0.0});
      lo_x = std::min(lo_x, p.x), hi_x = std::max(hi_x, p.x), lo_y = std::min(lo_y, p.y), hi_y = std::max(hi_y, p.y);
      CHECK(p.z > 0);
      CHECK(p.z < 1);
    }
    INFO("aspect " << aspect);
    CHECK(lo_x >= 0);
    CHECK(hi_x <= w);
    CHECK(lo_y >= 0);
    CHECK(hi_y <= h);
    CHECK(std::max(hi_x - lo_x, (hi_y - lo_y) * aspect) > 0.8 * w);  // and fills it
  }
  // An orbit turns the eye about up through the target, at the given rate.
  c.orbit_deg_per_s = 90;
  const View v0 = camera_view(c, 1, 0), v1 = camera_view(c, 1, 1);
  const glm::dvec3 a = v0.eye - v0.target, b = v1.eye - v1.target;
  CHECK(a.z == Approx(b.z));
  CHECK(glm::dot(glm::dvec2(a), glm::dvec2(b)) == Approx(0).margin(1e-12));
  CHECK(glm::length(a) == Approx(glm::length(b)));
}

TEST_CASE("render: faces between the eye and the scene are translucent, sorted back to front", "[render]") {
  Mesh box;
  auto rect = [&](Vec3 a, Vec3 b, Vec3 c, Vec3 d) {
    Element e;
    e.shape = Shape::Rectangle;
    e.v = {a, b, c, d};
    box.elements.push_back(e);
  };
  rect({-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0});   // floor
  rect({-1, -1, 0}, {1, -1, 0}, {1, -1, 2}, {-1, -1, 2});  // near wall (y = -1)
  rect({-1, 1, 0}, {1, 1, 0}, {1, 1, 2}, {-1, 1, 2});      // far wall
  Element rod;
  rod.shape = Shape::Segment;
  rod.v[0] = {0, 0, 1};
  rod.v[1] = {0.5, 0, 1};
  rod.radius = 0.05;
  box.elements.push_back(rod);
  MeshLook look{{0, 0, 0}, {0, -5, 1}, {0, 0, 1}, 0.3, 0.001};
  const MeshGeometry g = tessellate(box, look);
  CHECK(g.casters > 0);                       // the rod casts shadows
  CHECK(g.opaque - g.casters == 2 * 2 * 3);   // floor and far wall, two triangles each
  CHECK(g.vertices.size() - g.opaque == 6);   // the near wall
  for (std::size_t k = g.opaque; k < g.vertices.size(); ++k) CHECK(g.vertices[k].color[3] == Approx(0.3f));
  for (std::size_t k = 0; k < g.opaque; ++k) CHECK(g.vertices[k].color[3] == 1.0f);
  look.opacity = 1;
  CHECK(tessellate(box, look).opaque == tessellate(box, look).vertices.size());
  box.groups = {MeshGroup{}};
  box.groups[0].active = false;  // removed groups are not drawn
  CHECK(tessellate(box, look).vertices.empty());
}

TEST_CASE("render: image comparison counts, measures and bounds differences", "[render]") {
  Image a;
  a.width = 4;
  a.height = 2;
  a.data.assign(24, 100);
  ImageDiff d = compare_images(a, a, 0);
  CHECK(d.pixels == 8);
  CHECK(d.differing == 0);
  CHECK(d.largest == 0);
  CHECK(std::isinf(d.psnr));
  Image b = a;
  b.data[4] = 110;  // pixel 1, green
  d = compare_images(a, b, 0);
  CHECK(d.differing == 1);
  CHECK(d.largest == 10);
  CHECK(d.psnr == Approx(10 * std::log10(255.0 * 255.0 / (100.0 / 24))));
  CHECK(compare_images(a, b, 10).differing == 0);
  b.width = 8;
  b.height = 1;
  CHECK_THROWS_AS(compare_images(a, b, 0), std::invalid_argument);
}

TEST_CASE("render: PNG files have fixed bytes and read back", "[render]") {
  render_test::TempDir tmp;
  Image img;
  img.width = 3;
  img.height = 2;
  img.data = {255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30, 40, 50, 60, 70, 80, 90};
  const std::vector<std::uint8_t> bytes = encode_png(img);
  CHECK(encode_png(img) == bytes);
  write_file_atomically(tmp.path("a.png"), bytes);
  const Image back = read_png_rgba(tmp.path("a.png"));
  REQUIRE(back.width == 3);
  REQUIRE(back.height == 2);
  for (int p = 0; p < 6; ++p) {
    for (int c = 0; c < 3; ++c) CHECK(back.data[4 * p + c] == img.data[3 * p + c]);
    CHECK(back.data[4 * p + 3] == 255);
  }
  render_test::write_text(tmp.path("b.png"), "not a picture");
  CHECK_THROWS_AS(read_png_rgba(tmp.path("b.png")), ImageError);
  CHECK_THROWS_AS(read_png_rgba(tmp.path("missing.png")), ImageError);
  CHECK_THROWS_WITH(write_file_atomically(tmp.path("no/such/dir/c.png"), bytes), Catch::Contains("cannot write"));
}
