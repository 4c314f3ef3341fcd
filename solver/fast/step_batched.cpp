// The fast path's step outside its templates (step_batched.hpp): the
// dispatch to the family of the run's effect set, the thread scratch, and
// the rebuild trigger of finish_step.
#include <algorithm>
#include <cmath>
#include <limits>

#include <omp.h>

#include "solver/effects.hpp"
#include "solver/fast/fast_path.hpp"
#include "solver/fast/step_machinery.hpp"
#include "solver/world.hpp"

namespace tinydem {

namespace {

// A displacement of at most D per particle changes min(2 max|x - x_built|,
// |hi - lo|) by at most 2 sqrt(3) D (each side of the box [lo, hi] by D).
constexpr double kPairDrift = 3.4641016151377546 * (1 + 1e-12);
constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

void World::step_batched() {
  switch (canonical_effects(config_.effects) & kStepFamilyBits) {
    case 0: FastPath::step_family<0>(*this); break;
    case kRotation: FastPath::step_family<kRotation>(*this); break;
    case kCohesion: FastPath::step_family<kCohesion>(*this); break;
    default: FastPath::step_family<kRotation | kCohesion>(*this); break;
  }
}

bool FastPath::parallel_step(const World& w, std::int64_t blocks) {
  return blocks > 1 && w.particles_.size() >= std::size_t(std::max(0, w.config_.parallel_min));
}

std::size_t FastPath::reset_thread_scratch(StepMachinery& m) {
  const std::size_t threads = std::size_t(std::max(1, omp_get_max_threads()));
  if (m.thread_scratch.size() < threads) m.thread_scratch.resize(threads);
  for (StepMachinery::ThreadScratch& s : m.thread_scratch) s.tally = MotionTally{};
  return threads;
}

MotionTally FastPath::merged_thread_tallies(const StepMachinery& m) {
  MotionTally all;
  for (const StepMachinery::ThreadScratch& s : m.thread_scratch) all.merge(s.tally);  // extremes and a count: any order
  return all;
}

namespace {
constexpr std::size_t kKeptNewSprings = 4096;
}  // namespace

void FastPath::add_new_springs(World& w) {
  StepMachinery& m = *w.machinery_;
  std::vector<StepMachinery::NewSpring>& all = m.thread_scratch[0].new_springs;
  for (std::size_t t = 1; t < m.thread_scratch.size(); ++t) {
    std::vector<StepMachinery::NewSpring>& more = m.thread_scratch[t].new_springs;
    all.insert(all.end(), more.begin(), more.end());
    more.clear();
  }
  if (all.empty()) return;
  // In pair order, whichever thread found them: the pool's layout is then
  // the same on any thread count.
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.k < b.k; });
  SpringPool& pool = w.springs_;
  for (const StepMachinery::NewSpring& n : all) {
    const std::uint32_t s = pool.add();
    pool.put(s, n.springs);
    w.pairs_.slot[n.k] = s;
  }
  all.clear();
  // A step where many contacts formed at once (the first of a run) leaves
  // no large buffers behind.
  for (StepMachinery::ThreadScratch& t : m.thread_scratch)
    if (t.new_springs.capacity() > kKeptNewSprings) std::vector<StepMachinery::NewSpring>().swap(t.new_springs);
}

// How far any particle may have moved relative to the mesh since the build:
// infinite once the mesh has moved (its faces are no longer where the rows'
// gaps were measured).
double FastPath::mesh_moved_bound(const World& w) { return w.mesh_dirty_ ? kInf : w.moved_; }


