// hourglass: two bulbs joined by a neck, one closed surface, and a gate disc
// that closes the neck until an event removes it.
#include <algorithm>
#include <cmath>

#include "scenes/builders/geometry.hpp"

namespace tinydem::geometry {

namespace {

// The upper half of the profile, from the neck (s = 0) to the top pole
// (s = 1), s = z / (height / 2): the radius rises from the neck to the bulb
// along a half cosine (level at both ends), then a quarter ellipse over the
// last `dome` of the half height rounds the bulb off to the axis.
Profile upper_half(double neck, double bulb, double half_height, double dome, int rings) {
  const int n_rise = std::max(1, static_cast<int>(std::lround(rings * (1 - dome))));
  const int n_dome = std::max(1, rings - n_rise);
  const double s_bulb = 1 - dome;
  Profile p;
  for (int k = 0; k <= n_rise; ++k) {
    const double t = static_cast<double>(k) / n_rise;
    p.push_back({neck + (bulb - neck) * 0.5 * (1 - std::cos(kPi * t)), half_height * s_bulb * t});
  }
  p.back()[0] = bulb;
  for (int k = 1; k <= n_dome; ++k) {
    const double theta = 0.5 * kPi * k / n_dome;
    p.push_back({bulb * std::cos(theta), half_height * (s_bulb + dome * std::sin(theta))});
  }
  p.back() = {0.0, half_height};  // exactly on the axis
  return p;
}

}  // namespace

std::vector<BuiltPart> build_hourglass(const BuilderArgs& args) {
  const Vec3 centre = args.vec3("centre", Vec3{});
  const double bulb = args.number("bulb_radius", 0.04, ParamRange::positive());
  const double neck = args.number("neck_radius", 0.006, ParamRange::positive());
  const double height = args.number("height", 0.2, ParamRange::positive());
  const double dome = args.number("dome", 0.4, ParamRange::open(0, 1));
  const int rings = args.integer("rings", 24, 2, 1024);
  const int n = segments(args, 48);
  const double radius = element_radius(args);
  check_count(args, "segments", 4.0 * n * (rings + 1));
  if (!(neck < bulb)) args.fail("neck_radius", "must be < bulb_radius = " + show(bulb) + " (got " + show(neck) + ")");
  if (!(radius < neck)) args.fail("radius", "must be < neck_radius = " + show(neck) + ": the elements' radius would close the neck");

  const Profile upper = upper_half(neck, bulb, 0.5 * height, dome, rings);
  Profile profile;  // bottom pole, up through the neck (z = 0), to the top pole
  for (auto it = upper.rbegin(); it != upper.rend(); ++it) profile.push_back({(*it)[0], -(*it)[1]});
  profile.insert(profile.end(), upper.begin() + 1, upper.end());
  profile[upper.size() - 1][1] = 0.0;  // -0 from the mirror

  return {{"", revolve(profile, centre, n, radius), centre},
          {"gate", revolve({{0.0, 0.0}, {neck, 0.0}}, centre, n, radius), centre}};
}

}  // namespace tinydem::geometry
