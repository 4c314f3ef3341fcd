// check_mesh: the one translation unit that includes CGAL (its headers are
// slow to compile and its CMake target adds -frounding-math, so it stays here).
// CGAL finds the candidate face pairs (box intersection) and decides with
// exact predicates whether two triangles meet in more than the vertices and
// edges they share; the rest is plain double arithmetic.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <map>
#include <set>
#include <tuple>
#include <vector>
#include <utility>

#include "scenes/mesh/check.hpp"

namespace tinydem {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;

// A triangle or rectangle whose smallest height is below this fraction of its
// longest side is degenerate (float-rounded collinear vertices give ~1e-7).
constexpr double kFlat = 1e-6;

std::string num(double x) {
  char s[32];
  std::snprintf(s, sizeof s, "%.4g", x);
  return s;
}

// A vertex closer than this fraction of the mesh's bounding-box diagonal to
// one before it is that vertex: the same corner computed two ways (v2 of a
// rectangle as v1 + v3 - v0, say) differs in the last bits.
constexpr double kMerge = 1e-9;

// Vertices merged within a tolerance, so that faces sharing an edge share two
// vertex ids; a merged vertex keeps the coordinates it first came with.
class Vertices {
 public:
  explicit Vertices(const Box& bounds) : lo_(bounds.lo), tol_(kMerge * norm(bounds.hi - bounds.lo)) {
    if (!std::isfinite(tol_)) tol_ = 0;  // coordinates near the largest double: merge only equal points
  }

  std::size_t id(const Vec3& p) {
    const std::array<long long, 3> c = cell(p);
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (it == cells_.end()) continue;
          for (std::size_t k : it->second)
            if (norm(points_[k] - p) <= tol_) return k;
        }
    cells_[c].push_back(points_.size());
    points_.push_back(p);
    return points_.size() - 1;
  }
  const Vec3& operator[](std::size_t k) const { return points_[k]; }

 private:
  // Cells of side tol (at least the smallest double step); within the bounds,
  // so that the indices stay below about 1 / kMerge.
  std::array<long long, 3> cell(const Vec3& p) const {
    std::array<long long, 3> c{};
    for (int k = 0; k < 3; ++k) c[k] = tol_ > 0 ? static_cast<long long>(std::floor((p[k] - lo_[k]) / tol_)) : 0;
    return c;
  }
  Vec3 lo_;
  double tol_;
  std::map<std::array<long long, 3>, std::vector<std::size_t>> cells_;
  std::vector<Vec3> points_;
};

// A non-degenerate triangle or rectangle of one group, by vertex ids in order.
struct Face {
  std::size_t element;
  int n;  // 3 or 4
  std::array<std::size_t, 4> v;
};

void add(std::vector<MeshProblem>& list, const char* kind, std::size_t e, const std::string& what,
         std::size_t other = SIZE_MAX) {
  list.push_back({kind, e, other == SIZE_MAX ? e : other, what});
}

// Why the element's core is degenerate, or "" when it is not.
std::string degeneracy(const Element& e) {
  const Vec3* v = e.v.data();
  switch (e.shape) {
    case Shape::Point:
      return "";
    case Shape::Segment: {
      const double scale = std::max({std::fabs(v[0].x), std::fabs(v[0].y), std::fabs(v[0].z), std::fabs(v[1].x),
                                     std::fabs(v[1].y), std::fabs(v[1].z)});
      return norm(v[1] - v[0]) <= 1e-12 * scale || v[1] == v[0] ? "zero length (the two vertices coincide)" : "";
    }
    case Shape::Triangle: {
      const double L = std::max({norm(v[1] - v[0]), norm(v[2] - v[1]), norm(v[0] - v[2])});
      const double height = L > 0 ? norm(cross(v[1] - v[0], v[2] - v[0])) / L : 0;
      if (L == 0) return "zero area (the three vertices coincide)";
      if (height <= kFlat * L)
        return "zero area (collinear or coincident vertices): height " + num(height) + " m against the longest side " +
               num(L) + " m";
      return "";
    }
    case Shape::Rectangle: {
      const double size = std::max(norm(v[2] - v[0]), norm(v[3] - v[1]));
      if (norm(v[0] + v[2] - v[1] - v[3]) > 1e-6 * size)
        return "the 4 vertices are not a parallelogram in cyclic order (v0 + v2 = v1 + v3)";
      const Vec3 a = v[1] - v[0], b = v[3] - v[0];
      const double L = std::max(norm(a), norm(b));
      const double height = L > 0 ? norm(cross(a, b)) / L : 0;
      if (L == 0) return "zero area (the four vertices coincide)";
      if (height <= kFlat * L)
        return "zero area (parallel sides or coincident vertices): height " + num(height) +
               " m against the longer side " + num(L) + " m";
      return "";
    }
  }
  return "";
}

