// box (rectangles, normals inwards), plate (one rectangle) and disc
// (triangles); the plate and the disc face up unless tilted.
#include <cmath>
#include <initializer_list>

#include "scenes/builders/geometry.hpp"

namespace tinydem::geometry {

namespace {

// "tilt" degrees about "axis" through the centre.
struct Tilt {
  Vec3 axis{1, 0, 0};
  double angle = 0;  // radians
};

Tilt read_tilt(const BuilderArgs& args) {
  Tilt t;
  t.angle = args.number("tilt", 0.0, ParamRange::closed(-360, 360)) * kPi / 180;
  t.axis = args.vec3("axis", Vec3{1, 0, 0});
  if (!(norm(t.axis) > 0)) args.fail("axis", "expected a nonzero vector");
  return t;
}

void apply(const Tilt& t, const Vec3& centre, std::vector<Element>& elements) {
  for (Element& e : elements)
    for (int k = 0; k < vertex_count(e.shape); ++k) e.v[k] = rotated(e.v[k], centre, t.axis, t.angle);
}

}  // namespace

std::vector<BuiltPart> build_box(const BuilderArgs& args) {
  const Vec3 lo = args.vec3("lo", std::nullopt), hi = args.vec3("hi", std::nullopt);
  const bool open_top = args.boolean("open_top", true);
  const double radius = element_radius(args);
  if (!(lo.x < hi.x && lo.y < hi.y && lo.z < hi.z)) args.fail("hi", "expected lo < hi in every component");
  // Corner with the components in `high` taken from hi, the rest from lo:
  // shared corners have the same coordinates bit for bit.
  auto corner = [&](std::initializer_list<int> high) {
    Vec3 p = lo;
    for (int k : high) p[k] = hi[k];
    return p;
  };
  auto wall = [&](Vec3 v0, Vec3 v1, Vec3 v2, Vec3 v3) {
    Element e = rectangle(v0, v1, v3, radius);
    e.v[2] = v2;
    return e;
  };
  std::vector<Element> walls;
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    walls.push_back(wall(corner({}), corner({b}), corner({b, c}), corner({c})));  // at lo[a], normal e_b x e_c = +e_a
    if (a == 2 && open_top) continue;
    walls.push_back(wall(corner({a}), corner({a, c}), corner({a, b, c}), corner({a, b})));  // at hi[a], normal -e_a
  }
  return {{"", walls, 0.5 * (lo + hi)}};
}

// A rough surface: points of bump_radius (hemispheres standing out of the
// face) on a hexagonal lattice of bump_spacing, where inside(x, y) holds.
// Grains poured on a smooth face roll away; on the bumps they stay, as on
// the rough base of a heap experiment.
template <class Inside>
void add_bumps(const BuilderArgs& args, const Vec3& centre, double extent, Inside inside, std::vector<Element>& out) {
  const double r = args.number("bump_radius", 0.0, ParamRange::non_negative());
  if (r == 0) return;
  const double s = args.number("bump_spacing", 2.5 * r, ParamRange::positive());
  if (s < 2 * r) args.fail("bump_spacing", "must be at least 2 bump_radius, so that bumps do not overlap");
  const double row = s * std::sqrt(3.0) / 2;
  const long n = long(extent / row) + 1;
  if (double(2 * n + 1) * double(2 * n + 1) > 2e5) args.fail("bump_spacing", "too small: more than 2e5 bumps");
  for (long j = -n; j <= n; ++j)
    for (long i = -n; i <= n; ++i) {
      const double x = (double(i) + (j % 2 ? 0.5 : 0.0)) * s, y = double(j) * row;
      if (!inside(x, y, r)) continue;
      Element e;
      e.shape = Shape::Point;
      e.v[0] = centre + Vec3{x, y, 0};
      e.radius = r;
      out.push_back(e);
    }
}

std::vector<BuiltPart> build_plate(const BuilderArgs& args) {
  const Vec3 centre = args.vec3("centre", Vec3{});
  const auto size = args.pair("size", std::array<double, 2>{0.2, 0.2});
  if (!(size[0] > 0 && size[1] > 0)) args.fail("size", "expected [a, b] with a, b > 0");
  const Tilt tilt = read_tilt(args);
  const double radius = element_radius(args);
  const double a = 0.5 * size[0], b = 0.5 * size[1];
  std::vector<Element> plate{rectangle(centre + Vec3{-a, -b, 0}, centre + Vec3{a, -b, 0}, centre + Vec3{-a, b, 0}, radius)};
  add_bumps(args, centre, std::max(a, b),
            [&](double x, double y, double r) { return std::abs(x) <= a - r && std::abs(y) <= b - r; }, plate);
  apply(tilt, centre, plate);
  return {{"", plate, centre}};
}

std::vector<BuiltPart> build_disc(const BuilderArgs& args) {
  const Vec3 centre = args.vec3("centre", Vec3{});
  const double disc_radius = args.number("disc_radius", 0.05, ParamRange::positive());
  const int n = segments(args, 48);
  const Tilt tilt = read_tilt(args);
  const double radius = element_radius(args);
  std::vector<Element> disc = revolve({{disc_radius, 0.0}, {0.0, 0.0}}, centre, n, radius);  // normal +z
  add_bumps(args, centre, disc_radius,
            [&](double x, double y, double r) { return std::hypot(x, y) <= disc_radius * std::cos(M_PI / n) - r; }, disc);
  apply(tilt, centre, disc);
  return {{"", disc, centre}};
}

}  // namespace tinydem::geometry
