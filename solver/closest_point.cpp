// Closest points on the mesh primitives (spec section 3).
#include <algorithm>
#include <initializer_list>

#include "mesh.hpp"

namespace tinydem {

Vec3 closest_point_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = norm2(ab);
  if (len2 == 0.0) return a;
  const double s = std::clamp(dot(p - a, ab) / len2, 0.0, 1.0);
  return a + s * ab;
}

namespace {

// The nearest to p of the candidates (the first of equally near ones).
Vec3 nearest(const Vec3& p, std::initializer_list<Vec3> candidates) {
  const Vec3* best = candidates.begin();
  for (const Vec3& q : candidates)
    if (norm2(p - q) < norm2(p - *best)) best = &q;
  return *best;
}

// A face whose edges make an angle with sin^2 below this is thin: the in-plane
// coordinates of a projection onto it carry relative errors of about
// DBL_EPSILON / sin, so there the projection is kept only if it beats the edges.
constexpr double kThinFace = 1e-6;

// The point of the face a + s e1 + t e2 closest to p: the projection of p when
// it falls inside (s, t >= 0, and s + t <= 1 for a triangle or s, t <= 1 for a
// parallelogram), else nearest_edge_point(), which also answers for a
// degenerate face (collinear or coincident vertices).
template <class NearestEdgePoint>
Vec3 closest_point_on_face(const Vec3& p, const Vec3& a, const Vec3& e1, const Vec3& e2, bool triangle,
                           const NearestEdgePoint& nearest_edge_point) {
  const Vec3 n = cross(e1, e2), d = p - a;
  const double n2 = norm2(n);
  // p - a = s e1 + t e2 + r n by Cramer's rule; s, t are NaN or infinite for a
  // degenerate face, which then counts as outside.
  const double s = dot(cross(d, e2), n) / n2, t = dot(cross(e1, d), n) / n2;
  const bool inside = s >= 0 && t >= 0 && (triangle ? s + t <= 1 : s <= 1 && t <= 1);
  if (!inside) return nearest_edge_point();
  const Vec3 q = a + s * e1 + t * e2;
  if (n2 >= kThinFace * norm2(e1) * norm2(e2)) return q;
  return nearest(p, {nearest_edge_point(), q});
}

}  // namespace

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  return closest_point_on_face(p, a, b - a, c - a, true, [&] {
    return nearest(p, {closest_point_on_segment(p, a, b), closest_point_on_segment(p, b, c),
                       closest_point_on_segment(p, c, a)});
  });
}

Vec3 closest_point_on_rectangle(const Vec3& p, const Vec3& v0, const Vec3& v1, const Vec3& v3) {
  const Vec3 v2 = v1 + (v3 - v0);
  return closest_point_on_face(p, v0, v1 - v0, v3 - v0, false, [&] {
    return nearest(p, {closest_point_on_segment(p, v0, v1), closest_point_on_segment(p, v1, v2),
                       closest_point_on_segment(p, v2, v3), closest_point_on_segment(p, v3, v0)});
  });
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
