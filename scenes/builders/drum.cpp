// drum: a closed cylinder about any axis (a rotating-drum mixer): the
// curved wall and its two end discs, one closed surface with outward normals.
#include <cmath>

#include "scenes/builders/geometry.hpp"

namespace tinydem::geometry {

std::vector<BuiltPart> build_drum(const BuilderArgs& args) {
  const Vec3 centre = args.vec3("centre", Vec3{});
  const double drum_radius = args.number("drum_radius", 0.05, ParamRange::positive());
  const double depth = args.number("depth", 0.02, ParamRange::positive());
  Vec3 axis = args.vec3("axis", Vec3{0, 1, 0});
  const int n = segments(args, 48);
  const double radius = element_radius(args);
  if (!(norm(axis) > 0)) args.fail("axis", "expected a nonzero vector");
  check_count(args, "segments", 3.0 * n);
  axis = (1.0 / norm(axis)) * axis;

  // Built about +z through the origin (end disc, wall, end disc, from the
  // bottom pole up: outward normals), then turned onto the axis and moved to
  // the centre. Each vertex goes through the same arithmetic wherever it is
  // shared, so neighbouring faces keep sharing their corners bit for bit.
  const double h = 0.5 * depth;
  std::vector<Element> elements = revolve({{0.0, -h}, {drum_radius, -h}, {drum_radius, h}, {0.0, h}}, Vec3{}, n, radius);
  const Vec3 z{0, 0, 1};
  const Vec3 turn = cross(z, axis);
  const double angle = std::atan2(norm(turn), dot(z, axis));
  for (Element& e : elements)
    for (int k = 0; k < vertex_count(e.shape); ++k) {
      Vec3 v = e.v[k];
      if (norm(turn) > 0) v = rotated(v, Vec3{}, turn, angle);
      else if (angle > 1) v = Vec3{v.x, -v.y, -v.z};  // axis -z: half a turn about x
      e.v[k] = centre + v;
    }
  return {{"", elements, centre}};
}

}  // namespace tinydem::geometry
