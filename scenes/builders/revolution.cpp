// revolution: any surface of revolution from a profile polyline.
#include "scenes/builders/geometry.hpp"

namespace tinydem::geometry {

std::vector<BuiltPart> build_revolution(const BuilderArgs& args) {
  const Vec3 centre = args.vec3("centre", Vec3{});
  Profile profile = args.pairs("profile");
  const int n = segments(args, 48);
  const double radius = element_radius(args);
  const bool caps = args.boolean("caps", false);
  check_count(args, "segments", 2.0 * n * (static_cast<double>(profile.size()) + 1));
  std::string problem = profile_problem(profile);
  if (!problem.empty()) args.fail("profile", problem);
  const bool closed = profile.size() > 2 && profile.front() == profile.back();
  if (caps && !closed) {  // flat discs close the open ends
    if (profile.front()[0] > 0) profile.insert(profile.begin(), {0.0, profile.front()[1]});
    if (profile.back()[0] > 0) profile.push_back({0.0, profile.back()[1]});
    problem = profile_problem(profile);
    if (!problem.empty()) args.fail("caps", "the caps meet the profile (with the caps as points 0 and last: " + problem + ")");
  }
  return {{"", revolve(profile, centre, n, radius), centre}};
}

}  // namespace tinydem::geometry