// --- self-intersections (CGAL) ---

struct Tri {
  std::size_t element;
  std::array<std::size_t, 3> v;
};

Point point(const Vec3& p) { return Point(p.x, p.y, p.z); }

// Whether two triangles of a soup meet in more than the vertices and the edge
// they share (the test of CGAL's PMP::self_intersections on a mesh).
bool triangles_cross(const Vertices& pts, const Tri& a, const Tri& b) {
  int shared = 0, ia = -1, ib = -1;  // ia, ib: a shared vertex's position in a and in b
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (a.v[i] == b.v[j]) ++shared, ia = i, ib = j;
  auto P = [&](const Tri& t, int i) { return point(pts[t.v[(i % 3 + 3) % 3]]); };
  if (shared == 3) return true;  // the same triangle twice
  if (shared == 2) {
    // With the shared edge (p, q) and the third vertices r of a and s of b:
    // they overlap only when coplanar with r and s on the same side of pq.
    int ra = 0, sb = 0;
    for (int i = 0; i < 3; ++i) {
      if (a.v[i] != b.v[0] && a.v[i] != b.v[1] && a.v[i] != b.v[2]) ra = i;
      if (b.v[i] != a.v[0] && b.v[i] != a.v[1] && b.v[i] != a.v[2]) sb = i;
    }
    const Point p = P(a, ra + 1), q = P(a, ra + 2), r = P(a, ra), s = P(b, sb);
    return CGAL::coplanar(p, q, r, s) && CGAL::coplanar_orientation(p, q, r, s) == CGAL::POSITIVE;
  }
  const K::Triangle_3 ta(P(a, 0), P(a, 1), P(a, 2)), tb(P(b, 0), P(b, 1), P(b, 2));
  if (shared == 1)  // they cross only if the edge opposite the shared vertex of one meets the other
    return CGAL::do_intersect(ta, K::Segment_3(P(b, ib + 1), P(b, ib + 2))) ||
           CGAL::do_intersect(tb, K::Segment_3(P(a, ia + 1), P(a, ia + 2)));
  return CGAL::do_intersect(ta, tb);
}

// Pairs of elements (first < second) of one group whose faces cross, or
// coincide (a face repeated, with the same vertices). Their number is counted
// in full, but only the kMaxSelfIntersectionsListed first (by element index)
// are kept, and the search stops after a budget of candidate pairs (faces
// whose bounding boxes overlap: linear in the faces of any sane mesh, the
// square of them for a pile of faces on top of each other): memory and time
// stay bounded whatever the mesh.
struct Crossings {
  std::set<std::tuple<std::size_t, std::size_t, bool>> kept;  // the first kMaxSelfIntersectionsListed; true: coincide
  std::size_t count = 0;                               // all found
  std::size_t candidates = 0;                          // box pairs examined
  bool stopped = false;                                // the budget ran out: count is a lower bound

