// Closest points on the mesh primitives (docs/physics.md section 3).
#include <algorithm>
#include <initializer_list>
#include <limits>

#include "solver/mesh.hpp"

namespace tinydem {

Vec3 closest_point_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = norm2(ab);
  if (len2 == 0.0) return a;
  const double s = std::clamp(dot(p - a, ab) / len2, 0.0, 1.0);
  return a + s * ab;
}

namespace {

// A face whose edges make an angle with sin^2 below this is thin: the in-plane
// coordinates of a projection onto it carry relative errors of about
// DBL_EPSILON / sin, so there they only propose a point that must beat the edges.
constexpr double kThinFace = 1e-6;

// The coordinates (s, t) of p's projection onto the plane a + s e1 + t e2, by
// Cramer's rule on p - a = s e1 + t e2 + r n. For a degenerate face (collinear
// or coincident vertices) they are NaN or infinite, and thin is true.
struct FaceCoordinates {
  double s, t;
  bool thin;
};

FaceCoordinates face_coordinates(const Vec3& p, const Vec3& a, const Vec3& e1, const Vec3& e2) {
  const Vec3 n = cross(e1, e2), d = p - a;
  const double n2 = norm2(n);
  return {dot(cross(d, e2), n) / n2, dot(cross(e1, d), n) / n2, !(n2 > kThinFace * norm2(e1) * norm2(e2))};
}

// An edge of a face, and whether p's projection lies beyond its line.
struct Edge {
  const Vec3 &from, &to;
  bool beyond;
};

// The point of a convex face closest to p, given q, the projection of p onto
// its plane: q when it is inside, else the nearest point of the edges that p
// lies beyond (the answer is on one of them). On a thin face q and the flags
// are unreliable: all edges are tried there, and q, if inside, only wins when
// it is nearer.
Vec3 face_or_edge_point(const Vec3& p, const Vec3& q, bool inside, bool thin, std::initializer_list<Edge> edges) {
  if (inside && !thin) return q;
  Vec3 best = q;
  double best2 = inside ? norm2(p - q) : std::numeric_limits<double>::infinity();
  for (const Edge& e : edges) {
    if (!thin && !e.beyond) continue;
    const Vec3 c = closest_point_on_segment(p, e.from, e.to);
    if (norm2(p - c) < best2) best = c, best2 = norm2(p - c);
  }
  return best;
}

}  // namespace

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const FaceCoordinates f = face_coordinates(p, a, b - a, c - a);
  const double u = 1 - f.s - f.t;  // the weight of a
  const bool inside = f.s >= 0 && f.t >= 0 && u >= 0;
  return face_or_edge_point(p, a + f.s * (b - a) + f.t * (c - a), inside, f.thin,
                            {{a, b, f.t < 0}, {b, c, u < 0}, {c, a, f.s < 0}});
}

Vec3 closest_point_on_rectangle(const Vec3& p, const Vec3& v0, const Vec3& v1, const Vec3& v3) {
  const Vec3 e1 = v1 - v0, e2 = v3 - v0, v2 = v1 + e2;
  const FaceCoordinates f = face_coordinates(p, v0, e1, e2);
  const bool inside = f.s >= 0 && f.s <= 1 && f.t >= 0 && f.t <= 1;
  return face_or_edge_point(p, v0 + f.s * e1 + f.t * e2, inside, f.thin,
                            {{v0, v1, f.t < 0}, {v1, v2, f.s > 1}, {v2, v3, f.t > 1}, {v3, v0, f.s < 0}});
}

Vec3 closest_point(const Element& e, const Vec3& p) {
  switch (e.shape) {
    case Shape::Point: return e.v[0];
    case Shape::Segment: return closest_point_on_segment(p, e.v[0], e.v[1]);
    case Shape::Triangle: return closest_point_on_triangle(p, e.v[0], e.v[1], e.v[2]);
    case Shape::Rectangle: return closest_point_on_rectangle(p, e.v[0], e.v[1], e.v[3]);
  }
  return e.v[0];
}

Box element_bounds(const Element& e) {
  Box b{e.v[0], e.v[0]};
  for (int k = 1; k < vertex_count(e.shape); ++k)
    for (int c = 0; c < 3; ++c) {
      b.lo[c] = std::min(b.lo[c], e.v[k][c]);
      b.hi[c] = std::max(b.hi[c], e.v[k][c]);
    }
  return b;
}

Vec3 face_normal(const Element& e) {
  if (e.shape == Shape::Triangle || e.shape == Shape::Rectangle) {
    const Vec3 c = cross(e.v[1] - e.v[0], e.v[2] - e.v[0]);
    const double l = norm(c);
    if (l > 0) return (1.0 / l) * c;
  }
  return {0, 0, 1};
}

}  // namespace tinydem