// check_lists of world_step.cpp without reading x_built every step: while
// the bounds on the displacements (drift: how far any particle may have
// moved since they were last measured) leave room in the skin, they give
// the measured values' answer (no rebuild); beyond, the displacements are
// measured, as the plain path does every step. So the lists are rebuilt at
// the same steps.
void FastPath::finish_step(World& w, const MotionTally& tally) {
  StepMachinery& m = *w.machinery_;
  const WorldConfig& config = w.config_;
  w.max_speed_ = std::sqrt(tally.speed2);
  w.count_tunnelling(tally.speed2);
  auto pairs_moved_of = [](const MotionTally& t) {
    return std::min(2 * std::sqrt(t.moved2), std::sqrt(norm2(t.hi - t.lo)));
  };
  const bool walls = config.effects & kMesh;
  const double limit = config.skin * (1 - 1e-9);
  const double step = step_drift(w);
  if (m.measure_displacements) {
    m.moved_exact = std::sqrt(tally.moved2);
    m.pairs_moved_exact = pairs_moved_of(tally);
    m.drift = 0;
  } else {
    // This step moved no particle further than dt |v|max, up to the
    // roundings of dt v and of x + dt v (eps of the largest coordinate).
    m.drift += step;
    // Beyond the bounds the skin may be used up: measure, as the plain
    // path does (written so that a NaN measures too).
    if (!(m.pairs_moved_exact + kPairDrift * m.drift <= limit && (!walls || m.moved_exact + m.drift <= limit))) {
      const MotionTally t = displacement_tally(w);
      m.moved_exact = std::sqrt(t.moved2);
      m.pairs_moved_exact = pairs_moved_of(t);
      m.drift = 0;
    }
  }
  w.moved_ = m.moved_exact + m.drift;
  // With drift 0 these are the measured values; otherwise bounds on them
  // below the skin, which give the measured values' answer (no rebuild).
  const double pairs_moved = m.pairs_moved_exact + kPairDrift * m.drift;
  if (pairs_moved > config.skin) w.need_rebuild_ = true;
  if (walls && w.moved_ > config.skin) w.need_rebuild_ = true;
  // The next step measures the displacements when eight more steps like this
  // one could use up the skin, or when the mesh moves (move_mesh compares
  // with moved_, which must then be measured). Either way the lists are
  // rebuilt at the same steps; skipping saves reading x_built.
  const double ahead = 8 * step;
  m.measure_displacements =
      w.mesh_moves() || !(pairs_moved + kPairDrift * ahead <= limit && (!walls || w.moved_ + ahead <= limit));
  if (tally.outside) w.remove_escaped();
}

// No particle moved further in the last step.
double FastPath::step_drift(const World& w) {
  const double eps = std::numeric_limits<double>::epsilon();
  return w.config_.dt * w.max_speed_ * (1 + 1e-12) + 8 * eps * w.config_.domain.extent();
}

// x - x_built of every particle, measured.
MotionTally FastPath::displacement_tally(const World& w) {
  const Particles& p = w.particles_;
  const std::int64_t n = std::int64_t(p.size());
  double moved2 = 0, lo_x = MotionTally::kHuge, lo_y = lo_x, lo_z = lo_x, hi_x = -lo_x, hi_y = hi_x, hi_z = hi_x;
#pragma omp parallel for schedule(static) if (n > kParallelMin) \
    reduction(max : moved2, hi_x, hi_y, hi_z) reduction(min : lo_x, lo_y, lo_z)
  for (std::int64_t i = 0; i < n; ++i) {
    const Vec3 moved = p.x[i] - w.x_built_[i];
    moved2 = std::max(moved2, norm2(moved));
    lo_x = std::min(lo_x, moved.x), lo_y = std::min(lo_y, moved.y), lo_z = std::min(lo_z, moved.z);
    hi_x = std::max(hi_x, moved.x), hi_y = std::max(hi_y, moved.y), hi_z = std::max(hi_z, moved.z);
  }
  MotionTally t;
  t.moved2 = moved2;
  t.lo = {lo_x, lo_y, lo_z};
  t.hi = {hi_x, hi_y, hi_z};
  return t;
}

std::size_t World::mesh_rows_out_of_reach() const {
  const double bound = FastPath::mesh_moved_bound(*this);
  const std::vector<double>& gaps = machinery_->mesh_row_gap;
  return std::size_t(std::count_if(gaps.begin(), gaps.end(), [&](double g) { return g > bound; }));
}

bool World::will_measure_displacements() const { return machinery_->measure_displacements; }

void World::request_measured_displacements() { machinery_->measure_displacements = true; }

}  // namespace tinydem