  void add(std::size_t a, std::size_t b, bool coincide = false) {
    ++count;
    kept.insert({std::min(a, b), std::max(a, b), coincide});
    if (kept.size() > kMaxSelfIntersectionsListed) kept.erase(std::prev(kept.end()));
  }
};

struct BudgetSpent {};  // thrown out of CGAL's box intersection to stop it

Crossings crossing_elements(const Vertices& pts, const std::vector<Face>& faces, std::size_t budget) {
  Crossings out;
  // A face with the same vertices as one before it is a duplicate: reported
  // against its first copy, and left out of the search (a thousand copies of
  // a face would otherwise make half a million pairs).
  std::map<std::array<std::size_t, 5>, std::size_t> seen;  // n, sorted vertex ids -> first face's element
  std::vector<bool> duplicate(faces.size(), false);
  for (std::size_t k = 0; k < faces.size(); ++k) {
    const Face& f = faces[k];
    std::array<std::size_t, 5> key{static_cast<std::size_t>(f.n), f.v[0], f.v[1], f.v[2], f.n == 4 ? f.v[3] : 0};
    std::sort(key.begin() + 1, key.begin() + 1 + f.n);
    const auto [it, fresh] = seen.emplace(key, f.element);
    if (!fresh) {
      duplicate[k] = true;
      out.add(it->second, f.element, true);
    }
  }
  std::vector<Tri> tris;
  std::vector<std::array<std::size_t, 2>> tris_of;  // per tri: the tris of its element (SIZE_MAX: none)
  auto add_tri = [&](std::size_t element, std::size_t a, std::size_t b, std::size_t c) {
    // Merged vertices may make a near-degenerate face collinear; CGAL's triangle tests expect none.
    if (!CGAL::collinear(point(pts[a]), point(pts[b]), point(pts[c]))) tris.push_back({element, {a, b, c}});
  };
  for (std::size_t k = 0; k < faces.size(); ++k) {
    if (duplicate[k]) continue;
    const Face& f = faces[k];
    const std::size_t first = tris.size();
    add_tri(f.element, f.v[0], f.v[1], f.v[2]);
    if (f.n == 4) add_tri(f.element, f.v[0], f.v[2], f.v[3]);
    const std::array<std::size_t, 2> own{first < tris.size() ? first : SIZE_MAX,
                                         first + 1 < tris.size() ? first + 1 : SIZE_MAX};
    tris_of.resize(tris.size(), own);
  }
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
  std::vector<Box> boxes;
  for (std::size_t k = 0; k < tris.size(); ++k) {
    CGAL::Bbox_3 b;
    for (std::size_t v : tris[k].v) b += point(pts[v]).bbox();
    boxes.emplace_back(b, k);
  }
  try {
    CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& x, const Box& y) {
      if (++out.candidates > budget) throw BudgetSpent{};
      std::size_t i = x.info(), j = y.info();
      const Tri &a = tris[i], &b = tris[j];
      if (a.element == b.element || !triangles_cross(pts, a, b)) return;
      // Two rectangles (two triangles each) may cross in up to four pairs of
      // triangles: the pair of elements counts at the first of them that crosses.
      if (a.element > b.element) std::swap(i, j);
      for (std::size_t i2 : tris_of[i])
        for (std::size_t j2 : tris_of[j]) {
          if (i2 == SIZE_MAX || j2 == SIZE_MAX) continue;
          if (std::make_pair(i2, j2) >= std::make_pair(i, j)) continue;
          if (triangles_cross(pts, tris[i2], tris[j2])) return;
        }
      out.add(a.element, b.element);
    });
  } catch (const BudgetSpent&) {
    out.stopped = true;
  }
  return out;
}

// --- orientation ---

struct EdgeUse {
  std::size_t face;  // index into the group's faces
  bool forward;      // traversed from the smaller vertex id to the larger
};

