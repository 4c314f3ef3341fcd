// Sweep 5, the other dials of WorldConfig: the interval between reorderings
// of the particles by cell, and the size of the fixed force blocks; each run
// on one and on two threads. Neither may break determinism: each setting
// must give the same bits on 1 and 2 threads. They may change the rounding
// of sums (another order of additions), so the trajectory may differ from
// the default's; how far it drifts is reported. The thread check continues
// the timed run's final world (beads landing, many contacts) for a few
// hundred steps on 1 and on 2 threads: on a loaded machine a team of two
// threads that syncs every step can be many times slower than one thread.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "scenes/study/bed.hpp"
#include "scenes/study/plot.hpp"
#include "scenes/study/sweeps.hpp"
#include "scenes/study/table.hpp"
#include "scenes/study/worlds.hpp"

namespace tinydem::study {

namespace {

struct Row {
  Row(const std::string& d, int v, bool def) : dial(d), value(v), is_default(def) {}
  std::string dial;
  int value;
  bool is_default;
  double seconds = 0;                // the timed run, one thread
  BedResult r;
  double check_seconds[2] = {0, 0};  // the thread check on 1 and 2 threads
  std::shared_ptr<World> check[2];
  std::size_t check_contacts = 0;
};

}  // namespace

Sweep dials_sweep(const Options& o, const Rates& rates) {
  auto rows = std::make_shared<std::vector<Row>>();
  const WorldConfig defaults;
  rows->emplace_back("default", 0, true);
  for (int v : o.quick ? std::vector<int>{10, 100000} : std::vector<int>{10, 100, 10000, 100000})
    rows->emplace_back("sort_interval", v, false);
  for (int v : o.quick ? std::vector<int>{64, 4096} : std::vector<int>{32, 128, 2048, 4096})
    rows->emplace_back("block_size", v, false);
  BedSpec bed = bed_for(o.quick);
  bed.duration = o.quick ? 0.08 : 0.15;
  bed.keep_world = true;
  const int check_steps = o.quick ? 200 : 400;
  Sweep sw{"dials", "sort interval and block size", {}, {}};
  const int default_block = block_size_for(std::size_t(bed.n));  // what block_size 0 gives this bed
  for (std::size_t k = 0; k < rows->size(); ++k) {
    BedSpec spec = bed;
    const Row& row = (*rows)[k];
    if (row.dial == "sort_interval") spec.sort_interval = row.value;
    if (row.dial == "block_size") spec.block_size = row.value;
    const double steps = spec.duration / bed_reference_dt(spec);
    const std::string name = row.dial + (row.is_default ? "" : " " + std::to_string(row.value));
    sw.jobs.push_back({name, rates.bed * steps * spec.n, [rows, k, spec](const Progress& p) {
                         Row& r = (*rows)[k];
                         r.seconds = timed([&] { r.r = run_bed(spec, p); });
                       }});
    for (int threads : {1, 2}) {
      const std::string label = name + ", check on " + std::to_string(threads) + " thread" + (threads > 1 ? "s" : "");
      // Two threads that sync every step were 10 to 50 times slower than one on the loaded test machine.
      sw.jobs.push_back({label, 2 * rates.bed * check_steps * spec.n * (threads == 1 ? 1 : 10),
                         [rows, k, check_steps, threads](const Progress& p) {
                           Row& r = (*rows)[k];
                           auto w = std::make_shared<World>(*r.r.world);  // a copy continues bit for bit
                           const int before = omp_get_max_threads();
                           omp_set_num_threads(threads);
                           r.check_seconds[threads - 1] = wall_timed([&] {
                             for (int s = 0; s < check_steps; s += 50) {
                               w->steps(50);
                               p(double(s + 50) / check_steps);
                             }
                           });
                           omp_set_num_threads(before);
                           r.check_contacts = w->energies().contacts;
                           r.check[threads - 1] = w;
                         }});
    }
  }
  sw.finish = [rows, defaults, default_block, check_steps](Output& out) {
    Table t{"dials",
            {"dial", "value", "is_default", "cpu_s", "same_bits_as_default", "largest_position_difference_over_rmin",
             "check_steps", "check_wall_s_1_thread", "check_wall_s_2_threads", "check_contacts", "same_bits_1_and_2_threads"},
            {}};
    const Row& base = rows->front();
    int broken = 0;
    // Each dial's rows in order of value, the default run among them.
    struct Listed {
      const Row* row;
      std::string dial;
      int value;
    };
    std::vector<Listed> listed;
    for (const std::string dial : {"sort_interval", "block_size"}) {
      std::vector<Listed> these{{&base, dial, dial == "sort_interval" ? defaults.sort_interval : default_block}};
      for (const Row& row : *rows)
        if (row.dial == dial) these.push_back({&row, dial, row.value});
      std::sort(these.begin(), these.end(), [](const Listed& a, const Listed& b) { return a.value < b.value; });
      listed.insert(listed.end(), these.begin(), these.end());
    }
    for (const Listed& item : listed) {
      const Row& row = *item.row;
      const int value = item.value;
      const std::string& dial = item.dial;
      const bool threads_same = same_state(*row.check[0], *row.check[1]);
      const bool as_default = same_state(*row.r.world, *base.r.world);
      const double diff = largest_position_difference(*row.r.world, *base.r.world) / kBeadRmin;
      broken += !threads_same;
      t.add({dial, std::to_string(value), row.is_default ? "1" : "0", num(row.seconds), yes_no(as_default), num(diff),
             std::to_string(check_steps), num(row.check_seconds[0]), num(row.check_seconds[1]), std::to_string(row.check_contacts),
             yes_no(threads_same)});
      char line[400];
      std::snprintf(line, sizeof line,
                    "dials: %s = %d%s: %.2f s, %s (largest position difference %.3g R_min); %d more steps: %.2f s "
                    "on 1 thread, %.2f s on 2, %zu contacts, %s",
                    dial.c_str(), value, row.is_default ? " (default)" : "", row.seconds,
                    as_default ? "same bits as the default" : "differs from the default", diff, check_steps,
                    row.check_seconds[0], row.check_seconds[1], row.check_contacts,
                    threads_same ? "same bits on 1 and 2 threads" : "DIFFERENT BITS on 1 and 2 threads");
      out.say(line);
    }
    out.say(broken ? "dials: DETERMINISM BROKEN by some setting" : "dials: every setting is deterministic across threads");
    for (Row& row : *rows) row.r.world.reset(), row.check[0].reset(), row.check[1].reset();
    out.files.push_back(t.write(out.dir));
    if (!out.gnuplot) return;
    auto series = [](const std::string& dial, const std::string& title, int pt) {
      return "'dials.csv' using (strcol(\"dial\") eq '" + dial + "' ? column(\"value\") : NaN):\"cpu_s\" "
             "with linespoints pointtype " + std::to_string(pt) + " title '" + title + "'";
    };
    char base_line[300];
    std::snprintf(base_line, sizeof base_line,
                  "%.6g with lines dashtype 3 linecolor rgb 'gray40' title 'defaults (sort %d, block %d), 1 thread'",
                  base.seconds, defaults.sort_interval, default_block);
    plot(out, "dials",
         "set title 'Sort interval and force block size: cost of 0.15 s of a settling bed (one thread)'\n"
         "set logscale x\nset xlabel 'sort interval (steps) or block size (particles)'\n"
         "set ylabel 'CPU time of the run (s, one thread = wall time when idle)'\nset yrange [0:*]\n" +
             default_marker(defaults.sort_interval, "default sort interval") +
             default_marker(default_block, "default block size", 0.9) + "plot " + series("sort_interval", "sort interval", 4) +
             ", \\\n     " + series("block_size", "block size", 8) + ", \\\n     " + std::string(base_line) + "\n");
  };
  return sw;
}

}  // namespace tinydem::study
