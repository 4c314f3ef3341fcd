// Sweep 4, the neighbour skin: the CPU time of a settling bed against the
// skin (the lists are rebuilt when a particle has moved half of it), and a
// check that every skin gives bit for bit the state of a run that rebuilds
// its lists every step: no contact is ever missed.
#include <cmath>
#include <memory>

#include "scenes/study/bed.hpp"
#include "scenes/study/plot.hpp"
#include "scenes/study/sweeps.hpp"
#include "scenes/study/table.hpp"
#include "scenes/study/worlds.hpp"

namespace tinydem::study {

namespace {

constexpr double kEveryStep = 1e-300;  // a skin so thin that every step rebuilds
constexpr double kDefaultSkin = 0.25;  // of the smallest radius (WorldConfig)

struct Row {
  double skin_over_rmin, seconds = 0;
  BedResult r;
};

BedSpec skin_bed(bool quick) {
  BedSpec bed = bed_for(quick);
  bed.duration = quick ? 0.08 : 0.15;  // the beads are falling and landing: many rebuilds
  bed.keep_world = true;
  return bed;
}

}  // namespace

Sweep skin_sweep(const Options& o, const Rates& rates) {
  auto rows = std::make_shared<std::vector<Row>>();
  rows->push_back({0, 0, {}});  // rebuild every step: the reference
  for (double s : o.quick ? std::vector<double>{0.05, 0.25, 1.0} : std::vector<double>{0.02, 0.05, 0.1, 0.25, 0.5, 1, 2})
    rows->push_back({s, 0, {}});
  const BedSpec bed = skin_bed(o.quick);
  Sweep sw{"skin", "neighbour skin", {}, {}};
  for (std::size_t k = 0; k < rows->size(); ++k) {
    BedSpec spec = bed;
    const double s = (*rows)[k].skin_over_rmin;
    spec.skin = s > 0 ? s * kBeadRmin : kEveryStep;
    const double steps = spec.duration / bed_reference_dt(spec);
    char label[64];
    std::snprintf(label, sizeof label, s > 0 ? "skin %g R_min" : "rebuild every step", s);
    sw.jobs.push_back({label, rates.bed * steps * spec.n * (s > 0 ? 1.0 : 4.0), [rows, k, spec](const Progress& p) {
                         Row& row = (*rows)[k];
                         row.seconds = timed([&] { row.r = run_bed(spec, p); });
                       }});
  }
  sw.finish = [rows](Output& out) {
    Table t{"skin",
            {"skin_over_rmin", "skin", "is_default", "cpu_s", "rebuilds", "steps", "steps_per_rebuild",
             "identical_to_every_step"},
            {}};
    const Row& every = rows->front();
    int differing = 0;
    for (const Row& row : *rows) {
      const bool same = same_state(*row.r.world, *every.r.world);
      differing += !same;
      const bool ref = row.skin_over_rmin == 0;
      t.add({ref ? "0" : num(row.skin_over_rmin), num(ref ? kEveryStep : row.skin_over_rmin * kBeadRmin),
             row.skin_over_rmin == kDefaultSkin ? "1" : "0", num(row.seconds), std::to_string(row.r.rebuilds),
             std::to_string(row.r.steps), num(double(row.r.steps) / row.r.rebuilds), yes_no(same)});
      char line[200];
      std::snprintf(line, sizeof line, "skin: %s: %.2f s, %lld rebuilds in %lld steps, %s",
                    ref ? "rebuild every step" : (num(row.skin_over_rmin) + " R_min").c_str(), row.seconds,
                    (long long)row.r.rebuilds, (long long)row.r.steps,
                    same ? "bit for bit the state of the every-step run" : "DIFFERS from the every-step run");
      out.say(line);
    }
    for (Row& row : *rows) row.r.world.reset();
    out.say(differing ? "skin: MISSED CONTACTS: some skin changed the result"
                      : "skin: no missed contact: every skin gives the every-step state bit for bit");
    out.files.push_back(t.write(out.dir));
    if (!out.gnuplot) return;
    char every_line[200];
    std::snprintf(every_line, sizeof every_line, "%.6g with lines dashtype 3 linewidth 2 title %s", every.seconds,
                  gp_quote("rebuild every step").c_str());
    plot(out, "skin",
         "set title 'Neighbour skin: cost of a settling bed (results bit for bit identical at every skin)'\n"
         "set logscale x\nset logscale y2\nset xlabel 'skin / smallest radius'\n"
         "set ylabel 'CPU time of the run (s, one thread = wall time when idle)'\nset y2label 'list rebuilds'\nset y2tics\n"
         "set ytics nomirror\nset yrange [0:*]\n" +
             default_marker(kDefaultSkin, "default skin") +
             "plot 'skin.csv' using (column(\"skin_over_rmin\") > 0 ? column(\"skin_over_rmin\") : NaN):\"cpu_s\" "
             "with linespoints pointtype 7 title 'CPU time', \\\n"
             "     '' using (column(\"skin_over_rmin\") > 0 ? column(\"skin_over_rmin\") : NaN):\"rebuilds\" axes "
             "x1y2 with linespoints pointtype 5 title 'rebuilds (right axis)', \\\n     " +
             std::string(every_line) + "\n");
  };
  return sw;
}

}  // namespace tinydem::study