double signed_volume(const Vertices& pts, const Face& f) {  // of the cone from the origin, m^3
  double v = 0;
  for (int k = 1; k + 1 < f.n; ++k) v += dot(pts[f.v[0]], cross(pts[f.v[k]], pts[f.v[k + 1]])) / 6;
  return v;
}

void check_orientation(const Vertices& pts, const std::vector<Face>& faces, GroupSummary& g, MeshReport& report) {
  std::map<std::pair<std::size_t, std::size_t>, std::vector<EdgeUse>> edges;
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int k = 0; k < faces[f].n; ++k) {
      const std::size_t a = faces[f].v[k], b = faces[f].v[(k + 1) % faces[f].n];
      edges[std::minmax(a, b)].push_back({f, a < b});
    }
  // Neighbours across edges of exactly two faces; same = the edge runs the same way in both.
  std::vector<std::vector<std::pair<std::size_t, bool>>> next(faces.size());
  std::vector<bool> on_boundary(faces.size(), false);
  for (const auto& [edge, uses] : edges) {
    if (uses.size() == 2) {
      const bool same = uses[0].forward == uses[1].forward;
      next[uses[0].face].push_back({uses[1].face, same});
      next[uses[1].face].push_back({uses[0].face, same});
      if (same) g.consistent = false;
    } else {
      for (const EdgeUse& u : uses) on_boundary[u.face] = true;
      if (uses.size() == 1) ++g.boundary_edges;
      else {
        ++g.non_manifold_edges;
        add(report.warnings, "non_manifold", faces[uses[0].face].element,
            "an edge shared by " + std::to_string(uses.size()) + " faces (at " + num(pts[edge.first].x) + ", " +
                num(pts[edge.first].y) + ", " + num(pts[edge.first].z) + ")");
      }
    }
  }
  g.closed = !faces.empty() && g.boundary_edges == 0 && g.non_manifold_edges == 0;

  // Each component: flip[f] says whether f must turn to agree with its first face.
  std::vector<int> flip(faces.size(), -1);
  for (std::size_t seed = 0; seed < faces.size(); ++seed) {
    if (flip[seed] >= 0) continue;
    ++g.components;
    std::vector<std::size_t> component{seed};
    flip[seed] = 0;
    bool orientable = true, closed = true;
    std::size_t conflict = seed;
    for (std::size_t k = 0; k < component.size(); ++k) {
      const std::size_t f = component[k];
      closed = closed && !on_boundary[f];
      for (const auto& [h, same] : next[f]) {
        const int want = flip[f] ^ (same ? 1 : 0);
        if (flip[h] < 0) flip[h] = want, component.push_back(h);
        else if (flip[h] != want && orientable) orientable = false, conflict = h;
      }
    }
    std::vector<MeshProblem>& list = closed ? report.errors : report.warnings;
    const std::string surface = closed ? "a closed surface" : "an open surface";
    if (!orientable) {
      add(list, "orientation", faces[conflict].element,
          "on " + surface + " that cannot be oriented (like a Moebius band): no orientation of its faces " +
              "agrees across every edge");
      continue;
    }
    std::size_t flipped = 0;
    for (std::size_t f : component) flipped += flip[f];
    const int minority = 2 * flipped <= component.size() ? 1 : 0;  // a tie blames the faces unlike the first
    for (std::size_t f : component)
      if (flip[f] == minority)
        add(list, "orientation", faces[f].element,
            "flipped against its neighbours on " + surface + " (its shared edges run the same way as theirs)");
    if (closed)
      for (std::size_t f : component) g.volume += (flip[f] == minority ? -1 : 1) * signed_volume(pts, faces[f]);
  }
}

}  // namespace

