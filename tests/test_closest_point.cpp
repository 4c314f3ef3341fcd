// Closest points on mesh elements against brute force: the element sampled on
// a fine grid, and an independent distance computed in wider precision.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "solver/mesh.hpp"

using namespace tinydem;

namespace {

// ---------------------------------------------------------------- wide reference

// At least 64 significant bits; 113 where the compiler has a quad type, enough
// for the cross products of doubles to be exact.
#if defined(__SIZEOF_FLOAT128__)
using Wide = __float128;
#else
using Wide = long double;
#endif

struct WVec {
  Wide x, y, z;
};
WVec wide(const Vec3& v) { return {v.x, v.y, v.z}; }
WVec operator-(const WVec& a, const WVec& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
WVec operator+(const WVec& a, const WVec& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
WVec operator*(Wide s, const WVec& a) { return {s * a.x, s * a.y, s * a.z}; }
Wide dot(const WVec& a, const WVec& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
WVec cross(const WVec& a, const WVec& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

Wide distance2_to_segment(const WVec& p, const WVec& a, const WVec& b) {
  const WVec ab = b - a;
  const Wide len2 = dot(ab, ab);
  if (len2 == 0) return dot(p - a, p - a);
  const Wide s = std::min<Wide>(1, std::max<Wide>(0, dot(p - a, ab) / len2));
  const WVec d = p - (a + s * ab);
  return dot(d, d);
}

// Squared distance from p to a convex planar polygon given by its vertices in
// order: to the plane where p projects inside, else to the nearest edge.
Wide distance2_to_polygon(const WVec& p, const std::vector<WVec>& v) {
  Wide best = distance2_to_segment(p, v.back(), v[0]);
  for (std::size_t k = 0; k + 1 < v.size(); ++k)
    best = std::min(best, distance2_to_segment(p, v[k], v[k + 1]));
  const WVec n = cross(v[1] - v[0], v[2] - v[0]);
  const Wide n2 = dot(n, n);
  if (n2 == 0) return best;
  for (std::size_t k = 0; k < v.size(); ++k)
    if (dot(cross(v[(k + 1) % v.size()] - v[k], p - v[k]), n) < 0) return best;
  const Wide h = dot(p - v[0], n);
  return std::min(best, h * h / n2);
}

// The distance from p to the element, independent of the solver's code.
double reference_distance(const Element& e, const Vec3& p) {
  const WVec q = wide(p);
  const auto& v = e.v;
  Wide d2 = 0;
  switch (e.shape) {
    case Shape::Point: d2 = dot(q - wide(v[0]), q - wide(v[0])); break;
    case Shape::Segment: d2 = distance2_to_segment(q, wide(v[0]), wide(v[1])); break;
    case Shape::Triangle: d2 = distance2_to_polygon(q, {wide(v[0]), wide(v[1]), wide(v[2])}); break;
    case Shape::Rectangle: {
      const WVec v0 = wide(v[0]), v1 = wide(v[1]), v3 = wide(v[3]);
      d2 = distance2_to_polygon(q, {v0, v1, v1 + (v3 - v0), v3});
      break;
    }
  }
  return std::sqrt(static_cast<double>(d2));
}

// ---------------------------------------------------------------- brute force

// The element at the points of a grid with n steps along each edge direction,
// and along its edges with m steps each.
struct Sampling {
  std::vector<Vec3> points;
  double resolution = 0;  // no point of the element is farther than this from a sample
};

void sample_edge(std::vector<Vec3>& out, const Vec3& a, const Vec3& b, int m) {
  for (int i = 0; i <= m; ++i) out.push_back(a + (static_cast<double>(i) / m) * (b - a));
}

// a + s e1 + t e2 for s, t on the grid, s + t <= 1 if triangle.
void sample_face(std::vector<Vec3>& out, const Vec3& a, const Vec3& e1, const Vec3& e2, bool triangle,
                 int n) {
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= (triangle ? n - i : n); ++j)
      out.push_back(a + (static_cast<double>(i) / n) * e1 + (static_cast<double>(j) / n) * e2);
}

Sampling sample(const Element& e, int n = 60, int m = 600) {
  Sampling s;
  const auto& v = e.v;
  switch (e.shape) {
    case Shape::Point: s.points.push_back(v[0]); break;
    case Shape::Segment:
      sample_edge(s.points, v[0], v[1], m);
      s.resolution = norm(v[1] - v[0]) / m;
      break;
    case Shape::Triangle:
      sample_face(s.points, v[0], v[1] - v[0], v[2] - v[0], true, n);
      for (int k = 0; k < 3; ++k) sample_edge(s.points, v[k], v[(k + 1) % 3], m);
      s.resolution = (norm(v[1] - v[0]) + norm(v[2] - v[0])) / n;
      break;
    case Shape::Rectangle:
      sample_face(s.points, v[0], v[1] - v[0], v[3] - v[0], false, n);
      for (int k = 0; k < 4; ++k) sample_edge(s.points, v[k], v[(k + 1) % 4], m);
      s.resolution = (norm(v[1] - v[0]) + norm(v[3] - v[0])) / n;
      break;
  }
  return s;
}

double min_distance(const Sampling& s, const Vec3& p) {
  double best2 = std::numeric_limits<double>::infinity();
  for (const Vec3& q : s.points) best2 = std::min(best2, norm2(p - q));
  return std::sqrt(best2);
}

// ---------------------------------------------------------------- random elements

struct Random {
  std::mt19937_64 rng;
  explicit Random(std::uint64_t seed) : rng(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }
  Vec3 in_cube(double half) { return {uniform(-half, half), uniform(-half, half), uniform(-half, half)}; }
  Vec3 integers(int half) {
    return {double(integer(-half, half)), double(integer(-half, half)), double(integer(-half, half))};
  }
  Vec3 unit() {
    for (;;) {
      const Vec3 d = in_cube(1);
      if (norm2(d) > 0.01 && norm2(d) <= 1) return (1 / norm(d)) * d;
    }
  }
};

// An element's size and position: sizes from 1e-3 to 1e3, up to ten sizes from the origin.
struct Frame {
  double size;
  Vec3 origin;
};

Frame random_frame(Random& r) {
  const double size = std::pow(10.0, r.uniform(-3, 3));
  return {size, r.in_cube(10 * size)};
}

// A dyadic frame, in which integer combinations of the vertices are exact.
Frame dyadic_frame(Random& r) {
  const double size = std::ldexp(1.0, r.integer(-10, 10));
  return {size, size * r.integers(20)};
}

Element make(Shape shape, std::initializer_list<Vec3> vertices) {
  Element e;
  e.shape = shape;
  std::copy(vertices.begin(), vertices.end(), e.v.begin());
  return e;
}
// A rectangle element (a parallelogram) from v0 and its edges e1 = v1 - v0, e2 = v3 - v0;
// v2 as closest_point computes it.
Element parallelogram(const Vec3& v0, const Vec3& e1, const Vec3& e2) {
  const Vec3 v1 = v0 + e1, v3 = v0 + e2;
  return make(Shape::Rectangle, {v0, v1, v1 + (v3 - v0), v3});
}
Vec3 perpendicular(Random& r, const Vec3& d) {
  const Vec3 c = cross(d, r.unit());
  return (1 / norm(c)) * c;
}

Vec3 point_in(Random& r, const Frame& f) { return f.origin + r.in_cube(f.size); }

// A triangle whose third vertex is off the line of the first two by
// 10^[lo, hi] times their distance.
Element thin_triangle(Random& r, const Frame& f, double lo, double hi) {
  const Vec3 a = point_in(r, f), b = point_in(r, f);
  const Vec3 off = std::pow(10.0, r.uniform(lo, hi)) * norm(b - a) * perpendicular(r, b - a);
  return make(Shape::Triangle, {a, b, a + r.uniform(-0.5, 1.5) * (b - a) + off});
}

// A parallelogram whose second edge is off the line of the first by 10^[lo, hi] times its length.
Element thin_parallelogram(Random& r, const Frame& f, double lo, double hi) {
  const Vec3 e1 = r.in_cube(f.size);
  const Vec3 off = std::pow(10.0, r.uniform(lo, hi)) * norm(e1) * perpendicular(r, e1);
  return parallelogram(point_in(r, f), e1, r.uniform(-2, 2) * e1 + off);
}

// Exactly collinear vertices, in a dyadic frame: a, a + d and a + t d in random order.
Element collinear_triangle(Random& r, const Frame& f) {
  const Vec3 a = f.origin + f.size * r.integers(8), d = f.size * r.integers(8);
  const double t[] = {-1, 0.25, 0.5, 0.75, 2};
  Vec3 v[3] = {a, a + d, a + t[r.integer(0, 4)] * d};
  std::shuffle(v, v + 3, r.rng);
  return make(Shape::Triangle, {v[0], v[1], v[2]});
}

// A triangle with two equal vertices: v0 = v1, v1 = v2 or v2 = v0.
Element triangle_with_equal_vertices(Random& r, const Frame& f) {
  const Vec3 a = point_in(r, f), b = point_in(r, f);
  const Vec3 v[3][3] = {{a, a, b}, {a, b, b}, {a, b, a}};
  const Vec3* w = v[r.integer(0, 2)];
  return make(Shape::Triangle, {w[0], w[1], w[2]});
}

struct Family {
  const char* name;
  std::function<Element(Random&, const Frame&)> make;
  bool dyadic = false;  // in a frame where integer combinations of the vertices are exact
};

std::vector<Family> families() {
  using R = Random&;
  using F = const Frame&;
  return {
      {"point", [](R r, F f) { return make(Shape::Point, {point_in(r, f)}); }},
      {"segment",
       [](R r, F f) {
         return make(Shape::Segment, {point_in(r, f), point_in(r, f)});
       }},
      {"very short segment",
       [](R r, F f) {
         const Vec3 a = point_in(r, f);
         return make(Shape::Segment, {a, a + 1e-9 * f.size * r.unit()});
       }},
      {"segment of length zero",
       [](R r, F f) {
         const Vec3 a = point_in(r, f);
         return make(Shape::Segment, {a, a});
       }},
      {"triangle",
       [](R r, F f) {
         return make(Shape::Triangle, {point_in(r, f), point_in(r, f), point_in(r, f)});
       }},
      {"triangle with two equal vertices", triangle_with_equal_vertices},
      {"triangle with three equal vertices",
       [](R r, F f) {
         const Vec3 a = point_in(r, f);
         return make(Shape::Triangle, {a, a, a});
       }},
      {"collinear triangle", collinear_triangle, true},
      {"sliver triangle", [](R r, F f) { return thin_triangle(r, f, -12, -6); }},
      {"narrow triangle",
       [](R r, F f) { return thin_triangle(r, f, -5, -1); }},  // about the solver's threshold
      {"axis-aligned rectangle",
       [](R r, F f) {
         const Vec3 e1{r.uniform(0.1, 2) * f.size, 0, 0}, e2{0, r.uniform(0.1, 2) * f.size, 0};
         return parallelogram(point_in(r, f), e1, e2);
       }},
      {"parallelogram",
       [](R r, F f) { return parallelogram(point_in(r, f), r.in_cube(f.size), r.in_cube(f.size)); }},
      {"thin parallelogram", [](R r, F f) { return thin_parallelogram(r, f, -12, -6); }},
      {"narrow parallelogram", [](R r, F f) { return thin_parallelogram(r, f, -5, -1); }},
      {"flat parallelogram",
       [](R r, F f) {
         const Vec3 e1 = f.size * r.integers(8);
         const double t[] = {-1, 0, 0.5, 2};
         return parallelogram(f.origin, e1, t[r.integer(0, 3)] * e1);
       },
       true},
  };
}

Element random_element(Random& r, const Family& family) {
  return family.make(r, family.dyadic ? dyadic_frame(r) : random_frame(r));
}

// Query points near e: in a box around it, in its plane, or on a vertex.
Vec3 query_near(Random& r, const Element& e) {
  const Box b = element_bounds(e);
  const Vec3 centre = 0.5 * (b.lo + b.hi);
  const double reach = std::max(norm(b.hi - b.lo), 1e-3 * norm(centre));  // also for a point
  switch (r.integer(0, 7)) {
    case 0: return e.v[r.integer(0, vertex_count(e.shape) - 1)];
    case 1:
      if (e.shape == Shape::Triangle || e.shape == Shape::Rectangle) {
        const Vec3 e1 = e.v[1] - e.v[0], e2 = e.v[vertex_count(e.shape) - 1] - e.v[0];
        return e.v[0] + r.uniform(-0.5, 1.5) * e1 + r.uniform(-0.5, 1.5) * e2;
      }
      [[fallthrough]];
    default: return centre + r.in_cube(reach);
  }
}

// How far a closest point on a thin face may be from the exact one: about
// DBL_EPSILON / sin(angle between its edges) from the in-plane coordinates of
// the projection, or the face's width (sin times its size) if the edges are taken instead.
double thin_face_slack(const Element& e) {
  if (e.shape != Shape::Triangle && e.shape != Shape::Rectangle) return 0;
  const Vec3 e1 = e.v[1] - e.v[0], e2 = e.v[vertex_count(e.shape) - 1] - e.v[0];
  const double size = std::max(norm(e1), norm(e2));
  const double sin = norm(cross(e1, e2)) / (norm(e1) * norm(e2));
  if (!(sin > 0)) return 0;  // degenerate: the edges answer exactly
  return 4 * size * std::min(DBL_EPSILON / sin, sin);
}

double scale_of(const Element& e) {
  const Box b = element_bounds(e);
  return std::max({norm(b.lo), norm(b.hi), norm(b.hi - b.lo)});
}

// closest_point on 30 random elements of the family, 40 queries each: the
// point is on the element, no sample of the element is nearer, and its
// distance is the sampled one to within the sampling resolution and the
// exact (wide precision) one to round-off, or what a thin face allows.
void check_against_brute_force(const Family& family, std::uint64_t seed) {
  Random r(seed);
  for (int n = 0; n < 30; ++n) {
    const Element e = random_element(r, family);
    const Sampling s = sample(e);
    const double tol = 1e-12 * scale_of(e);
    for (int k = 0; k < 40; ++k) {
      const Vec3 p = query_near(r, e);
      const Vec3 q = closest_point(e, p);
      const double d = norm(p - q), sampled = min_distance(s, p);
      INFO("element " << n << ", query " << k);
      REQUIRE(is_finite(q));
      CHECK(reference_distance(e, q) <= tol);
      CHECK(d <= sampled + tol);
      CHECK(d >= sampled - s.resolution - tol);
      CHECK(std::abs(d - reference_distance(e, p)) <= tol + thin_face_slack(e));
    }
  }
}

}  // namespace

TEST_CASE("closest_point agrees with brute force on random elements", "[closest]") {
  std::uint64_t seed = 0x7c105e57;
  for (const Family& family : families()) {
    ++seed;
    DYNAMIC_SECTION(family.name) { check_against_brute_force(family, seed); }
  }
}

TEST_CASE("closest_point on simple elements", "[closest]") {
  const Vec3 o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0};
  CHECK(closest_point(make(Shape::Point, {x}), {5, 5, 5}) == x);
  CHECK(closest_point(make(Shape::Segment, {o, x}), {0.25, 3, -4}) == Vec3{0.25, 0, 0});
  CHECK(closest_point(make(Shape::Segment, {o, x}), {-2, 1, 0}) == o);
  CHECK(closest_point(make(Shape::Segment, {x, x}), {-2, 1, 0}) == x);
  const Element unit_square = parallelogram(o, x, y);
  CHECK(closest_point(unit_square, {0.5, 0.25, 2}) == Vec3{0.5, 0.25, 0});
  CHECK(closest_point(unit_square, {2, 0.5, -1}) == Vec3{1, 0.5, 0});
  CHECK(closest_point(unit_square, {2, 3, 1}) == Vec3{1, 1, 0});
  const Element skewed = parallelogram(o, x, Vec3{1, 1, 0});  // v2 = (2, 1, 0)
  CHECK(closest_point(skewed, {0, 1, 0}) == Vec3{0.5, 0.5, 0});
  CHECK(closest_point(skewed, {1.5, 0.75, 1}) == Vec3{1.5, 0.75, 0});
  const Element triangle = make(Shape::Triangle, {o, x, y});
  CHECK(closest_point(triangle, {0.25, 0.25, -3}) == Vec3{0.25, 0.25, 0});
  CHECK(closest_point(triangle, {1, 1, 0}) == Vec3{0.5, 0.5, 0});
  CHECK(closest_point(triangle, {-1, -1, 1}) == o);
  // Degenerate faces answer with the nearest point of their edges (the first gave NaN).
  CHECK(closest_point(make(Shape::Triangle, {o, o, x}), {0.5, 1, 0}) == Vec3{0.5, 0, 0});
  CHECK(closest_point(make(Shape::Triangle, {x, o, 0.5 * x}), {-1, 1, 0}) == o);
  CHECK(closest_point(make(Shape::Triangle, {x, x, x}), {0, 1, 0}) == x);
  CHECK(closest_point(parallelogram(o, x, 2 * x), {-1, 1, 0}) == o);
}

namespace {

// p's nearest point on a well-shaped face is known: a point of the face plus
// a normal offset, a point of an edge plus an outward offset, or a vertex plus
// an offset into its normal cone.
struct KnownCase {
  Vec3 p, nearest;
};

KnownCase known_case(Random& r, const std::vector<Vec3>& v, double size) {
  const std::size_t k = r.integer(0, static_cast<int>(v.size()) - 1);
  const Vec3 &a = v[k], &b = v[(k + 1) % v.size()], &z = v[(k + v.size() - 1) % v.size()];
  const Vec3 n = (1 / norm(cross(b - a, z - a))) * cross(b - a, z - a);
  const Vec3 lift = (r.integer(0, 3) == 0 ? 0.0 : r.uniform(-2, 2) * size) * n;
  const double out = r.uniform(0, 2) * size;
  switch (r.integer(0, 2)) {
    case 0: {  // inside: a convex combination of the vertices
      std::vector<double> w(v.size());
      double sum = 0;
      for (double& wk : w) sum += wk = r.uniform(0, 1);
      Vec3 q;
      for (std::size_t i = 0; i < v.size(); ++i) q += (w[i] / sum) * v[i];
      return {q + lift, q};
    }
    case 1: {  // beyond edge a-b
      const Vec3 q = a + r.uniform(0, 1) * (b - a);
      const Vec3 away = cross(b - a, n);  // outward for a counter-clockwise face about n
      return {q + (out / norm(away)) * away + lift, q};
    }
    default: {  // beyond vertex a
      const Vec3 away = -((1 / norm(b - a)) * (b - a) + (1 / norm(z - a)) * (z - a));
      return {a + (out / norm(away)) * away + lift, a};
    }
  }
}

}  // namespace

TEST_CASE("closest_point finds the known nearest points of well-shaped faces", "[closest]") {
  Random r(0xfacade);
  for (int n = 0; n < 3000; ++n) {
    const Frame f = random_frame(r);
    const Vec3 v0 = f.origin + r.in_cube(f.size), e1 = r.in_cube(f.size), e2 = r.in_cube(f.size);
    if (norm(cross(e1, e2)) < 0.2 * norm(e1) * norm(e2)) continue;
    const bool triangle = n % 2 == 0;
    const Element e = triangle ? make(Shape::Triangle, {v0, v0 + e1, v0 + e2}) : parallelogram(v0, e1, e2);
    std::vector<Vec3> v(e.v.begin(), e.v.begin() + vertex_count(e.shape));
    const KnownCase c = known_case(r, v, f.size);
    INFO("face " << n);
    CHECK(norm(closest_point(e, c.p) - c.nearest) <= 1e-12 * scale_of(e));
  }
}

TEST_CASE("element_bounds is the box of the vertices and holds the closest points", "[closest]") {
  for (const Family& family : families()) {
    INFO("family: " << family.name);
    Random r(0xb0c5);
    for (int n = 0; n < 50; ++n) {
      const Element e = random_element(r, family);
      const Box b = element_bounds(e);
      for (int c = 0; c < 3; ++c) {
        double lo = e.v[0][c], hi = e.v[0][c];
        for (int k = 1; k < vertex_count(e.shape); ++k)
          lo = std::min(lo, e.v[k][c]), hi = std::max(hi, e.v[k][c]);
        CHECK(b.lo[c] == lo);
        CHECK(b.hi[c] == hi);
      }
      const Vec3 slack{1e-15 * scale_of(e), 1e-15 * scale_of(e), 1e-15 * scale_of(e)};
      const Box grown{b.lo - slack, b.hi + slack};
      for (int k = 0; k < 20; ++k) CHECK(grown.contains(closest_point(e, query_near(r, e))));
    }
  }
}

TEST_CASE("face_normal follows the vertex order, or is +z", "[closest]") {
  const Vec3 o{0, 0, 0}, x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};
  CHECK(face_normal(make(Shape::Triangle, {o, x, y})) == z);
  CHECK(face_normal(make(Shape::Triangle, {o, y, x})) == -z);
  CHECK(face_normal(parallelogram(o, z, x)) == y);
  CHECK(face_normal(parallelogram(o, x, z)) == -y);
  CHECK(face_normal(make(Shape::Point, {x})) == z);
  CHECK(face_normal(make(Shape::Segment, {o, x})) == z);
  CHECK(face_normal(make(Shape::Triangle, {o, o, x})) == z);
  CHECK(face_normal(make(Shape::Triangle, {o, x, 2 * x})) == z);
  CHECK(face_normal(parallelogram(o, x, -x)) == z);

  Random r(0x0a11);
  for (int n = 0; n < 1000; ++n) {
    const Frame f = random_frame(r);
    const Vec3 v0 = f.origin + r.in_cube(f.size), e1 = r.in_cube(f.size), e2 = r.in_cube(f.size);
    const double area = norm(cross(e1, e2));
    if (area < 1e-3 * norm(e1) * norm(e2)) continue;
    for (const Element& e : {make(Shape::Triangle, {v0, v0 + e1, v0 + e2}), parallelogram(v0, e1, e2)}) {
      const Vec3 u = face_normal(e);
      CHECK(std::abs(norm(u) - 1) <= 4 * DBL_EPSILON);
      CHECK(std::abs(dot(u, e1)) <= 1e-12 * norm(e1) * norm(e2) / area * norm(e1));
      CHECK(std::abs(dot(u, e2)) <= 1e-12 * norm(e1) * norm(e2) / area * norm(e2));
      CHECK(dot(u, cross(e1, e2)) > 0);
    }
  }
}
