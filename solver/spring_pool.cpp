// A SpringPool from springs by pair and back (solver/spring_pool.hpp).
#include "solver/spring_pool.hpp"

#include "solver/pair_list.hpp"

namespace tinydem {

void pool_from_pairs(PairList& pairs, SpringPool& pool, unsigned effects) {
  pool = SpringPool{};
  pool.set_effects(effects);
  pairs.slot.clear();
  if (!pool.any()) return;
  const std::size_t P = pairs.size();
  auto bits = [](const auto& a, std::size_t k) {
    if (a.size() != 0 && k < a.size()) {
      const unsigned char* c = reinterpret_cast<const unsigned char*>(&a[k]);
      for (std::size_t b = 0; b < sizeof(a[k]); ++b)
        if (c[b]) return true;
    }
    return false;
  };
  pairs.slot.assign(P, kNoIndex);
  std::uint32_t live = 0;
  for (std::size_t k = 0; k < P; ++k)
    if ((pool.sliding && bits(pairs.u_s, k)) || (pool.rolling && bits(pairs.u_r, k)) ||
        (pool.twisting && bits(pairs.u_t, k)))
      pairs.slot[k] = live++;
  pool.reserve(live);
  for (std::size_t k = 0; k < P; ++k) {
    const std::uint32_t s = pairs.slot[k];
    if (s == kNoIndex) continue;
    if (pool.sliding) pool.entry[s].u_s = k < pairs.u_s.size() ? pairs.u_s[k] : Vec3{};
    if (pool.rolling) pool.entry[s].u_r = k < pairs.u_r.size() ? pairs.u_r[k] : Vec3{};
    if (pool.twisting) pool.entry[s].u_t = k < pairs.u_t.size() ? pairs.u_t[k] : 0.0;
  }
  pool.used = pool.ordered = live;
  pairs.u_s.clear(), pairs.u_r.clear(), pairs.u_t.clear();
  pairs.u_s.shrink_to_fit(), pairs.u_r.shrink_to_fit(), pairs.u_t.shrink_to_fit();
}

void pairs_from_pool(const PairList& pairs, const SpringPool& pool, PairList& out) {
  const std::size_t P = pairs.size();
  out.u_s.assign(pool.sliding ? P : 0, Vec3{});
  out.u_r.assign(pool.rolling ? P : 0, Vec3{});
  out.u_t.assign(pool.twisting ? P : 0, 0.0);
  out.slot.clear();
  if (pairs.slot.size() != P) return;
  for (std::size_t k = 0; k < P; ++k) {
    const std::uint32_t s = pairs.slot[k];
    if (s == kNoIndex) continue;
    if (pool.sliding) out.u_s[k] = pool.entry[s].u_s;
    if (pool.rolling) out.u_r[k] = pool.entry[s].u_r;
    if (pool.twisting) out.u_t[k] = pool.entry[s].u_t;
  }
}

}  // namespace tinydem