MeshReport check_mesh(const std::vector<Element>& elements, std::size_t group_count, const MeshCheckOptions& options) {
  MeshReport r;
  r.groups = group_count;
  r.group.resize(group_count);
  auto finite = [](const Element& e) {
    bool ok = true;
    for (int k = 0; k < vertex_count(e.shape); ++k) ok = ok && is_finite(e.v[k]);
    return ok;
  };
  bool any = false;
  for (const Element& e : elements)
    if (finite(e))
      for (int k = 0; k < vertex_count(e.shape); ++k) {
        if (!any) r.bounds = {e.v[k], e.v[k]}, any = true;
        for (int c = 0; c < 3; ++c)
          r.bounds.lo[c] = std::min(r.bounds.lo[c], e.v[k][c]), r.bounds.hi[c] = std::max(r.bounds.hi[c], e.v[k][c]);
      }

  Vertices pts(r.bounds);
  std::vector<std::vector<Face>> faces(group_count);
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const Element& e = elements[i];
    const int n = vertex_count(e.shape);
    switch (e.shape) {
      case Shape::Point: ++r.points; break;
      case Shape::Segment: ++r.segments; break;
      case Shape::Triangle: ++r.triangles; break;
      case Shape::Rectangle: ++r.rectangles; break;
    }
    if (!finite(e)) {
      add(r.errors, "non_finite", i, "a vertex coordinate is not finite");
      continue;
    }
    if (!(e.radius >= 0) || !std::isfinite(e.radius))
      add(r.errors, "radius", i, "radius " + num(e.radius) + " m: expected a finite number >= 0");
    if (e.group < 0 || static_cast<std::size_t>(e.group) >= group_count) {
      add(r.errors, "group", i,
          "group " + std::to_string(e.group) + " outside [0, " + std::to_string(group_count) + ")");
      continue;
    }
    const std::string why = degeneracy(e);
    if (!why.empty()) {
      add(r.errors, "degenerate", i, why);
      continue;
    }
    if (n >= 3) {
      Face f{i, n, {}};
      for (int k = 0; k < n; ++k) f.v[k] = pts.id(e.v[k]);
      bool distinct = true;
      for (int a = 0; a < n; ++a)
        for (int b = a + 1; b < n; ++b) distinct = distinct && f.v[a] != f.v[b];
      if (distinct) faces[e.group].push_back(f);
      else add(r.errors, "degenerate", i, "two vertices closer than the merge tolerance (1e-9 of the mesh size)");
    }
    const double band = 2 * e.radius + 2 * options.particle_radius_min;
    if (options.step_travel > 0 && std::isfinite(e.radius) && band < options.step_travel)
      add(r.warnings, "thin", i,
          "tunnelling hazard: thickness 2 R_e = " + num(2 * e.radius) + " m plus the smallest particle diameter " +
              num(2 * options.particle_radius_min) + " m is less than the step travel " + num(options.step_travel) +
              " m");
  }

  for (std::size_t g = 0; g < group_count; ++g) {
    r.group[g].faces = faces[g].size();
    // Candidate pairs: plenty for any mesh whose faces do not pile up, at most
    // seconds for one that does.
    const std::size_t budget = std::max<std::size_t>(kSelfIntersectionBudget, 64 * faces[g].size());
    const Crossings c = crossing_elements(pts, faces[g], budget);
    for (const auto& [a, b, coincide] : c.kept)
      add(r.errors, "self_intersection", a,
          std::string(coincide ? "the faces coincide (the same vertices: a face repeated)" : "the faces cross or overlap") +
              " (group " + std::to_string(g) + ")",
          b);
    r.group[g].self_intersections = c.count;
    r.self_intersections_not_listed += c.count - c.kept.size();
    if (c.stopped)
      add(r.warnings, "self_intersection", faces[g].front().element,
          "the search for crossing faces in group " + std::to_string(g) + " stopped after " +
              std::to_string(budget) + " pairs of faces whose bounding boxes overlap, with " +
              std::to_string(c.count) + " crossing pairs found: there may be more");
    r.group[g].self_intersections_complete = !c.stopped;
    check_orientation(pts, faces[g], r.group[g], r);
  }
  return r;
}

}  // namespace tinydem
