// The text of a mesh check: what `tinydem check-mesh` prints.
#include <cmath>
#include <cstdio>
#include <map>

#include "scenes/mesh/check.hpp"

namespace tinydem {

namespace {

std::string num(double x) {
  char s[32];
  std::snprintf(s, sizeof s, "%.6g", x);
  return s;
}

std::string plural(std::size_t n, const std::string& word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

std::string point(const Vec3& p) { return "[" + num(p.x) + ", " + num(p.y) + ", " + num(p.z) + "]"; }

std::string group_line(const GroupSummary& g, const std::string& name) {
  std::string s = name + ": ";
  if (g.faces == 0) return s + "no faces";
  s += plural(g.faces, "face") + " in " + plural(g.components, "piece") + ", ";
  if (g.closed) s += "closed";
  else {
    s += "open (" + plural(g.boundary_edges, "boundary edge");
    if (g.non_manifold_edges > 0) s += ", " + plural(g.non_manifold_edges, "edge") + " of 3 or more faces";
    s += ")";
  }
  s += g.consistent ? ", consistently oriented" : ", inconsistently oriented";
  if (g.closed && g.consistent)
    s += ", encloses " + num(std::fabs(g.volume)) + " m^3 with normals pointing " +
         (g.volume >= 0 ? "outward" : "inward");
  return s;
}

// "3", "0-11" or "0-5, 7, 9-11": sorted element indices as ranges.
std::string ranges(const std::vector<std::size_t>& k) {
  std::string s;
  for (std::size_t a = 0; a < k.size();) {
    std::size_t b = a;
    while (b + 1 < k.size() && k[b + 1] == k[b] + 1) ++b;
    s += (s.empty() ? "" : ", ") + std::to_string(k[a]) + (b > a ? "-" + std::to_string(k[b]) : "");
    a = b + 1;
  }
  return s;
}

// Problems of one face that say the same thing as the one before (thin faces
// of one radius, say) share a line: "faces 0-11: thin: ...".
// not_listed: self-intersections found but not kept in problems (counted only).
void list(std::string& out, const char* label, const std::vector<MeshProblem>& problems, std::size_t max_listed,
          std::size_t not_listed = 0) {
  if (problems.empty()) return;
  std::map<std::string, std::size_t> kinds;
  for (const MeshProblem& p : problems) ++kinds[p.kind];
  if (not_listed > 0) kinds["self_intersection"] += not_listed;
  std::string counts;
  for (const auto& [kind, n] : kinds) counts += (counts.empty() ? "" : ", ") + std::to_string(n) + " " + kind;
  out += std::string(label) + ": " + std::to_string(problems.size() + not_listed) + " (" + counts + ")\n";
  std::size_t lines = 0, k = 0;
  for (; k < problems.size() && lines < max_listed; ++lines) {
    const MeshProblem& p = problems[k];
    std::vector<std::size_t> faces{p.element};
    auto joins = [&](const MeshProblem& q) {
      return p.other == p.element && q.other == q.element && q.kind == p.kind && q.what == p.what &&
             q.element > faces.back();
    };
    for (++k; k < problems.size() && joins(problems[k]); ++k) faces.push_back(problems[k].element);
    if (faces.size() == 1) out += "  " + format_problem(p) + "\n";
    else out += "  faces " + ranges(faces) + ": " + p.kind + ": " + p.what + "\n";
  }
  if (k < problems.size() || not_listed > 0)
    out += "  ... and " + std::to_string(problems.size() - k + not_listed) + " more\n";
}

}  // namespace

std::string format_problem(const MeshProblem& p) {
  const std::string where = p.other != p.element
                                ? "faces " + std::to_string(p.element) + " and " + std::to_string(p.other)
                                : "face " + std::to_string(p.element);
  return where + ": " + p.kind + ": " + p.what;
}

std::string format_report(const MeshReport& r, const std::string& title, const std::vector<std::string>& group_names,
                          std::size_t max_listed) {
  std::string out = title + ": " + plural(r.triangles, "triangle") + ", " + plural(r.rectangles, "rectangle") + ", " +
                    plural(r.segments, "segment") + ", " + plural(r.points, "point") + " in " +
                    plural(r.groups, "group") + "\n";
  out += "bounds: " + point(r.bounds.lo) + " to " + point(r.bounds.hi) + " m\n";
  for (std::size_t g = 0; g < r.group.size(); ++g)
    out += group_line(r.group[g], g < group_names.size() ? group_names[g] : "group " + std::to_string(g)) + "\n";
  list(out, "errors", r.errors, max_listed, r.self_intersections_not_listed);
  list(out, "warnings", r.warnings, max_listed);
  if (r.errors.empty()) out += r.warnings.empty() ? "ok: no errors, no warnings\n" : "ok: no errors\n";
  return out;
}

}  // namespace tinydem
