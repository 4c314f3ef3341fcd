#include "builder_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "solver/quat.hpp"

namespace tinydem::geometry {

std::string show(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

Element segment(const Vec3& a, const Vec3& b, double radius) {
  Element e;
  e.shape = Shape::Segment;
  e.v[0] = a;
  e.v[1] = b;
  e.radius = radius;
  return e;
}

Element triangle(const Vec3& a, const Vec3& b, const Vec3& c, double radius) {
  Element e;
  e.shape = Shape::Triangle;
  e.v = {a, b, c, Vec3{}};
  e.radius = radius;
  return e;
}

Element rectangle(const Vec3& a, const Vec3& b, const Vec3& d, double radius) {
  Element e;
  e.shape = Shape::Rectangle;
  e.v = {a, b, b + d - a, d};
  e.radius = radius;
  return e;
}

Vec3 ring_point(const Vec3& centre, double r, double z, int j, int segments) {
  if (r == 0) return {centre.x, centre.y, centre.z + z};
  const double phi = 2 * kPi * static_cast<double>(j % segments) / segments;
  return {centre.x + r * std::cos(phi), centre.y + r * std::sin(phi), centre.z + z};
}

std::vector<Element> revolve(const Profile& profile, const Vec3& centre, int segments, double radius) {
  std::vector<Element> out;
  for (std::size_t i = 0; i + 1 < profile.size(); ++i) {
    const auto [r1, z1] = profile[i];
    const auto [r2, z2] = profile[i + 1];
    for (int j = 0; j < segments; ++j) {
      const Vec3 a = ring_point(centre, r1, z1, j, segments), b = ring_point(centre, r1, z1, j + 1, segments);
      const Vec3 c = ring_point(centre, r2, z2, j + 1, segments), d = ring_point(centre, r2, z2, j, segments);
      if (r1 == 0) {
        out.push_back(triangle(a, c, d, radius));
      } else if (r2 == 0) {
        out.push_back(triangle(a, b, c, radius));
      } else if (r1 == r2) {
        Element e = rectangle(a, b, d, radius);
        e.v[2] = c;  // the neighbour's exact coordinates (b + d - a to round-off)
        out.push_back(e);
      } else {
        out.push_back(triangle(a, b, c, radius));
        out.push_back(triangle(a, c, d, radius));
      }
    }
  }
  return out;
}

namespace {

using P2 = std::array<double, 2>;

double orient(const P2& a, const P2& b, const P2& c) {
  return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
}

// p on the segment ab, given that the three are collinear.
bool within(const P2& a, const P2& b, const P2& p) {
  return std::min(a[0], b[0]) <= p[0] && p[0] <= std::max(a[0], b[0]) && std::min(a[1], b[1]) <= p[1] &&
         p[1] <= std::max(a[1], b[1]);
}

bool segments_meet(const P2& a, const P2& b, const P2& c, const P2& d) {
  const double d1 = orient(c, d, a), d2 = orient(c, d, b), d3 = orient(a, b, c), d4 = orient(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  return (d1 == 0 && within(c, d, a)) || (d2 == 0 && within(c, d, b)) || (d3 == 0 && within(a, b, c)) ||
         (d4 == 0 && within(a, b, d));
}

std::string point_name(std::size_t i) { return "point " + std::to_string(i); }

}  // namespace

std::string profile_problem(const Profile& p) {
  const std::size_t n = p.size();
  if (n < 2) return "expected at least 2 points [r, z]";
  const bool closed = n > 2 && p.front() == p.back();
  for (std::size_t i = 0; i < n; ++i) {
    if (p[i][0] < 0) return point_name(i) + ": r must be >= 0 (got " + show(p[i][0]) + ")";
    if (p[i][0] == 0 && (closed || (i != 0 && i + 1 != n)))
      return point_name(i) + ": r = 0 (a pole) is allowed only at the ends of an open profile";
  }
  const std::size_t bands = n - 1;
  for (std::size_t i = 0; i < bands; ++i) {
    if (p[i] == p[i + 1]) return point_name(i + 1) + " repeats " + point_name(i);
    if (p[i][0] == 0 && p[i + 1][0] == 0) return "points " + std::to_string(i) + " and " + std::to_string(i + 1) + " are both on the axis";
  }
  for (std::size_t i = 0; i < bands; ++i) {
    for (std::size_t k = i + 1; k < bands; ++k) {
      const bool next = k == i + 1, wrap = closed && i == 0 && k == bands - 1;
      if (next || wrap) {
        // Adjacent bands share a point; they must not fold back onto each other.
        const P2& shared = next ? p[k] : p[0];
        const P2& u = next ? p[i] : p[1];
        const P2& w = next ? p[k + 1] : p[bands - 1];
        const double du0 = u[0] - shared[0], du1 = u[1] - shared[1], dw0 = w[0] - shared[0], dw1 = w[1] - shared[1];
        if (du0 * dw1 - du1 * dw0 == 0 && du0 * dw0 + du1 * dw1 > 0)
          return "the profile folds back on itself at " + point_name(next ? k : 0);
      } else if (segments_meet(p[i], p[i + 1], p[k], p[k + 1])) {
        return "the profile crosses itself (between points " + std::to_string(i) + "-" + std::to_string(i + 1) +
               " and " + std::to_string(k) + "-" + std::to_string(k + 1) + ")";
      }
    }
  }
  return {};
}

void check_count(const BuilderArgs& args, const std::string& key, double count) {
  if (count > kMaxElements)
    args.fail(key, "would make " + show(count) + " elements, more than " + show(kMaxElements) + "; use fewer");
}

double element_radius(const BuilderArgs& args) { return args.number("radius", 0.0, ParamRange::non_negative()); }

int segments(const BuilderArgs& args, int fallback) { return args.integer("segments", fallback, 3, 4096); }

Vec3 rotated(const Vec3& v, const Vec3& centre, const Vec3& axis, double angle) {
  if (angle == 0) return v;
  const Vec3 unit = (1.0 / norm(axis)) * axis;
  return centre + rotate(rotation(angle * unit), v - centre);
}

}  // namespace tinydem::geometry
