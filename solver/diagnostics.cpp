// Conserved and monitored quantities (docs/physics.md section 13).
#include <algorithm>
#include <cmath>
#include <tuple>

#include "solver/contact.hpp"
#include "solver/mesh_contact.hpp"
#include "solver/world.hpp"

namespace tinydem {

// Pair k of row i (partner j) as the force loops see it: x_i - x_j, taken
// to j's image along the periodic axes. False when they do not touch.
bool World::pair_geometry(std::size_t i, std::uint32_t k, std::uint32_t j, ContactGeometry& g) const {
  const Particles& p = particles_;
  Vec3 d = p.x[i] - p.x[j];
  if (!pairs_.image.empty()) d += images_.shift[pairs_.image[k]];
  const double reach = p.R[i] + p.R[j], dist2 = norm2(d);
  if (dist2 >= reach * reach) return false;
  g = contact_geometry<Partner::Sphere>(d, dist2, p.R[i], p.R[j], p.inv_m[i], p.inv_m[j], Vec3{0, 0, 1});
  return true;
}

Energies World::energies() const {
  Energies e;
  const std::size_t n = particles_.size();
  e.particles = n;
  for (std::size_t i = 0; i < n; ++i) {
    const double m = particles_.mass(i);
    e.kinetic += 0.5 * m * norm2(particles_.v[i]);
    if (config_.effects & kRotation) e.rotational += 0.5 * particles_.inertia(i) * norm2(particles_.w[i]);
    e.potential -= m * dot(config_.gravity, particles_.x[i]);
  }
  auto spring = [](const auto& u, std::size_t k) { return u.empty() ? decltype(u[0]){} : u[k]; };
  for (std::size_t i = 0; i < pairs_.rows() && i < n; ++i) {
    for (std::uint32_t k = pairs_.start[i]; k < pairs_.start[i + 1]; ++k) {
      const std::uint32_t j = pairs_.other[k];
      ContactGeometry g;
      if (!pair_geometry(i, k, j, g)) continue;
      const std::uint32_t slot = k < pairs_.slot.size() ? pairs_.slot[k] : kNoIndex;
      const SpringEntry u = slot != kNoIndex ? springs_.get(slot) : SpringEntry{};  // zero for the effects off
      e.elastic += contact_elastic_energy(g, law_between(i, j), u.u_s, u.u_r, u.u_t);
      e.max_overlap_ratio = std::max(e.max_overlap_ratio, g.delta / std::min(particles_.R[i], particles_.R[j]));
      ++e.contacts;
    }
  }
  if (config_.effects & kMesh) {
    // The same touches the force loop keeps: ghosts dropped.
    std::vector<MeshTouch> touch;
    for (std::size_t i = 0; i < mesh_pairs_.rows() && i < n; ++i) {
      touch.clear();
      for (std::uint32_t k = mesh_pairs_.start[i]; k < mesh_pairs_.start[i + 1]; ++k) {
        MeshTouch t;
        t.k = k;
        t.e = mesh_pairs_.other[k];
        if (mesh_touch(particles_.x[i], particles_.R[i], particles_.inv_m[i], mesh_.elements[t.e], t)) touch.push_back(t);
      }
      resolve_ghost_touches(touch.data(), int(touch.size()), mesh_, 1e-9 * particles_.R[i]);
      for (MeshTouch& t : touch) {
        if (t.covered_by >= 0) continue;
        e.elastic += contact_elastic_energy(t.g, wall_law_of(i, t.e), spring(mesh_pairs_.u_s, t.k), spring(mesh_pairs_.u_r, t.k),
                                            spring(mesh_pairs_.u_t, t.k));
        e.max_overlap_ratio = std::max(e.max_overlap_ratio, t.g.delta / particles_.R[i]);
        ++e.contacts;
      }
    }
  }
  return e;
}

std::vector<ContactReport> World::contacts() const {
  std::vector<ContactReport> out;
  const Particles& p = particles_;
  const std::size_t n = p.size();
  auto report = [&](std::size_t i, std::int64_t id_j, std::int64_t element, const ContactGeometry& g, const Vec3& F) {
    ContactReport c;
    c.id_i = p.id[i];
    c.id_j = id_j;
    c.element = element;
    c.overlap = g.delta;
    c.normal = g.n;
    c.point = p.x[i] - g.r_i * g.n;
    c.force = F;
    c.normal_force = dot(F, g.n);
    c.tangential_force = norm(F - c.normal_force * g.n);
    out.push_back(c);
  };
  with_effect_set(config_.effects, [&](auto effects) {
    using EffectSet = decltype(effects);
    for (std::size_t i = 0; i < pairs_.rows() && i < n; ++i)
      for (std::uint32_t k = pairs_.start[i]; k < pairs_.start[i + 1]; ++k) {
        const std::uint32_t j = pairs_.other[k];
        ContactGeometry g;
        if (!pair_geometry(i, k, j, g)) continue;
        // Copies of the springs: the report changes nothing.
        const std::uint32_t slot = k < pairs_.slot.size() ? pairs_.slot[k] : kNoIndex;
        SpringEntry u = slot != kNoIndex ? springs_.get(slot) : SpringEntry{};
        ContactSprings springs;
        if constexpr (EffectSet::sliding) springs.u_s = &u.u_s;
        if constexpr (EffectSet::rolling) springs.u_r = &u.u_r;
        if constexpr (EffectSet::twisting) springs.u_t = &u.u_t;
        const ContactResult r = contact_force<EffectSet>(g, law_between(i, j), p.v[i] - p.v[j], p.w[i], p.w[j], config_.dt, springs);
        report(i, p.id[j], -1, g, r.F);
      }
    if constexpr (EffectSet::mesh) {
      PairList mesh_pairs = mesh_pairs_;  // for_each_mesh_touch erases the springs of pairs apart
      for (std::size_t i = 0; i < mesh_pairs.rows() && i < n; ++i)
        for_each_mesh_touch<EffectSet>(i, p, mesh_, face_n_, mesh_pairs, [&](const MeshTouch& t) {
          const MeshGroup& group = mesh_.groups[mesh_.elements[t.e].group];
          ContactSprings springs;
          Vec3 u_s = mesh_pairs.u_s.empty() ? Vec3{} : mesh_pairs.u_s[t.k];
          Vec3 u_r = mesh_pairs.u_r.empty() ? Vec3{} : mesh_pairs.u_r[t.k];
          double u_t = mesh_pairs.u_t.empty() ? 0.0 : mesh_pairs.u_t[t.k];
          if constexpr (EffectSet::sliding) springs.u_s = &u_s;
          if constexpr (EffectSet::rolling) springs.u_r = &u_r;
          if constexpr (EffectSet::twisting) springs.u_t = &u_t;
          const ContactResult r = contact_force<EffectSet>(t.g, wall_law_of(i, t.e), p.v[i] - surface_velocity(group, t.c), p.w[i],
                                                           group.angular_velocity, config_.dt, springs);
          report(i, -1, t.e, t.g, r.F);
        });
    }
  });
  std::sort(out.begin(), out.end(), [](const ContactReport& a, const ContactReport& b) {
    return std::tie(a.id_i, a.id_j, a.element) < std::tie(b.id_i, b.id_j, b.element);
  });
  return out;
}

Vec3 World::momentum() const {
  Vec3 P;
  for (std::size_t i = 0; i < particles_.size(); ++i) P += particles_.mass(i) * particles_.v[i];
  return P;
}

Vec3 World::angular_momentum() const {
  Vec3 L;
  for (std::size_t i = 0; i < particles_.size(); ++i) L += particles_.mass(i) * cross(particles_.x[i], particles_.v[i]) + particles_.inertia(i) * particles_.w[i];
  return L;
}

}  // namespace tinydem
