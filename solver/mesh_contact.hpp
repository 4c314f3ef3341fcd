// One particle's contacts with the mesh, resolved before any force: a sphere
// on a triangulated floor touches the face under it and, at the same time,
// the borders of the faces around it (their closest points lie on edges and
// vertices). Counting those too is the "ghost collision" of small DEM codes:
// a kick at every seam.
//
// The rule: a touch is real only where its point is a local minimum of the
// distance to the whole surface. The point c of element A is not, when
// another element B of the surface contains c but has a closer point of its
// own (B is convex: from c there is a way down inside B). Touches that share
// one point (a vertex seen from each face around it) are kept once. Edge and
// vertex contacts on a ridge, in a corner or on a rail stay: there every
// element through the point has that point as its own closest.
//
// The springs of a touch belong to the surface, not to the element that
// happens to hold it: a ghost beside the touch that covers it (an element
// the touch can pass on to, flat or falling away from its tangent plane)
// carries a copy of that touch's springs, written after the law. When the
// sphere crosses onto it, the element that takes the touch over already
// holds the springs, so the step and the energy between steps are those of
// one face.
#pragma once
#include <cstdint>
#include <vector>

#include "solver/contact.hpp"
#include "solver/mesh.hpp"
#include "solver/pair_list.hpp"
#include "solver/particles.hpp"

