#include "study_scene_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include "measure.hpp"

namespace tinydem::study {

void run_scene(const Scene& scene, const Progress& progress,
               const std::function<void(const Simulation&, const Summary&)>& done) {
  Simulation sim(scene);
  struct Entry {
    std::unique_ptr<Probe> probe;
    std::int64_t interval = 0;  // steps; 0 = frames only
    std::vector<std::vector<double>> rows;
  };
  std::vector<Entry> measures;
  for (const MeasureSpec& m : scene.measures)
    measures.push_back(
        {make_probe(m), m.interval > 0 ? std::max<std::int64_t>(1, std::llround(m.interval / sim.world().dt())) : 0, {}});
  auto sample = [&](bool frame) {
    const std::int64_t step = sim.world().step_count();
    for (Entry& e : measures) {
      if (!frame && (e.interval == 0 || step % e.interval != 0)) continue;
      if (!e.rows.empty() && e.rows.back()[0] == double(step)) continue;
      for (std::vector<double>& row : e.probe->sample(sim)) {
        row.insert(row.begin(), {double(step), sim.world().time()});
        e.rows.push_back(std::move(row));
      }
    }
  };
  const double total = double(std::max<std::int64_t>(1, sim.total_steps()));
  sample(true);
  for (int f = 1; f <= scene.frames; ++f) {
    const std::int64_t target = sim.frame_step(f);
    while (sim.world().step_count() < target) {
      std::int64_t next = std::min(target, sim.world().step_count() + 500);
      for (const Entry& e : measures)
        if (e.interval > 0) next = std::min(next, (sim.world().step_count() / e.interval + 1) * e.interval);
      sim.advance_to(next);
      sample(sim.world().step_count() == target);
      if (progress) progress(double(sim.world().step_count()) / total);
    }
  }
  Summary summary;
  for (const Entry& e : measures)
    for (const SummaryRow& r : e.probe->summarize(e.rows, sim)) summary[r.quantity] = r.value;
  done(sim, summary);
}

}  // namespace tinydem::study
