// Conserved and monitored quantities (spec section 10).
#include <algorithm>

#include "solver/contact.hpp"
#include "solver/mesh_contact.hpp"
#include "solver/world.hpp"

namespace tinydem {

Energies World::energies() const {
  Energies e;
  const std::size_t n = p_.size();
  e.particles = n;
  for (std::size_t i = 0; i < n; ++i) {
    const double m = p_.mass(i);
    e.kinetic += 0.5 * m * norm2(p_.v[i]);
    if (cfg_.effects & kRotation) e.rotational += 0.5 * p_.inertia(i) * norm2(p_.w[i]);
    e.potential -= m * dot(cfg_.gravity, p_.x[i]);
  }
  auto spring = [](const auto& u, std::size_t k) { return u.empty() ? decltype(u[0]){} : u[k]; };
  const Vec3 up{0, 0, 1};
  for (std::size_t i = 0; i < pairs_.rows() && i < n; ++i) {
    for (std::uint32_t k = pairs_.start[i]; k < pairs_.start[i + 1]; ++k) {
      const std::uint32_t j = pairs_.other[k];
      ContactGeometry g;
      if (!contact_geometry(p_.x[i], p_.R[i], p_.x[j], p_.R[j], up, g, p_.inv_m[i], p_.inv_m[j])) continue;
      e.elastic += contact_elastic_energy(g, law_pp_, spring(pairs_.u_s, k), spring(pairs_.u_r, k), spring(pairs_.u_t, k));
      e.max_overlap_ratio = std::max(e.max_overlap_ratio, g.delta / std::min(p_.R[i], p_.R[j]));
      ++e.contacts;
    }
  }
  if (cfg_.effects & kMesh) {
    // The same touches the force loop keeps: ghosts dropped.
    std::vector<MeshTouch> touch;
    for (std::size_t i = 0; i < mesh_pairs_.rows() && i < n; ++i) {
      touch.clear();
      for (std::uint32_t k = mesh_pairs_.start[i]; k < mesh_pairs_.start[i + 1]; ++k) {
        MeshTouch t;
        t.k = k;
        t.e = mesh_pairs_.other[k];
        if (mesh_touch(p_.x[i], p_.R[i], p_.inv_m[i], mesh_.elements[t.e], t)) touch.push_back(t);
      }
      resolve_ghost_touches(touch.data(), int(touch.size()), mesh_, 1e-9 * p_.R[i]);
      for (MeshTouch& t : touch) {
        if (t.covered_by >= 0) continue;
        e.elastic += contact_elastic_energy(t.g, law_pw_, spring(mesh_pairs_.u_s, t.k), spring(mesh_pairs_.u_r, t.k),
                                            spring(mesh_pairs_.u_t, t.k));
        e.max_overlap_ratio = std::max(e.max_overlap_ratio, t.g.delta / p_.R[i]);
        ++e.contacts;
      }
    }
  }
  return e;
}

Vec3 World::momentum() const {
  Vec3 P;
  for (std::size_t i = 0; i < p_.size(); ++i) P += p_.mass(i) * p_.v[i];
  return P;
}

Vec3 World::angular_momentum() const {
  Vec3 L;
  for (std::size_t i = 0; i < p_.size(); ++i) L += p_.mass(i) * cross(p_.x[i], p_.v[i]) + p_.inertia(i) * p_.w[i];
  return L;
}

namespace {
template <class T>
std::size_t bytes(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}
std::size_t list_bytes(const PairList& l) {
  return bytes(l.start) + bytes(l.other);
}
std::size_t spring_bytes(const PairList& l) { return bytes(l.u_s) + bytes(l.u_r) + bytes(l.u_t); }
std::size_t bin_bytes(const CellBins& b) { return bytes(b.start) + bytes(b.items) + bytes(b.cell_of); }
}  // namespace

World::Memory World::memory() const {
  Memory m;
  m.particles = bytes(p_.x) + bytes(p_.v) + bytes(p_.w) + bytes(p_.q) + bytes(p_.R) + bytes(p_.inv_m) +
                bytes(p_.inv_I) + bytes(p_.id) + bytes(f_) + bytes(t_) + bytes(x_built_) + bytes(escaped_);
  for (const ThreadScratch& s : thread_scratch_) m.particles += bytes(s.f) + bytes(s.t);
  for (const PairList* l : {&pairs_, &mesh_pairs_, &old_pairs_, &old_mesh_pairs_}) {
    m.pair_lists += list_bytes(*l);
    m.springs += spring_bytes(*l);
  }
  m.bins = bin_bytes(bins_) + bin_bytes(element_bins_);
  m.blocks = bytes(cross_start_) + bytes(slot_place_) + bytes(cross_owner_) + bytes(block_place_) +
             bytes(cross_F_) + bytes(cross_T_) + bytes(mesh_rows_) + bytes(mesh_row_gap_) + bytes(block_mesh_row_);
  m.rebuild_scratch = bytes(pending_order_) + list_scratch_.bytes();
  return m;
}

}  // namespace tinydem