namespace tinydem {

struct MeshTouch {
  std::uint32_t k = 0;  // entry in the particle's mesh pair list
  std::uint32_t e = 0;  // element
  Vec3 c;               // closest point on the element's core
  ContactGeometry g;
  int covered_by = -1;  // a ghost: the touch that stands for it
};

// The distance to a face's plane bounds the distance to the face: by how
// much the sphere (x, R) is beyond reach of that plane, with a margin that
// dwarfs round-off. Where it is positive, mesh_touch would say no. face_n:
// the face's unit normal (zero for points and segments, which are then never
// far by this test).
inline double plane_margin(const Vec3& x, double R, const Element& e, const Vec3& face_n) {
  return std::fabs(dot(x - e.v[0], face_n)) - 1.000001 * (R + e.radius);
}
inline bool plane_far(const Vec3& x, double R, const Element& e, const Vec3& face_n) {
  return plane_margin(x, R, e, face_n) > 0;
}

// Geometry of particle (x, R, inverse mass inv_m) against element e, a wall
// (docs/physics.md section 3); false when they do not touch.
inline bool mesh_touch(const Vec3& x, double R, double inv_m, const Element& e, MeshTouch& t) {
  t.c = closest_point(e, x);
  const Vec3 d = x - t.c;
  const double reach = R + e.radius, dist2 = norm2(d);
  if (dist2 >= reach * reach) return false;
  // The face normal stands in for n only at dist = 0: not computed otherwise.
  const Vec3 n_coincident = dist2 > 0 ? Vec3{0, 0, 1} : face_normal(e);
  t.g = contact_geometry<Partner::Wall>(d, dist2, R, e.radius, inv_m, 0.0, n_coincident);
  return true;
}

// A face of a one-sided group (MeshGroup::sides), n_side its normal towards
// the particles' side: a centre pushed through the face, behind its plane
// but over the face, has the face's projection as its closest point and
// would get the normal pointing out of the container. It is pushed back
// along n_side instead, by the overlap measured from the plane. Edge and
// vertex touches keep their geometry.
inline void one_sided_geometry(const Vec3& x, double R, double R_e, const Vec3& n_side, MeshTouch& t) {
  const Vec3 d = x - t.c;
  const double s = dot(d, n_side);
  if (s >= 0 || norm2(d - s * n_side) > 1e-18 * R * R) return;  // its own side, or a border touch
  t.g.n = n_side;
  t.g.delta = R + R_e - s;
  t.g.r_i = std::max(0.0, R - 0.5 * t.g.delta);
  t.g.r_j = std::max(0.0, R_e - 0.5 * t.g.delta);
  t.g.R_roll = std::max(0.0, t.g.r_i);  // a wall's R_roll is r_i (docs/physics.md section 3)
}

// Sets covered_by on the ghosts among t[0..n) and returns how many touches
// are kept. Elements form one surface when they share a group and a radius;
// tol is the distance under which two points are one.
inline int resolve_ghost_touches(MeshTouch* t, int n, const Mesh& mesh, double tol) {
  int kept = n;
  const double tol2 = tol * tol;
  for (int a = 0; a < n; ++a) {
    const Element& ea = mesh.elements[t[a].e];
    for (int b = 0; b < n && t[a].covered_by < 0; ++b) {
      if (b == a) continue;
      const Element& eb = mesh.elements[t[b].e];
      if (eb.group != ea.group || eb.radius != ea.radius) continue;
      const bool same_point = norm2(t[a].c - t[b].c) <= tol2;
      const bool ghost = same_point ? (b < a && t[b].covered_by < 0)  // keep the first of equal touches
                                    : norm2(t[a].c - closest_point(eb, t[a].c)) <= tol2;  // B holds c, B is closer
      if (ghost) {
        t[a].covered_by = b;
        --kept;
      }
    }
  }
  return kept;
}

// The kept touch that a ghost's springs pass to.
inline int covering_touch(const MeshTouch* t, int a) {
  for (int guard = 0; t[a].covered_by >= 0 && guard < 64; ++guard) a = t[a].covered_by;
  return a;
}

// Whether ghost element e can take over the touch t that covers it: no part
// of e rises above t's tangent plane (by more than tol). Then e can never be
// a contact of its own beside t, only t's successor (a seam on a flat
// floor, a ridge); an element that rises (a crease, a corner) may become a
// second contact, which starts with empty springs.
inline bool can_take_over(const Element& e, const MeshTouch& t, double tol) {
  bool below = true;
  for (int v = 0; v < vertex_count(e.shape); ++v) below &= dot(e.v[v] - t.c, t.g.n) <= tol;
  return below;
}

// Spring history of mesh pair `from` copied into mesh pair `to`.
template <class EffectSet>
inline void copy_springs(PairList& mesh_pairs, std::uint32_t from, std::uint32_t to) {
  if constexpr (EffectSet::sliding) mesh_pairs.u_s[to] = mesh_pairs.u_s[from];
  if constexpr (EffectSet::rolling) mesh_pairs.u_r[to] = mesh_pairs.u_r[from];
  if constexpr (EffectSet::twisting) mesh_pairs.u_t[to] = mesh_pairs.u_t[from];
}

// Particle i against the mesh: every candidate's geometry first, ghost
// touches dropped (their springs passed on to the touch that covers them
// when that one's are empty), then law(touch) on each kept touch, in order,
// then copy(ghost, keep) for each ghost that can take over the touch
// covering it: the caller copies keep's springs, as the law left them, into
// ghost's (copy_springs). The other ghosts' springs are erased.
// face_n: each element's unit face normal (zero for points and segments).
template <class EffectSet, class Law, class Copy>
inline void for_each_mesh_touch(std::size_t i, const Particles& p, const Mesh& mesh, const std::vector<Vec3>& face_n,
                                PairList& mesh_pairs, Law&& law, Copy&& copy) {
  constexpr int kMaxTouches = 32;
  union Storage {  // left uninitialised: the touches are filled as found
    MeshTouch t;
    Storage() {}
  } storage[kMaxTouches];
  MeshTouch* const touch = &storage[0].t;
  static_assert(sizeof(Storage) == sizeof(MeshTouch));
  int n = 0;
  const Vec3 x_i = p.x[i];
  const double R_i = p.R[i];
  for (std::uint32_t k = mesh_pairs.start[i]; k < mesh_pairs.start[i + 1]; ++k) {
    const std::uint32_t e = mesh_pairs.other[k];
    const Element& el = mesh.elements[e];
    const bool far = plane_far(x_i, R_i, el, face_n[e]);
    MeshTouch& t = touch[n < kMaxTouches ? n : kMaxTouches - 1];
    if (far || n == kMaxTouches || !mesh_touch(x_i, R_i, p.inv_m[i], el, t)) {
      mesh_pairs.erase_history(k);  // no contact (or beyond the touches one sphere can have)
      continue;
    }
    if (const int sides = mesh.groups[el.group].sides; sides != 0 && norm2(face_n[e]) > 0)
      one_sided_geometry(x_i, R_i, el.radius, double(sides) * face_n[e], t);
    t.k = k;
    t.e = e;
    t.covered_by = -1;
    ++n;
  }
  if (n == 0) return;
  const double tol = 1e-9 * R_i;
  if (n > 1) resolve_ghost_touches(touch, n, mesh, tol);
  constexpr bool kSprings = EffectSet::sliding || EffectSet::rolling || EffectSet::twisting;
  int carry[kMaxTouches];  // per ghost: the touch whose springs it copies, or -1
  bool copies = false;
  for (int a = 0; a < n; ++a) {
    carry[a] = -1;
    const MeshTouch& t = touch[a];
    if (t.covered_by < 0) continue;
    const int c = covering_touch(touch, a);
    const std::uint32_t keep = touch[c].k;
    if constexpr (EffectSet::sliding)
      if (norm2(mesh_pairs.u_s[keep]) == 0) mesh_pairs.u_s[keep] = mesh_pairs.u_s[t.k];
    if constexpr (EffectSet::rolling)
      if (norm2(mesh_pairs.u_r[keep]) == 0) mesh_pairs.u_r[keep] = mesh_pairs.u_r[t.k];
    if constexpr (EffectSet::twisting)
      if (mesh_pairs.u_t[keep] == 0) mesh_pairs.u_t[keep] = mesh_pairs.u_t[t.k];
    if (kSprings && can_take_over(mesh.elements[t.e], touch[c], tol)) {
      carry[a] = c;
      copies = true;
    } else {
      mesh_pairs.erase_history(t.k);
    }
  }
  for (int a = 0; a < n; ++a)
    if (touch[a].covered_by < 0) law(touch[a]);
  if (copies)
    for (int a = 0; a < n; ++a)
      if (carry[a] >= 0) copy(touch[a].k, touch[carry[a]].k);
}

// The same where law advances the springs in mesh_pairs itself: the ghosts
// get their copies straight after.
template <class EffectSet, class Law>
inline void for_each_mesh_touch(std::size_t i, const Particles& p, const Mesh& mesh, const std::vector<Vec3>& face_n,
                                PairList& mesh_pairs, Law&& law) {
  for_each_mesh_touch<EffectSet>(i, p, mesh, face_n, mesh_pairs, law, [&](std::uint32_t ghost, std::uint32_t keep) {
    copy_springs<EffectSet>(mesh_pairs, keep, ghost);
  });
}

}  // namespace tinydem
