// The force network and the colourings by force, species and value; the
// overlay's fixed layout and its times on the frame grid.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "render/camera.hpp"
#include "render/colormap.hpp"
#include "render/force_network.hpp"
#include "render/overlay.hpp"
#include "render/renderer.hpp"

using namespace tinydem;
using namespace tinydem::render;

namespace {

// Three touching spheres along x, seen from -y: the eye at (0, -8, 0).
RenderSettings side_view() {
  RenderSettings s;
  s.width = 240;
  s.height = 160;
  s.camera.automatic = false;
  s.camera.position = {0, -8, 0};
  s.camera.target = {0, 0, 0};
  s.camera.up = {0, 0, 1};
  s.camera.frame = {{-2, -1, -1}, {2, 1, 1}};
  s.overlay = false;
  s.shadows = false;
  s.pattern = Pattern::Plain;
  s.color_by = ColorBy::Uniform;
  return s;
}

struct Chain {
  std::vector<Vec3> x{{-1, 0, 0}, {0, 0, 0}, {1, 0, 0}};
  std::vector<double> R{0.5, 0.5, 0.5};
  std::vector<Quat> q{Quat{}, Quat{}, Quat{}};
  std::vector<Contact> contacts;
  FrameInput input() const {
    FrameInput f;
    f.x = x;
    f.R = R;
    f.q = q;
    f.contacts = contacts;
    return f;
  }
};

bool network_coloured(const std::uint8_t* p) {
  const glm::vec3 c = network_color();
  return std::abs(p[0] - 255 * c.r) < 12 && std::abs(p[1] - 255 * c.g) < 12 && std::abs(p[2] - 255 * c.b) < 12;
}

// Pixels of the network's colour in the column through picture point x.
int column_count(const Image& img, double x) {
  int n = 0;
  for (int y = 0; y < img.height; ++y) n += network_coloured(img.pixel(static_cast<int>(x), y));
  return n;
}

glm::dvec3 g(const Vec3& v) { return {v.x, v.y, v.z}; }

}  // namespace

TEST_CASE("render network: contacts are lines between the centres, twice the force twice as wide",
          "[render][network]") {
  RenderSettings s = side_view();
  s.force_network = true;
  s.force_scale = 4;  // the contacts below: a quarter and half of the full width
  Chain chain;
  chain.contacts = {{0, 1, 1.0}, {1, 2, 2.0}};
  Renderer renderer(s);
  const View v = renderer.view(0);
  const Image img = renderer.render(chain.input());

  // Along each line, between the two touching centres, the network's colour.
  for (double u : {0.15, 0.3, 0.5, 0.7, 0.85})
    for (int k = 0; k < 2; ++k) {
      const Vec3 p = (1 - u) * chain.x[k] + u * chain.x[k + 1];
      const glm::dvec3 px = project(v, img.width, img.height, g(p));
      INFO("contact " << k << " at " << u);
      CHECK(network_coloured(img.pixel(static_cast<int>(px.x), static_cast<int>(px.y))));
    }
  // Wider for twice the force, as documented: width linear in |F_n|.
  const double x01 = project(v, img.width, img.height, {-0.5, 0, 0}).x;
  const double x12 = project(v, img.width, img.height, {0.5, 0, 0}).x;
  const int w1 = column_count(img, x01), w2 = column_count(img, x12);
  INFO("widths " << w1 << " and " << w2 << " px");
  CHECK(w1 >= 2);
  CHECK(w2 >= 2 * w1 - 1);
  CHECK(w2 <= 2 * w1 + 1);
  const double full = 0.5 * 0.5 * img.height * v.proj[1][1] / 8;  // the radius on the picture
  CHECK(w2 == Approx(network_width(2.0, 4, full)).margin(1.01));

  // Without the network the same spheres show none of its colour; the
  // contacts' order does not change a byte.
  s.force_network = false;
  CHECK(column_count(Renderer(s).render(chain.input()), x01) == 0);
  std::reverse(chain.contacts.begin(), chain.contacts.end());
  CHECK(renderer.render(chain.input()).data == img.data);
}

