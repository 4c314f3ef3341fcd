// Checks of mesh elements before a run (and `tinydem check-mesh`): degenerate
// faces, self-intersections and orientation per group (with CGAL's exact
// predicates; CGAL stays inside mesh_check.cpp), and faces thin enough for a
// particle to step through. docs/mesh-check.md describes the checks.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "solver/mesh.hpp"

namespace tinydem {

struct MeshCheckOptions {
  double particle_radius_min = 0;  // m, the smallest particle radius (0: point-like particles, the strictest)
  double step_travel = 0;          // m, the largest distance a particle moves in one step (v_max * dt); 0 = no check
};

struct MeshProblem {
  std::string kind;      // non_finite, radius, group, degenerate, self_intersection, orientation, non_manifold, thin
  std::size_t element;   // index into the elements vector (the "face index")
  std::size_t other;     // the second element of a self-intersection, else the same as element
  std::string what;      // one line, without the element indices
};

// Per group: its triangles and rectangles as one surface. Vertices closer
// than 1e-9 of the mesh's bounding-box diagonal are one; degenerate faces
// take no part.
struct GroupSummary {
  std::size_t faces = 0;               // non-degenerate triangles and rectangles
  std::size_t components = 0;          // edge-connected pieces
  std::size_t boundary_edges = 0;      // edges of one face
  std::size_t non_manifold_edges = 0;  // edges of three or more faces
  bool closed = false;                 // has faces, and every edge is shared by exactly two
  bool consistent = true;              // every edge of two faces is traversed in opposite directions
  double volume = 0;                   // m^3, signed, of the closed pieces with their majority orientation
                                       // (> 0: normals point outward)
};

struct MeshReport {
  std::size_t points = 0, segments = 0, triangles = 0, rectangles = 0;
  Box bounds;                          // of the finite vertices, not grown by the radii
  std::size_t groups = 0;
  std::vector<GroupSummary> group;     // one per group
  std::vector<MeshProblem> errors;     // stop a run unless accepted
  std::vector<MeshProblem> warnings;   // printed only
};

// Groups are 0 .. group_count - 1; an element outside them is an error.
MeshReport check_mesh(const std::vector<Element>& elements, std::size_t group_count, const MeshCheckOptions& options);

// "face 3: degenerate: ..." or "faces 3 and 7: self_intersection: ...".
std::string format_problem(const MeshProblem& p);

// The short text `tinydem check-mesh` prints: counts, bounds, per group closed
// or open, then the problems (at most max_listed of each list, then a count
// of the rest). title names the mesh (a file); group_names label the groups
// ("group k" where missing).
std::string format_report(const MeshReport& report, const std::string& title,
                          const std::vector<std::string>& group_names = {}, std::size_t max_listed = 20);

}  // namespace tinydem
