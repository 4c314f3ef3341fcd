#include "scenes/run/run_loop.hpp"

#include <algorithm>

namespace tinydem {

RunEnd run_frames(Simulation& sim, Measurements& measures, int first, bool first_written, const RunHooks& hooks) {
  auto keep_going = [&] { return !hooks.keep_going || hooks.keep_going(); };
  auto frame = [&](int k) {
    measures.sample(sim, true);
    if (hooks.frame) hooks.frame(k);
    return keep_going();
  };
  if (!first_written && !frame(first)) return RunEnd::stopped;
  const std::int64_t chunk = std::max<std::int64_t>(1, hooks.chunk);
  for (int k = first + 1; k <= sim.scene().frames; ++k) {
    const std::int64_t target = sim.frame_step(k);
    while (sim.world().step_count() < target) {
      const std::int64_t now = sim.world().step_count();
      const std::int64_t sample = measures.next_sample(now);
      sim.advance_to(std::min({target, now + chunk, sample}));
      if (sim.world().step_count() == sample && sample < target) measures.sample(sim, false);
      if (!keep_going()) return RunEnd::stopped;
    }
    if (!frame(k) && k < sim.scene().frames) return RunEnd::stopped;
  }
  return RunEnd::finished;
}

}  // namespace tinydem