TEST_CASE("render network: colours by force sum |F_n| per particle, in an order of their own", "[render][network]") {
  Chain chain;
  chain.contacts = {{0, 1, 1.0}, {1, 2, 2.0}, {2, 7, 5.0}};  // the last names a row that does not exist
  const std::vector<double> f = particle_forces(chain.input());
  REQUIRE(f.size() == 3);
  CHECK(f[0] == 1.0);
  CHECK(f[1] == 3.0);
  CHECK(f[2] == 2.0);
  std::reverse(chain.contacts.begin(), chain.contacts.end());
  CHECK(particle_forces(chain.input()) == f);

  // The middle sphere (3 N) takes the top of a [0, 3] range, the first (1 N) a third of it.
  RenderSettings s = side_view();
  s.color_by = ColorBy::Force;
  s.range_lo = 0;
  s.range_hi = 3;
  s.shadows = false;
  Renderer renderer(s);
  const View v = renderer.view(0);
  const Image img = renderer.render(chain.input());
  auto hue = [&](const Vec3& p) {
    const glm::dvec3 px = project(v, img.width, img.height, g(p + Vec3{0, 0, 0.3}));
    const std::uint8_t* c = img.pixel(static_cast<int>(px.x), static_cast<int>(px.y));
    return glm::vec3(c[0], c[1], c[2]);
  };
  const glm::vec3 top = viridis(1.0), third = viridis(1.0 / 3);
  // Yellow (viridis at 1) has much more red than blue; a third is blue-green.
  CHECK(hue(chain.x[1]).r > hue(chain.x[1]).b);
  CHECK(hue(chain.x[0]).b > hue(chain.x[0]).r);
  CHECK(top.r > top.b);
  CHECK(third.b > third.r);
}

TEST_CASE("render: colours by species and by value; a colour bar for every quantity", "[render][network]") {
  CHECK(species_color(0) != species_color(1));
  CHECK(species_color(3) == species_color(12));
  RenderSettings s = side_view();
  s.overlay = true;
  FrameInput f;
  std::size_t none = 0;
  for (ColorBy c : {ColorBy::Id, ColorBy::Species, ColorBy::Uniform, ColorBy::Radius, ColorBy::Speed, ColorBy::Force,
                    ColorBy::Value}) {
    s.color_by = c;
    const std::size_t n = overlay_geometry(s, f, s.width, s.height, 1).size();
    const bool quantity = c == ColorBy::Radius || c == ColorBy::Speed || c == ColorBy::Force || c == ColorBy::Value;
    INFO(color_by_name(c));
    CHECK(color_bar_label(s).empty() == !quantity);
    if (c == ColorBy::Id) none = n;
    if (quantity) CHECK(n > none + 32 * 6);  // the bar's 32 steps and its labels
  }
  s.color_by = ColorBy::Value;
  s.value_name = "pressure Pa";
  CHECK(color_bar_label(s) == "pressure Pa");
  CHECK(std::string(color_by_name(ColorBy::Force)) == "force");

  // Values and species reach the spheres' colours.
  Chain chain;
  const std::vector<double> value{0.0, 0.5, 1.0};
  const std::vector<std::uint32_t> species{0, 1, 2};
  FrameInput in = chain.input();
  in.value = value;
  in.species = species;
  s.overlay = false;
  s.color_by = ColorBy::Value;
  const Image by_value = Renderer(s).render(in);
  s.color_by = ColorBy::Species;
  const Image by_species = Renderer(s).render(in);
  CHECK(by_value.data != by_species.data);
}

TEST_CASE("render overlay: times on the frame grid, one panel size for a run", "[render][overlay]") {
  CHECK(time_decimals(1.0 / 30) == 2);
  CHECK(time_decimals(0.1) == 1);
  CHECK(time_decimals(0.25) == 2);
  CHECK(time_decimals(2) == 0);
  CHECK(time_decimals(0) == -1);
  CHECK(time_text(0.09997, 1.0 / 30) == "0.10");
  CHECK(time_text(1.6, 0.2) == "1.6");
  CHECK(time_text(-1e-12, 0.1) == "0.0");
  CHECK(time_text(0.09997, 0) == "0.09997");

  RenderSettings s = side_view();
  s.overlay = true;
  s.title = "pour";
  s.layout = {1.5 / 45, 1.5, 45, 2000};
  std::vector<Vec3> x(2000);
  float width = -1;
  for (int k : {0, 1, 3, 9, 10, 11, 33, 44, 45}) {
    FrameInput f;
    f.x = Span<Vec3>(x.data(), static_cast<std::size_t>(k * 44 + 1) % 2001);  // 1 to 1981 particles
    f.frame = k;
    f.time = k * 1.5 / 45 - 3e-5;
    const std::vector<OverlayVertex> t = overlay_geometry(s, f, 1280, 720, 3);
    REQUIRE(t.size() >= 6);
    const float w = t[1].pos[0] - t[0].pos[0];  // the panel comes first
    if (width < 0) width = w;
    INFO("frame " << k);
    CHECK(w == width);
  }
}
