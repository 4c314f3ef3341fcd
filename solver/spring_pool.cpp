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
  const SpringLayout& L = pool.layout();  // only the springs of the effects on count
  auto on = [](unsigned at) { return at != SpringLayout::kOff; };
  pairs.slot.assign(P, kNoIndex);
  std::uint32_t live = 0;
  for (std::size_t k = 0; k < P; ++k)
    if ((on(L.sliding) && bits(pairs.u_s, k)) || (on(L.rolling) && bits(pairs.u_r, k)) ||
        (on(L.twisting) && bits(pairs.u_t, k)))
      pairs.slot[k] = live++;
  pool.reserve(live);
  for (std::size_t k = 0; k < P; ++k) {
    const std::uint32_t s = pairs.slot[k];
    if (s == kNoIndex) continue;
    SpringEntry e;
    if (k < pairs.u_s.size()) e.u_s = pairs.u_s[k];
    if (k < pairs.u_r.size()) e.u_r = pairs.u_r[k];
    if (k < pairs.u_t.size()) e.u_t = pairs.u_t[k];
    pool.put(s, e);
  }
  pool.used = pool.ordered = live;
  pairs.u_s.clear(), pairs.u_r.clear(), pairs.u_t.clear();
  pairs.u_s.shrink_to_fit(), pairs.u_r.shrink_to_fit(), pairs.u_t.shrink_to_fit();
}

void pairs_from_pool(const PairList& pairs, const SpringPool& pool, PairList& out) {
  const std::size_t P = pairs.size();
  const SpringLayout& L = pool.layout();
  out.u_s.assign(L.sliding != SpringLayout::kOff ? P : 0, Vec3{});
  out.u_r.assign(L.rolling != SpringLayout::kOff ? P : 0, Vec3{});
  out.u_t.assign(L.twisting != SpringLayout::kOff ? P : 0, 0.0);
  out.slot.clear();
  if (pairs.slot.size() != P) return;
  for (std::size_t k = 0; k < P; ++k) {
    const std::uint32_t s = pairs.slot[k];
    if (s == kNoIndex) continue;
    const SpringEntry e = pool.get(s);
    if (!out.u_s.empty()) out.u_s[k] = e.u_s;
    if (!out.u_r.empty()) out.u_r[k] = e.u_r;
    if (!out.u_t.empty()) out.u_t[k] = e.u_t;
  }
}

}  // namespace tinydem
