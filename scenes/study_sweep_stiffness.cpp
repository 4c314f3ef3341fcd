// Sweep 2, stiffness: Young's modulus softened by decades (each run at its
// own reference step) against the overlap it causes, what it changes in the
// settled bed, and the CPU time it saves.
#include <cmath>
#include <memory>

#include "solver/timestep.hpp"
#include "study_bed.hpp"
#include "study_plot.hpp"
#include "study_sweeps.hpp"
#include "study_table.hpp"
#include "study_worlds.hpp"

namespace tinydem::study {

namespace {

struct Row {
  double young, seconds = 0;
  BedResult r;
};

// Hertz overlap of the smallest bead landing on the floor at the bed's fall speed, over its radius.
double hertz_overlap_ratio(const BedSpec& s) {
  Material m = bead_material(), wall = m;
  m.young = s.young;
  wall.young = INFINITY;
  const double height = ((s.n + s.per_side * s.per_side - 1) / (s.per_side * s.per_side)) * 2.2 * kBeadRmax;
  const double v = std::sqrt(2 * 9.81 * height);
  return hertz_max_overlap(sphere_mass(m.density, kBeadRmin), kBeadRmin, effective_young(m, wall), v) / kBeadRmin;
}

}  // namespace

Sweep stiffness_sweep(const Options& o, const Rates& rates) {
  auto rows = std::make_shared<std::vector<Row>>();
  auto bed = std::make_shared<BedSpec>(bed_for(o.quick));
  for (double E : o.quick ? std::vector<double>{1e8, 1e7, 1e6} : std::vector<double>{1e9, 1e8, 1e7, 1e6, 1e5})
    rows->push_back({E, 0, {}});
  Sweep sw{"stiffness", "Young's modulus", {}, {}};
  for (std::size_t k = 0; k < rows->size(); ++k) {
    BedSpec spec = *bed;
    spec.young = (*rows)[k].young;
    const double steps = spec.duration / bed_reference_dt(spec);
    char label[64];
    std::snprintf(label, sizeof label, "settled bed, E = %g Pa", spec.young);
    sw.jobs.push_back({label, rates.bed * steps * spec.n, [rows, k, spec](const Progress& p) {
                         Row& row = (*rows)[k];
                         row.seconds = timed([&] { row.r = run_bed(spec, p); });
                       }});
  }
  sw.finish = [rows, bed](Output& out) {
    Table t{"stiffness",
            {"young", "is_default", "dt", "steps", "cpu_s", "speed_up", "max_overlap_over_R", "final_overlap_over_R",
             "hertz_impact_overlap_over_R", "packing_fraction", "change", "kinetic_over_mgR", "ok"},
            {}};
    const Row& stiff = rows->front();
    for (const Row& row : *rows) {
      BedSpec spec = *bed;
      spec.young = row.young;
      t.add({num(row.young), row.young == kDefaultYoung ? "1" : "0", num(row.r.dt), std::to_string(row.r.steps),
             num(row.seconds), num(stiff.seconds / row.seconds), num(row.r.max_overlap), num(row.r.final_overlap),
             num(hertz_overlap_ratio(spec)), num(row.r.packing_fraction),
             num(row.r.packing_fraction - stiff.r.packing_fraction), num(row.r.kinetic), yes_no(row.r.ok)});
      char line[300];
      std::snprintf(line, sizeof line,
                    "stiffness: E = %g Pa: %.2f s (%.1fx faster than E = %g), largest overlap %.3g R, at rest %.3g R, "
                    "packing fraction %.4f (%+.4f)%s",
                    row.young, row.seconds, stiff.seconds / row.seconds, stiff.young, row.r.max_overlap,
                    row.r.final_overlap, row.r.packing_fraction, row.r.packing_fraction - stiff.r.packing_fraction,
                    row.r.ok ? "" : " NOT A SOUND RUN (overlap > R/2 or beads lost)");
      out.say(line);
    }
    out.files.push_back(t.write(out.dir));
    if (!out.gnuplot) return;
    const std::string marker = default_marker(kDefaultYoung, "default E of the scenes");
    plot(out, "stiffness_overlap",
         "set title 'Softening the beads: overlap and cost (settled bed of " + std::to_string(bed->n) +
             " beads, each E at its reference step)'\n"
             "set logscale x\nset logscale y\nset logscale y2\nset format x '10^{%L}'\n"
             "set xlabel 'Young modulus E (Pa)'\nset ylabel 'overlap / bead radius'\n"
             "set y2label 'CPU time of the run (s, one thread = wall time when idle)'\nset y2tics\nset ytics nomirror\n" + marker +
             "plot 'stiffness.csv' using \"young\":\"max_overlap_over_R\" with linespoints pointtype 7 title "
             "'largest overlap during settling', \\\n"
             "     '' using \"young\":\"final_overlap_over_R\" with linespoints pointtype 5 title "
             "'largest overlap at rest', \\\n"
             "     '' using \"young\":\"hertz_impact_overlap_over_R\" with lines dashtype 2 title "
             "'Hertz overlap of the fall (spec 8)', \\\n"
             "     '' using \"young\":\"cpu_s\" axes x1y2 with linespoints pointtype 9 linecolor rgb 'black' title "
             "'CPU time (right axis)'\n");
    plot(out, "stiffness_bulk",
         "set title 'Softening the beads: the packing fraction of the settled bed'\n"
         "set logscale x\nset format x '10^{%L}'\n"
         "set xlabel 'Young modulus E (Pa)'\nset ylabel 'packing fraction of the central sub-volume'\n" +
             marker +
             "plot 'stiffness.csv' using \"young\":\"packing_fraction\" with linespoints pointtype 7 title "
             "'packing fraction (0.4 s of settling)'\n");
  };
  return sw;
}

}  // namespace tinydem::study
