// rough_base: the rough floor of a periodic chute, a layer of fixed grains
// (mesh points of grain_radius) on a square lattice that repeats exactly
// with the domain's period, continued a margin beyond the periodic faces
// (meshes are not imaged: a particle near a face must find the grains its
// image would). Each grain's height is jittered by a deterministic hash of
// its lattice site taken modulo the period, so the roughness is periodic too.
#include <cmath>
#include <cstdint>

#include "scenes/builders/geometry.hpp"

namespace tinydem::geometry {

namespace {

// A uniform number in [0, 1) from a site and a seed (splitmix64): the same
// on every platform, unlike the standard distributions.
double site_random(long i, long j, std::uint64_t seed) {
  std::uint64_t z = seed * 0x9e3779b97f4a7c15ull + std::uint64_t(i) * 0xbf58476d1ce4e5b9ull +
                    std::uint64_t(j) * 0x94d049bb133111ebull;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return double(z >> 11) * (1.0 / 9007199254740992.0);
}

long wrap(long i, long n) { return ((i % n) + n) % n; }

}  // namespace

std::vector<BuiltPart> build_rough_base(const BuilderArgs& args) {
  const Vec3 centre = args.vec3("centre", Vec3{});
  const auto period = args.pair("period", std::nullopt);
  if (!(period[0] > 0 && period[1] > 0)) args.fail("period", "expected [Lx, Ly] with Lx, Ly > 0: the domain's size along x and y");
  const double r = args.number("grain_radius", std::nullopt, ParamRange::positive());
  const double spacing = args.number("spacing", 2 * r, ParamRange::positive());
  if (spacing < 2 * r) args.fail("spacing", "must be at least 2 grain_radius, so that grains do not overlap");
  const double margin = args.number("margin", 3 * spacing, ParamRange::non_negative());
  const double jitter = args.number("jitter", 0.5, ParamRange::closed(0, 1));
  const std::uint64_t seed = std::uint64_t(args.integer("seed", 1, 0, 1 << 30));
  // Whole lattice steps per period, the spacing stretched to fit (at least the asked spacing).
  const long nx = std::max(1L, long(std::floor(period[0] / spacing))), ny = std::max(1L, long(std::floor(period[1] / spacing)));
  const double sx = period[0] / double(nx), sy = period[1] / double(ny);
  const long mx = long(std::ceil(margin / sx)), my = long(std::ceil(margin / sy));
  check_count(args, "spacing", double(nx + 2 * mx) * double(ny + 2 * my));
  std::vector<Element> grains;
  const Vec3 corner = centre - Vec3{0.5 * period[0], 0.5 * period[1], 0};
  for (long j = -my; j < ny + my; ++j)
    for (long i = -mx; i < nx + mx; ++i) {
      Element e;
      e.shape = Shape::Point;
      const double dz = jitter * r * (2 * site_random(wrap(i, nx), wrap(j, ny), seed) - 1);
      e.v[0] = corner + Vec3{(double(i) + 0.5) * sx, (double(j) + 0.5) * sy, dz};
      e.radius = r;
      grains.push_back(e);
    }
  return {{"", grains, centre}};
}

}  // namespace tinydem::geometry
