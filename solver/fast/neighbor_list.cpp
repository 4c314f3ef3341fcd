#include "solver/fast/neighbor_list.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <omp.h>

#include "solver/fast/block_queue.hpp"
#include "solver/effects.hpp"

namespace tinydem {

std::size_t ListScratch::bytes() const {
  std::size_t b = (fill.capacity() + counts.capacity() + index.capacity() + target.capacity()) *
                  sizeof(std::uint32_t) +
                  keys.capacity() * sizeof(std::uint64_t);
  for (const auto& r : rows) b += r.capacity() * sizeof(std::uint32_t);
  for (const auto& f : foreign) b += f.capacity() * sizeof(f[0]);
  return b;
}

void CellBins::build(const CellGrid& grid, const std::vector<Vec3>& x, ListScratch& scratch) {
  const std::size_t cells = static_cast<std::size_t>(grid.count());
  start.assign(cells + 1, 0);
  const std::int64_t n = std::int64_t(x.size());
  cell_of.resize(x.size());
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::int64_t i = 0; i < n; ++i) cell_of[i] = static_cast<std::uint32_t>(grid.index(x[i]));
  for (std::size_t i = 0; i < x.size(); ++i) ++start[cell_of[i] + 1];
  for (std::size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
  items.resize(x.size());
  std::vector<std::uint32_t>& fill = scratch.fill;
  fill.assign(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < x.size(); ++i) items[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
}

namespace {

constexpr std::size_t kChunk = 1024;  // rows per chunk: the unit of work of the list builds
constexpr std::size_t kFewCandidates = 48;  // candidates of a row below which the pair search has no branch

// body(c) for every chunk c of rows in [0, chunks), in parallel when asked.
// Each thread starts on its own run of chunks, as it does on the step's
// blocks (BlockQueue), so that it first reads the rows it stepped, and
// then helps with the others' runs.
template <class Body>
void for_each_chunk(std::size_t chunks, bool parallel, Body body) {
  BlockQueue queue;
  queue.reset(chunks, parallel ? std::size_t(std::max(1, omp_get_max_threads())) : 1);
#pragma omp parallel if (parallel)
  for (std::size_t c; queue.next(std::size_t(omp_get_thread_num()), c);) body(c);
}

std::size_t chunks_of(std::size_t rows) { return (rows + kChunk - 1) / kChunk; }

// scratch.rows and .foreign: one empty buffer per chunk, their storage kept.
std::size_t clear_chunks(std::size_t n, ListScratch& scratch) {
  const std::size_t chunks = chunks_of(n);
  if (scratch.rows.size() < chunks) scratch.rows.resize(chunks);
  if (scratch.foreign.size() < chunks) scratch.foreign.resize(chunks);
  for (std::size_t c = 0; c < chunks; ++c) scratch.rows[c].clear(), scratch.foreign[c].clear();
  return chunks;
}

// Rows are built in fixed chunks, each into its own buffer, then joined in
// chunk order: the list is the same whatever the thread count, and every
// candidate is tested once. Each row is then sorted.
template <class ForEachCandidate>
void build_rows(std::size_t n, PairList& out, ListScratch& scratch, ForEachCandidate candidates) {
  const std::size_t chunks = clear_chunks(n, scratch);
  std::vector<std::vector<std::uint32_t>>& found = scratch.rows;
  out.start.assign(n + 1, 0);
  for_each_chunk(chunks, n > kParallelMin, [&](std::size_t c) {
    std::vector<std::uint32_t> buffer;  // on this thread's stack: see build_pair_list
    buffer.swap(found[c]);
    const std::size_t lo = c * kChunk, hi = std::min(n, lo + kChunk);
    for (std::size_t i = lo; i < hi; ++i) {
      const std::size_t first = buffer.size();
      candidates(i, [&](std::uint32_t j) { buffer.push_back(j); });
      std::sort(buffer.begin() + first, buffer.end());
      out.start[i + 1] = static_cast<std::uint32_t>(buffer.size() - first);
    }
    buffer.swap(found[c]);
  });
  for (std::size_t i = 0; i < n; ++i) out.start[i + 1] += out.start[i];
  out.other.resize(out.start[n]);
#pragma omp parallel for schedule(static) if (n > kParallelMin)
  for (std::int64_t c = 0; c < std::int64_t(chunks); ++c)
    std::copy(found[c].begin(), found[c].end(), out.other.begin() + out.start[std::size_t(c) * kChunk]);
}

}  // namespace

// Each pair is found once, from the particle whose cell comes first in the
// grid's order (from the lower index when they share a cell): particle i
// looks in its own cell and in the 13 of its 26 neighbour cells that come
// after it, half the candidates of a look into all 27. Most pairs found by i
// have j > i and go to i's row, in a buffer of i's chunk. The few found from
// their higher index (i's cell first, j < i) belong to row j: they are
// counted into their rows afterwards, chunk by chunk in order, and each row
// is sorted. The list is the same whatever the thread count.
void build_pair_list(const CellGrid& grid, const CellBins& bins, const Particles& p, double skin, PairList& out,
                     ListScratch& scratch) {
  const std::size_t n = p.size();
  const std::size_t chunks = clear_chunks(n, scratch);
  std::vector<std::uint32_t>& own_count = scratch.counts;
  own_count.resize(n);
  // R_j + skin for the largest R_j the grid's edge (>= 2 r_max + skin)
  // allows, and a margin for the roundings of the cell coordinates.
  const double partner_reach = 0.5 * (grid.edge + skin) + 1e-12 * (grid.domain.extent() + grid.edge);
  for_each_chunk(chunks, std::int64_t(n) > kParallelMin, [&](std::size_t c) {
    // The chunk's rows in order, and its (row j, partner i) with j < i. They
    // are filled through vectors on this thread's stack, their storage
    // borrowed from the scratch: the scratch's vectors lie side by side, and
    // pushing through them made the threads write the same cache lines
    // (with two threads this build took as long as with one).
    std::vector<std::uint32_t> own, candidates;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> foreign;
    own.swap(scratch.rows[c]);
    foreign.swap(scratch.foreign[c]);
    const std::size_t lo = c * kChunk, hi = std::min(n, lo + kChunk);
    // Plain copies: through p and bins every load would be redone after each
    // push_back (its reallocation path is a call that could change them).
    const Vec3* const X = p.x.data();
    const double* const Rs = p.R.data();
    const std::uint32_t* const items = bins.items.data();
    const std::uint32_t* const cell_start = bins.start.data();
    const double skin_ = skin;
    for (std::size_t i = lo; i < hi; ++i) {
      const std::size_t first = own.size();
      const Vec3 x_i = X[i];
      const double R_i = Rs[i];
      const std::uint32_t me = std::uint32_t(i);
      // The runs of bins to look in: i's own cell (the partners above i
      // only), then the neighbour cells after it; the cells x_lo..x_hi of
      // row (y, z) are consecutive in the bins.
      std::uint32_t from[6], to[6];
      int runs = 0;
      auto run = [&](int x_lo, int x_hi, int y, int z) {
        from[runs] = cell_start[grid.index(x_lo, y, z)], to[runs] = cell_start[grid.index(x_hi, y, z) + 1];
        ++runs;
      };
      int cx, cy, cz;
      grid.coords(x_i, cx, cy, cz);
      run(cx, cx, cy, cz);
      // A neighbour cell farther along an axis than i's reach (with the
      // largest partner the grid allows) holds no partner: a small sphere
      // in a grid sized for large ones passes over it.
      const double reach = R_i + partner_reach;
      const Vec3 inside = x_i - grid.domain.lo - grid.edge * Vec3{double(cx), double(cy), double(cz)};
      const int x_lo = std::max(cx - int(inside.x < reach), 0);
      const int x_hi = std::min(cx + int(grid.edge - inside.x < reach), grid.nx - 1);
      const int y_lo = std::max(cy - int(inside.y < reach), 0);
      const int y_hi = std::min(cy + int(grid.edge - inside.y < reach), grid.ny - 1);
      if (x_hi > cx) run(cx + 1, cx + 1, cy, cz);
      if (y_hi > cy) run(x_lo, x_hi, cy + 1, cz);
      if (cz + 1 < grid.nz && grid.edge - inside.z < reach)
        for (int y = y_lo; y <= y_hi; ++y) run(x_lo, x_hi, y, cz + 1);
      std::size_t bound = 0;
      for (int r = 0; r < runs; ++r) bound += to[r] - from[r];
      // Where the cells hold few candidates, as many are in reach as not,
      // in no pattern: there, without a branch on the test, every candidate
      // is written to the next free place and only one in reach advances
      // the count. Where they hold many (a small sphere among cells sized
      // for large ones), most are out of reach, and the branch predicts.
      if (candidates.size() < bound) candidates.resize(std::max(bound, 2 * candidates.size()));
      std::uint32_t* const found = candidates.data();
      std::size_t count = 0;
      auto in_reach = [&](std::uint32_t j) {
        const double reach_ij = R_i + Rs[j] + skin_;
        return norm2(x_i - X[j]) < reach_ij * reach_ij;
      };
      if (bound <= kFewCandidates) {
        for (int r = 0; r < runs; ++r)
          for (std::uint32_t k = from[r]; k < to[r]; ++k) {
            const std::uint32_t j = items[k];
            found[count] = j;
            count += in_reach(j) & (r > 0 || j > me);
          }
      } else {
        for (int r = 0; r < runs; ++r)
          for (std::uint32_t k = from[r]; k < to[r]; ++k) {
            const std::uint32_t j = items[k];
            if ((r > 0 || j > me) && in_reach(j)) found[count++] = j;
          }
      }
      // Partners below i (in a cell after i's) belong to their own rows.
      for (std::size_t a = 0; a < count; ++a) {
        const std::uint32_t j = found[a];
        if (j > me)
          own.push_back(j);
        else
          foreign.emplace_back(j, me);
      }
      own_count[i] = std::uint32_t(own.size() - first);
    }
    own.swap(scratch.rows[c]);
    foreign.swap(scratch.foreign[c]);
  });
  // Row i: its own pairs, then the foreign ones (in chunk order), then sorted.
  out.start.assign(n + 1, 0);
  for (std::size_t c = 0; c < chunks; ++c)
    for (const auto& [row, i] : scratch.foreign[c]) ++out.start[row + 1];
  for (std::size_t i = 0; i < n; ++i) out.start[i + 1] += out.start[i] + own_count[i];
  out.other.resize(out.start[n]);
#pragma omp parallel for schedule(static) if (std::int64_t(n) > kParallelMin)
  for (std::int64_t c = 0; c < std::int64_t(chunks); ++c) {
    const std::uint32_t* from = scratch.rows[std::size_t(c)].data();
    const std::size_t lo = std::size_t(c) * kChunk, hi = std::min(n, lo + kChunk);
    for (std::size_t i = lo; i < hi; ++i) {
      std::copy(from, from + own_count[i], out.other.begin() + out.start[i]);
      from += own_count[i];
      own_count[i] += out.start[i];  // now where row i's first foreign pair goes
    }
  }
  for (std::size_t c = 0; c < chunks; ++c)
    for (const auto& [row, i] : scratch.foreign[c]) out.other[own_count[row]++] = i;
#pragma omp parallel for schedule(static) if (std::int64_t(n) > kParallelMin)
  for (std::int64_t i = 0; i < std::int64_t(n); ++i)
    std::sort(out.other.begin() + out.start[i], out.other.begin() + out.start[i + 1]);
}

// With periodic axes: every particle looks into its own cell and its 26
// neighbours, wrapped along the periodic axes (each cell once: with two
// cells along an axis, its left and right neighbour are the same cell), and
// keeps the partners j > i whose nearest image is in reach. Each pair is
// tested twice (from i and from j) and kept once. A period of at least two
// cell edges leaves one image of j in reach at most.
void build_pair_list_periodic(const CellGrid& grid, const CellBins& bins, const Particles& p, double skin,
                              const PairImages& images, PairList& out, ListScratch& scratch) {
  const std::size_t n = p.size();
  const std::size_t chunks = chunks_of(n);
  // Per chunk: its rows' partners in order, each (j << 8 | image code).
  std::vector<std::vector<std::uint64_t>> found(chunks);
  out.start.assign(n + 1, 0);
  for_each_chunk(chunks, std::int64_t(n) > kParallelMin, [&](std::size_t c) {
    std::vector<std::uint64_t> buffer;
    const std::size_t lo = c * kChunk, hi = std::min(n, lo + kChunk);
    const int counts[3] = {grid.nx, grid.ny, grid.nz};
    for (std::size_t i = lo; i < hi; ++i) {
      const std::size_t first = buffer.size();
      const Vec3 x_i = p.x[i];
      const double R_i = p.R[i];
      int cc[3];
      grid.coords(x_i, cc[0], cc[1], cc[2]);
      // The distinct neighbour coordinates along each axis.
      int near[3][3] = {}, many[3] = {};
      for (int k = 0; k < 3; ++k) {
        many[k] = 0;
        for (int o = -1; o <= 1; ++o) {
          int q = cc[k] + o;
          if (periodic_along(grid.periodic, k))
            q = (q + counts[k]) % counts[k];
          else if (q < 0 || q >= counts[k])
            continue;
          bool seen = false;
          for (int m = 0; m < many[k]; ++m) seen |= near[k][m] == q;
          if (!seen) near[k][many[k]++] = q;
        }
      }
      for (int a = 0; a < many[2]; ++a)
        for (int b = 0; b < many[1]; ++b)
          for (int e = 0; e < many[0]; ++e) {
            const std::int64_t cell = grid.index(near[0][e], near[1][b], near[2][a]);
            for (std::uint32_t k = bins.start[cell]; k < bins.start[cell + 1]; ++k) {
              const std::uint32_t j = bins.items[k];
              if (j <= i) continue;
              const std::uint8_t code = images.nearest(x_i, p.x[j]);
              const double reach = R_i + p.R[j] + skin;
              if (norm2(x_i - p.x[j] + images.shift[code]) < reach * reach)
                buffer.push_back(std::uint64_t(j) << 8 | code);
            }
          }
      std::sort(buffer.begin() + first, buffer.end());
      out.start[i + 1] = static_cast<std::uint32_t>(buffer.size() - first);
    }
    found[c].swap(buffer);
  });
  (void)scratch;
  for (std::size_t i = 0; i < n; ++i) out.start[i + 1] += out.start[i];
  out.other.resize(out.start[n]);
  out.image.resize(out.start[n]);
  for (std::size_t c = 0; c < chunks; ++c) {
    std::size_t to = out.start[c * kChunk];
    for (const std::uint64_t v : found[c]) {
      out.other[to] = std::uint32_t(v >> 8);
      out.image[to++] = std::uint8_t(v & 0xff);
    }
  }
}

void bin_elements(const CellGrid& grid, const Mesh& mesh, double r_max, double skin, CellBins& out) {
  const std::size_t cells = static_cast<std::size_t>(grid.count());
  const double half_diagonal = 0.5 * std::sqrt(3.0) * std::max({grid.cell.x, grid.cell.y, grid.cell.z});
  std::vector<std::pair<std::uint32_t, std::uint32_t>> hits;  // (cell, element), elements ascending
  for (std::size_t e = 0; e < mesh.elements.size(); ++e) {
    const Element& el = mesh.elements[e];
    if (!mesh.groups[el.group].active) continue;
    const double reach = el.radius + r_max + skin;
    const Box b = element_bounds(el);
    int lo[3], hi[3];
    grid.coords(b.lo - Vec3{reach, reach, reach}, lo[0], lo[1], lo[2]);
    grid.coords(b.hi + Vec3{reach, reach, reach}, hi[0], hi[1], hi[2]);
    const double cell_reach = reach + half_diagonal;
    for (int z = lo[2]; z <= hi[2]; ++z)
      for (int y = lo[1]; y <= hi[1]; ++y)
        for (int x = lo[0]; x <= hi[0]; ++x) {
          const Vec3 centre =
              grid.domain.lo + Vec3{grid.cell.x * (x + 0.5), grid.cell.y * (y + 0.5), grid.cell.z * (z + 0.5)};
          if (norm2(centre - closest_point(el, centre)) <= cell_reach * cell_reach)
            hits.emplace_back(static_cast<std::uint32_t>(grid.index(x, y, z)), static_cast<std::uint32_t>(e));
        }
  }
  out.start.assign(cells + 1, 0);
  for (const auto& h : hits) ++out.start[h.first + 1];
  for (std::size_t c = 0; c < cells; ++c) out.start[c + 1] += out.start[c];
  out.items.resize(hits.size());
  std::vector<std::uint32_t> fill(out.start.begin(), out.start.end() - 1);
  for (const auto& h : hits) out.items[fill[h.first]++] = h.second;
}

void build_mesh_list(const CellBins& element_bins, const CellBins& particle_bins, const Particles& p,
                     const Mesh& mesh, double skin, PairList& out, ListScratch& scratch) {
  build_rows(p.size(), out, scratch, [&](std::size_t i, auto&& emit) {
    const std::uint32_t c = particle_bins.cell_of[i];
    for (std::uint32_t k = element_bins.start[c]; k < element_bins.start[c + 1]; ++k) {
      const std::uint32_t e = element_bins.items[k];
      const Element& el = mesh.elements[e];
      const double reach = p.R[i] + el.radius + skin;
      if (norm2(p.x[i] - closest_point(el, p.x[i])) < reach * reach) emit(e);
    }
  });
}

namespace {
// Pair k of fresh row i in the old list: its index there, or kNoIndex;
// reversed when the old list had it as (j, i).
std::uint32_t old_pair(const PairList& old, const PairList& fresh, const std::vector<std::uint32_t>& old_index,
                       bool symmetric, std::uint32_t oi, std::uint32_t k, bool& reversed) {
  std::uint32_t row = oi, key = fresh.other[k];
  reversed = false;
  if (symmetric) {
    key = old_index[key];
    if (key == kNoIndex) return kNoIndex;
    reversed = key < row;
    if (reversed) std::swap(key, row);
  }
  if (row >= old.rows()) return kNoIndex;
  const auto first = old.other.begin() + old.start[row], last = old.other.begin() + old.start[row + 1];
  const auto it = std::lower_bound(first, last, key);
  if (it == last || *it != key) return kNoIndex;
  return std::uint32_t(it - old.other.begin());
}
}  // namespace

void carry_history(const PairList& old, PairList& fresh, const std::vector<std::uint32_t>& old_index) {
  if (fresh.u_s.empty() && fresh.u_r.empty() && fresh.u_t.empty()) return;
  const bool s = !fresh.u_s.empty() && !old.u_s.empty();
  const bool r = !fresh.u_r.empty() && !old.u_r.empty();
  const bool t = !fresh.u_t.empty() && !old.u_t.empty();
  const std::size_t n = fresh.rows();
  for_each_chunk(chunks_of(n), n > kParallelMin, [&](std::size_t c) {
    for (std::size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i) {
      const std::uint32_t oi = old_index[i];
      for (std::uint32_t k = fresh.start[i]; k < fresh.start[i + 1]; ++k) {
        fresh.erase_history(k);
        if (oi == kNoIndex || (!s && !r && !t)) continue;
        bool reversed;
        const std::uint32_t ko = old_pair(old, fresh, old_index, false, oi, k, reversed);
        if (ko == kNoIndex) continue;
        if (s) fresh.u_s[k] = old.u_s[ko];
        if (r) fresh.u_r[k] = old.u_r[ko];
        if (t) fresh.u_t[k] = old.u_t[ko];
      }
    }
  });
}

void carry_slots(const PairList& old, PairList& fresh, const std::vector<std::uint32_t>& old_index,
                 SpringPool& pool) {
  if (!pool.any()) {
    fresh.slot.clear();
    return;
  }
  fresh.slot.resize(fresh.size());
  const bool carry = old.slot.size() == old.size();
  const std::size_t n = fresh.rows();
  for_each_chunk(chunks_of(n), n > kParallelMin, [&](std::size_t c) {
    for (std::size_t i = c * kChunk; i < std::min(n, (c + 1) * kChunk); ++i) {
      const std::uint32_t oi = old_index[i];
      for (std::uint32_t k = fresh.start[i]; k < fresh.start[i + 1]; ++k) {
        fresh.slot[k] = kNoIndex;
        if (oi == kNoIndex || !carry) continue;
        bool reversed;
        const std::uint32_t ko = old_pair(old, fresh, old_index, true, oi, k, reversed);
        if (ko == kNoIndex) continue;
        const std::uint32_t s = old.slot[ko];
        fresh.slot[k] = s;
        // As in carry_history: only the sliding spring turns sign. Each
        // entry belongs to one pair, which no other chunk touches.
        if (s != kNoIndex && reversed) {
          SpringEntry u = pool.get(s);
          u.u_s = -u.u_s;  // zero, and not stored, without sliding
          pool.put(s, u);
        }
      }
    }
  });
}

}  // namespace tinydem
