#include "scenes/study/scene_run.hpp"

#include <algorithm>
#include <cstdint>

#include "scenes/run/measure.hpp"
#include "scenes/run/run_loop.hpp"

namespace tinydem::study {

void run_scene(const Scene& scene, const Progress& progress,
               const std::function<void(const Simulation&, const Summary&)>& done) {
  Simulation sim(scene);
  Measurements measures("", sim, false);  // in memory: no files
  const double total = double(std::max<std::int64_t>(1, sim.total_steps()));
  RunHooks hooks;
  hooks.chunk = 500;
  hooks.keep_going = [&] {
    if (progress) progress(double(sim.world().step_count()) / total);
    return true;
  };
  run_frames(sim, measures, 0, false, hooks);
  Summary summary;
  for (const SummaryRow& r : measures.finish(sim)) summary[r.quantity] = r.value;
  done(sim, summary);
}

}  // namespace tinydem::study
