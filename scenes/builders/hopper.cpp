// funnel (a conical hopper, optionally on a stand over a plate) and silo (a
// cylinder with a flat bottom and a central orifice), each with a disc that
// closes the orifice until an event removes it.
#include <cmath>

#include "scenes/builders/geometry.hpp"

namespace tinydem::geometry {

namespace {

// A rectangle of size [a, b] along x and y centred at c, normal +z.
Element level_plate(const Vec3& c, std::array<double, 2> size, double radius) {
  const double a = 0.5 * size[0], b = 0.5 * size[1];
  return rectangle(c + Vec3{-a, -b, 0}, c + Vec3{a, -b, 0}, c + Vec3{-a, b, 0}, radius);
}

void require_below(const BuilderArgs& args, const char* key, double value, const char* other, double limit) {
  if (!(value < limit)) args.fail(key, "must be < " + std::string(other) + " = " + show(limit) + " (got " + show(value) + ")");
}

}  // namespace

std::vector<BuiltPart> build_funnel(const BuilderArgs& args) {
  const Vec3 centre = args.vec3("centre", Vec3{});
  const double orifice = args.number("orifice_radius", 0.01, ParamRange::positive());
  const double top = args.number("top_radius", 0.05, ParamRange::positive());
  const double cone_height = args.number("cone_height", 0.06, ParamRange::positive());
  const double bin_height = args.number("bin_height", 0.0, ParamRange::non_negative());
  const int n = segments(args, 48);
  const double radius = element_radius(args);
  require_below(args, "orifice_radius", orifice, "top_radius", top);
  require_below(args, "radius", radius, "orifice_radius", orifice);  // else the walls' radius closes the orifice

  Profile profile{{orifice, 0.0}, {top, cone_height}};
  if (bin_height > 0) profile.push_back({top, cone_height + bin_height});
  std::vector<BuiltPart> parts{{"", revolve(profile, centre, n, radius), centre},
                               {"plug", revolve({{0.0, 0.0}, {orifice, 0.0}}, centre, n, radius), centre}};

  const int legs = args.integer("legs", 0, 0, 64);
  if (legs > 0 && !args.has("plate_z")) args.fail("legs", "the stand needs plate_z, the height its legs stand on");
  if (args.has("plate_z")) {
    const double plate_z = args.number("plate_z", std::nullopt);
    require_below(args, "plate_z", plate_z, "the orifice height centre[2]", centre.z);
    const auto size = args.pair("plate_size", std::array<double, 2>{4 * top, 4 * top});
    if (!(size[0] > 0 && size[1] > 0)) args.fail("plate_size", "expected [a, b] with a, b > 0");
    parts.push_back({"plate", {level_plate({centre.x, centre.y, plate_z}, size, radius)}, {centre.x, centre.y, plate_z}});
    if (legs > 0) {
      // Vertical legs just outside the rim, from the top down to the plate,
      // their rounded feet resting on it.
      const double leg_radius = args.number("leg_radius", 0.003, ParamRange::positive());
      const double z_top = cone_height + bin_height, z_foot = plate_z - centre.z + leg_radius;
      if (!(z_foot < z_top)) args.fail("leg_radius", "the legs would have no length (plate_z + leg_radius >= the hopper top)");
      BuiltPart stand{"stand", {}, centre};
      for (int k = 0; k < legs; ++k) {
        const double phi = 2 * kPi * (k + 0.5) / legs;
        const Vec3 foot = centre + Vec3{(top + leg_radius) * std::cos(phi), (top + leg_radius) * std::sin(phi), z_foot};
        stand.elements.push_back(segment(foot, foot + Vec3{0, 0, z_top - z_foot}, leg_radius));
      }
      parts.push_back(stand);
    }
  }
  return parts;
}

std::vector<BuiltPart> build_silo(const BuilderArgs& args) {
  const Vec3 centre = args.vec3("centre", Vec3{});
  const double silo_radius = args.number("silo_radius", 0.05, ParamRange::positive());
  const double height = args.number("height", 0.2, ParamRange::positive());
  const double orifice = args.number("orifice_radius", 0.01, ParamRange::positive());
  const int n = segments(args, 48);
  const double radius = element_radius(args);
  require_below(args, "orifice_radius", orifice, "silo_radius", silo_radius);
  require_below(args, "radius", radius, "orifice_radius", orifice);
  const Profile profile{{orifice, 0.0}, {silo_radius, 0.0}, {silo_radius, height}};
  return {{"", revolve(profile, centre, n, radius), centre},
          {"gate", revolve({{0.0, 0.0}, {orifice, 0.0}}, centre, n, radius), centre}};
}

}  // namespace tinydem::geometry
