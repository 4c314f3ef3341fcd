#include "render/force_network.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "render/colormap.hpp"

namespace tinydem::render {

std::vector<double> particle_forces(const FrameInput& f) {
  const std::size_t n = f.count();
  auto id_of = [&](std::uint32_t i) { return f.id.empty() ? i : f.id[i]; };
  struct End {
    std::uint32_t row, other;  // the particle's row, the other's id
    double fn;
  };
  std::vector<End> ends;
  ends.reserve(2 * f.contacts.size);
  for (std::size_t k = 0; k < f.contacts.size; ++k) {
    const Contact& c = f.contacts[k];
    if (c.a >= n || c.b >= n || c.a == c.b || !std::isfinite(c.fn)) continue;
    ends.push_back({c.a, id_of(c.b), std::abs(c.fn)});
    ends.push_back({c.b, id_of(c.a), std::abs(c.fn)});
  }
  std::sort(ends.begin(), ends.end(), [&](const End& x, const End& y) {
    return std::make_tuple(x.row, x.other, x.fn) < std::make_tuple(y.row, y.other, y.fn);
  });
  std::vector<double> sum(n, 0.0);
  for (const End& e : ends) sum[e.row] += e.fn;
  return sum;
}

double network_width(double fn, double force_scale, double full_width) {
  const double share = force_scale > 0 ? std::min(std::abs(fn) / force_scale, 1.0) : 1.0;
  return std::max(1.0, share * full_width);
}

std::vector<OverlayVertex> network_geometry(const FrameInput& f, const RenderSettings& s, const View& v, int width,
                                            int height) {
  std::vector<OverlayVertex> out;
  if (!s.force_network) return out;
  const std::size_t n = f.count();
  const glm::vec3 c = network_color();
  const double pixels = 0.5 * height * v.proj[1][1];  // per unit of length at unit depth
  auto vertex = [&](const glm::dvec2& p) {
    return OverlayVertex{{static_cast<float>(p.x), static_cast<float>(p.y)}, {c.r, c.g, c.b, 1.0f}};
  };
  for (std::size_t k = 0; k < f.contacts.size; ++k) {
    const Contact& ct = f.contacts[k];
    if (ct.a >= n || ct.b >= n || ct.a == ct.b || !(std::abs(ct.fn) > 0)) continue;
    const glm::dvec3 xa{f.x[ct.a].x, f.x[ct.a].y, f.x[ct.a].z}, xb{f.x[ct.b].x, f.x[ct.b].y, f.x[ct.b].z};
    const double za = -(v.view * glm::dvec4(xa, 1.0)).z, zb = -(v.view * glm::dvec4(xb, 1.0)).z;
    if (!(za > 0 && zb > 0)) continue;  // behind the eye
    const glm::dvec3 pa = project(v, width, height, xa), pb = project(v, width, height, xb);
    const double full = std::min(f.R[ct.a] * pixels / za, f.R[ct.b] * pixels / zb);
    const double half = 0.5 * network_width(ct.fn, s.force_scale, full);
    glm::dvec2 d(pb.x - pa.x, pb.y - pa.y);
    const double len = glm::length(d);
    if (!(len > 1e-9)) continue;
    d /= len;
    const glm::dvec2 side(-d.y * half, d.x * half), a(pa), b(pb);
    const OverlayVertex p0 = vertex(a - side), p1 = vertex(a + side), p2 = vertex(b + side), p3 = vertex(b - side);
    out.insert(out.end(), {p0, p1, p2, p0, p2, p3});
  }
  return out;
}

}  // namespace tinydem::render
