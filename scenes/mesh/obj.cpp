// Wavefront OBJ meshes: `v x y z` vertices, `f` faces of 3 vertices
// (triangles) or 4 (parallelograms in cyclic order: rectangles), `l`
// polylines (one segment per pair of neighbours) and `p` points, as elements
// in the order of the file. Vertex references may be `i`, `i/t`, `i//n` or
// `i/t/n`, 1-based, or negative (relative to the last vertex so far). Texture
// coordinates, normals, objects, groups and materials are ignored.
#include <array>
#include <cmath>
#include <iterator>
#include <set>
#include <sstream>

#include "scenes/mesh/readers.hpp"

namespace tinydem::mesh_io {

namespace {

// A vertex reference as a 0-based index (maybe beyond the vertices so far:
// it is checked at the end, when every vertex is known).
long long vertex_ref(const std::string& path, int line, const std::string& token, std::size_t known) {
  const std::string head = token.substr(0, token.find('/'));
  long long i = 0;
  if (!parse_integer(head, i)) fail(path, line, "malformed vertex reference '" + token + "'");
  if (i == 0) fail(path, line, "vertex reference 0: OBJ indices start at 1 (or count back from -1)");
  if (i > 0) return i - 1;
  const long long k = static_cast<long long>(known) + i;
  if (k < 0)
    fail(path, line, "vertex reference " + token + " reaches back before the first vertex (" + std::to_string(known) +
                         " so far)");
  return k;
}

struct Pending {
  Shape shape;
  std::array<long long, 4> index;
  int line;
};

}  // namespace

std::vector<Element> read_obj(const std::string& path, const std::string& data, double radius, int group) {
  static const std::set<std::string> ignored = {"vt", "vn", "vp", "o", "g", "s", "usemtl", "mtllib"};
  std::vector<Vec3> vertices;
  std::vector<Pending> pending;
  std::istringstream in(data);
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    std::istringstream words(text.substr(0, text.find('#')));
    const std::vector<std::string> t{std::istream_iterator<std::string>(words), std::istream_iterator<std::string>()};
    if (t.empty()) continue;
    const std::string& kw = t[0];
    const std::size_t n = t.size() - 1;
    if (kw == "v") {
      if (n < 3 || n > 7) fail(path, line, "expected a vertex 'v x y z' (optionally w, or r g b), got " +
                                               std::to_string(n) + " numbers");
      Vec3 v;
      for (std::size_t c = 1; c <= n; ++c) {
        double x = 0;
        if (!parse_double(t[c], x)) fail(path, line, "malformed number '" + t[c] + "' in a vertex");
        if (c <= 3 && !std::isfinite(x)) fail(path, line, "vertex coordinate '" + t[c] + "' must be finite");
        if (c <= 3) v[static_cast<int>(c) - 1] = x;
      }
      vertices.push_back(v);
    } else if (kw == "f") {
      if (n != 3 && n != 4)
        fail(path, line, "face " + std::to_string(pending.size()) + ": expected 3 or 4 vertices (a triangle or a " +
                             "parallelogram), got " + std::to_string(n) + "; triangulate the mesh");
      Pending p{n == 3 ? Shape::Triangle : Shape::Rectangle, {}, line};
      for (std::size_t k = 0; k < n; ++k) p.index[k] = vertex_ref(path, line, t[1 + k], vertices.size());
      pending.push_back(p);
    } else if (kw == "l" || kw == "p") {
      const bool points = kw == "p";
      if (n < (points ? 1u : 2u))
        fail(path, line, points ? "expected 'p' and at least 1 vertex" : "expected 'l' and at least 2 vertices");
      std::vector<long long> refs;
      for (std::size_t k = 1; k <= n; ++k) refs.push_back(vertex_ref(path, line, t[k], vertices.size()));
      if (points)
        for (long long r : refs) pending.push_back({Shape::Point, {r, 0, 0, 0}, line});
      else
        for (std::size_t k = 0; k + 1 < refs.size(); ++k)
          pending.push_back({Shape::Segment, {refs[k], refs[k + 1], 0, 0}, line});
    } else if (ignored.count(kw) == 0) {
      fail(path, line, "unknown statement '" + kw + "': expected v, f, l or p (vt vn vp o g s usemtl mtllib are " +
                           "ignored)");
    }
  }
  if (line == 0) throw InputError(path + ": empty file: expected OBJ statements (v, f, l, p)");
  if (pending.empty()) fail(path, line, "zero faces");

  std::vector<Element> elements;
  for (std::size_t f = 0; f < pending.size(); ++f) {
    const Pending& p = pending[f];
    Element e;
    e.shape = p.shape;
    e.radius = radius;
    e.group = group;
    for (int k = 0; k < vertex_count(p.shape); ++k) {
      if (p.index[k] >= static_cast<long long>(vertices.size()))
        fail(path, p.line, "vertex reference " + std::to_string(p.index[k] + 1) + " beyond the " +
                               std::to_string(vertices.size()) + " vertices of the file");
      e.v[k] = vertices[p.index[k]];
    }
    if (e.shape == Shape::Rectangle && !is_parallelogram(e))
      fail(path, p.line, "face " + std::to_string(f) +
                             ": the 4 vertices are not a parallelogram in cyclic order (v0 + v2 = v1 + v3); "
                             "triangulate the mesh");
    elements.push_back(e);
  }
  return elements;
}

}  // namespace tinydem::mesh_io
