// Mesh elements: point, segment, triangle, rectangle, each with a radius
// (docs/physics.md section 1). Rigid, of infinite mass; static unless their group moves.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "solver/quat.hpp"
#include "solver/vec3.hpp"

namespace tinydem {

enum class Shape : std::uint8_t { Point = 1, Segment = 2, Triangle = 3, Rectangle = 4 };

// Number of vertices of a shape (1..4).
constexpr int vertex_count(Shape s) { return static_cast<int>(s); }

struct Element {
  Shape shape = Shape::Point;
  std::array<Vec3, 4> v{};  // the first vertex_count(shape) are used; rectangle: v0..v3 cyclic, v2 = v1 + v3 - v0
  double radius = 0;        // R_e >= 0 rounds the element
  int group = 0;            // index into Mesh::groups
};

// A set of elements that move together as a rigid body (a gate, a paddle).
struct MeshGroup {
  Vec3 centre;          // the point the angular velocity turns about
  Vec3 velocity;        // of the centre, m/s
  Vec3 angular_velocity;  // rad/s, world frame
  bool active = true;   // removed groups take no part in contacts
  // Which side of its faces particles belong on: 0 both (a thin sheet);
  // +1 the side the face normals point to, -1 the other (a container's
  // walls). A centre pushed through a one-sided face is pushed back out.
  std::int8_t sides = 0;
  // What the group is made of (docs/physics.md section 4.4): 0 the wall
  // material (WorldConfig::wall), m + 1 the particle material m
  // (WorldConfig::materials[m]).
  std::uint8_t material = 0;
};

// Velocity of the group's surface at point c (a rigid motion).
inline Vec3 surface_velocity(const MeshGroup& g, const Vec3& c) {
  return g.velocity + cross(g.angular_velocity, c - g.centre);
}

struct Mesh {
  std::vector<Element> elements;
  std::vector<MeshGroup> groups;
};

// The point of the element's core (without radius) closest to p.
Vec3 closest_point(const Element& e, const Vec3& p);
Vec3 closest_point_on_segment(const Vec3& p, const Vec3& a, const Vec3& b);
Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);
// Parallelogram v0 + s (v1 - v0) + t (v3 - v0), s, t in [0, 1].
Vec3 closest_point_on_rectangle(const Vec3& p, const Vec3& v0, const Vec3& v1, const Vec3& v3);

// Axis-aligned bounds of the element's core, not grown by the radius.
Box element_bounds(const Element& e);
// The unit normal of a triangle or rectangle (right-hand rule on the vertex
// order); +z for points and segments, or a degenerate face.
Vec3 face_normal(const Element& e);

}  // namespace tinydem
