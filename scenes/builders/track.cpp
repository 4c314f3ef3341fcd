// track (straight and inclined) and bend (curved, optionally dropping) for
// marbles: a floor, and a rail along each edge raised above it (a segment
// with a radius, a spherocylinder). Both use the same frame along the centre
// line: t the direction of travel, side = z x t (to the left, horizontal),
// n = t x side the floor normal; so a track whose direction matches a bend's
// end tangent meets it rail to rail.
#include <algorithm>
#include <cmath>

#include "scenes/builders/geometry.hpp"

namespace tinydem::geometry {

namespace {

struct Rails {
  double width, radius, height;
};

Rails read_rails(const BuilderArgs& args) {
  Rails r;
  r.width = args.number("width", 0.04, ParamRange::positive());
  r.radius = args.number("rail_radius", 0.003, ParamRange::positive());
  r.height = args.number("rail_height", 0.01, ParamRange::non_negative());
  return r;
}

Vec3 unit(const Vec3& v) { return (1.0 / norm(v)) * v; }

}  // namespace

std::vector<BuiltPart> build_track(const BuilderArgs& args) {
  const Vec3 start = args.vec3("start", std::nullopt), end = args.vec3("end", std::nullopt);
  const Rails rails = read_rails(args);
  const bool stop = args.boolean("end_stop", false);
  const double stop_height = stop ? args.number("stop_height", 2 * rails.height + rails.radius, ParamRange::positive()) : 0;
  const double radius = element_radius(args);
  const Vec3 along = end - start;
  if (!(norm(along) > 0)) args.fail("end", "must differ from start");
  if (!(std::hypot(along.x, along.y) > 1e-9 * norm(along))) args.fail("end", "the track must not be vertical");

  const Vec3 t = unit(along), side = unit(cross(Vec3{0, 0, 1}, t)), n = cross(t, side);
  const Vec3 half = 0.5 * rails.width * side, lift = rails.height * n;
  Element floor = rectangle(start - half, end - half, start + half, radius);
  floor.v[2] = end + half;  // the stop's edge, bit for bit
  std::vector<Element> track{floor,
                             segment(start - half + lift, end - half + lift, rails.radius),
                             segment(start + half + lift, end + half + lift, rails.radius)};
  std::vector<BuiltPart> parts{{"", track, 0.5 * (start + end)}};
  if (stop)  // across the end, facing back up the track
    parts.push_back({"stop", {rectangle(end + half, end - half, end + half + stop_height * n, radius)}, end});
  return parts;
}

std::vector<BuiltPart> build_bend(const BuilderArgs& args) {
  const Vec3 centre = args.vec3("centre", Vec3{});
  const double rc = args.number("curve_radius", 0.1, ParamRange::positive());
  const double from = args.number("from_angle", 0.0);
  const double to = args.number("to_angle", 90.0);
  const double drop = args.number("drop", 0.0);
  const Rails rails = read_rails(args);
  const double sweep = to - from;  // degrees, signed: > 0 anticlockwise seen from above
  if (!(sweep != 0 && std::abs(sweep) <= 360))
    args.fail("to_angle", "expected 0 < |to_angle - from_angle| <= 360 (got " + show(sweep) + ")");
  const int pieces = args.integer("segments", std::max(1, static_cast<int>(std::ceil(std::abs(sweep) / 5))), 1, 4096);
  const double radius = element_radius(args);
  if (!(rails.width < 2 * rc))
    args.fail("width", "must be < 2 curve_radius = " + show(2 * rc) + " (got " + show(rails.width) + ")");

  const double from_rad = from * kPi / 180, sweep_rad = sweep * kPi / 180, sign = sweep > 0 ? 1.0 : -1.0;
  const double r_in = rc - 0.5 * rails.width, r_out = rc + 0.5 * rails.width;
  std::vector<Vec3> inner, outer, lift;  // per end of a piece
  for (int k = 0; k <= pieces; ++k) {
    const double u = static_cast<double>(k) / pieces, phi = from_rad + u * sweep_rad;
    const Vec3 e_r{std::cos(phi), std::sin(phi), 0}, e_phi{-std::sin(phi), std::cos(phi), 0};
    const double z = -u * drop;
    inner.push_back(centre + r_in * e_r + Vec3{0, 0, z});
    outer.push_back(centre + r_out * e_r + Vec3{0, 0, z});
    const Vec3 t = unit(rc * sweep_rad * e_phi - Vec3{0, 0, drop}), side = -sign * e_r;
    lift.push_back(rails.height * cross(t, side));
  }
  std::vector<Element> bend;
  for (int k = 0; k < pieces; ++k) {
    // Normals up: e_r x e_phi = +z for an anticlockwise sweep.
    if (sign > 0) {
      bend.push_back(triangle(inner[k], outer[k], outer[k + 1], radius));
      bend.push_back(triangle(inner[k], outer[k + 1], inner[k + 1], radius));
    } else {
      bend.push_back(triangle(inner[k], outer[k + 1], outer[k], radius));
      bend.push_back(triangle(inner[k], inner[k + 1], outer[k + 1], radius));
    }
  }
  for (int k = 0; k < pieces; ++k) {
    bend.push_back(segment(inner[k] + lift[k], inner[k + 1] + lift[k + 1], rails.radius));
    bend.push_back(segment(outer[k] + lift[k], outer[k + 1] + lift[k + 1], rails.radius));
  }
  return {{"", bend, centre}};
}

}  // namespace tinydem::geometry
