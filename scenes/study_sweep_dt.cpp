// Sweep 1, the time step: impacts against the model's exact solution and the
// closed forms, energy drift of an elastic box, the packing fraction of a
// settled bed; fitted orders of convergence and where each case blows up.
#include <algorithm>
#include <cmath>
#include <memory>

#include "solver/timestep.hpp"
#include "study_bed.hpp"
#include "study_box.hpp"
#include "study_impact.hpp"
#include "study_plot.hpp"
#include "study_sweeps.hpp"
#include "study_table.hpp"
#include "study_worlds.hpp"

namespace tinydem::study {

namespace {

constexpr double kAsymptotic = 1.0 / 50;  // orders are fitted on dt <= t_c / 50
constexpr double kBlowUp = 0.5;           // a relative error above this counts as blown up
constexpr int kPhases = 4;                // contact beginning at 0, 1/4, 1/2, 3/4 of a step: errors averaged

struct ImpactCase {
  std::string name;
  ImpactSpec spec;
  bool oblique = false;
};

std::vector<ImpactCase> impact_cases() {
  std::vector<ImpactCase> cases;
  for (double e : {1.0, 0.5})
    for (bool wall : {true, false}) {
      ImpactCase c;
      c.spec.material = bead_material();
      c.spec.material.restitution = e;
      c.spec.R = kBeadRmin;
      c.spec.wall = wall;
      c.name = std::string(wall ? "wall" : "pair") + " normal e_n=" + (e == 1.0 ? "1" : "0.5");
      cases.push_back(c);
    }
  for (double e : {1.0, 0.5}) {
    ImpactCase c;
    c.spec.material = bead_material();
    c.spec.material.restitution = e;
    c.spec.material.sliding_friction = 0.1;
    c.spec.R = kBeadRmin;
    c.spec.v_t = 5.0;  // > 7/2 mu (1+e) v_n: sliding throughout
    c.oblique = true;
    c.name = std::string("wall oblique e_n=") + (e == 1.0 ? "1" : "0.5");
    cases.push_back(c);
  }
  return cases;
}

const std::vector<std::string> kQuantities = {"contact_time", "max_overlap", "restitution", "spin", "tangential"};

std::string spaced(std::string s) {
  for (char& c : s)
    if (c == '_') c = ' ';
  return s;
}

double rel(double got, double want) { return std::fabs(got - want) / std::fabs(want); }

std::string tc_label(double divisor) {
  char t[32];
  if (divisor >= 1)
    std::snprintf(t, sizeof t, "t_c/%g", divisor);
  else
    std::snprintf(t, sizeof t, "%g t_c", 1 / divisor);
  return t;
}

std::string order_text(const OrderFit& f) {
  if (std::isnan(f.order)) return "no fit";
  char t[32];
  std::snprintf(t, sizeof t, "order %.2f", f.order);
  return t;
}

struct ImpactRow {
  std::size_t c;
  double divisor, seconds = 0;  // seconds: mean over the phases
  std::vector<ImpactResult> r;  // one per phase
};
struct BoxRow {
  double divisor, seconds = 0;
  bool is_default = false;
  BoxResult r;
};
struct BedRow {
  double factor, seconds = 0;  // dt = factor * reference step
  bool is_default = false;
  std::uint64_t seed = 5;
  BedResult r;
};

struct State {
  std::vector<ImpactCase> cases = impact_cases();
  std::vector<ImpactRow> impacts;
  BoxSpec box;
  std::vector<BoxRow> boxes;
  BedSpec bed;
  std::vector<BedRow> beds, seeds;
};

void finish_impacts(State& s, Output& out) {
  Table t{"dt_impacts",
          {"case", "dt", "dt_over_tc", "steps_per_contact", "cpu_s", "ok", "err_contact_time", "err_max_overlap",
           "err_restitution", "err_spin", "err_tangential"},
          {}};
  Table ref{"dt_impact_references",
            {"case", "quantity", "exact_model", "closed_form", "closed_form_rel_diff", "unit"},
            {}};
  Table orders{"dt_orders", {"case", "quantity", "order", "points", "fitted_on", "blow_up_dt_over_tc"}, {}};
  std::string elastic_plot, damped_plot, cost_plot;
  int style = 1;
  for (std::size_t c = 0; c < s.cases.size(); ++c) {
    const ImpactCase& ic = s.cases[c];
    const ImpactResult ex = exact_impact(ic.spec);
    const double t_c = closed_contact_time(ic.spec);
    const bool elastic = ic.spec.material.restitution == 1.0;
    // What each quantity is compared with: the model's exact solution; the
    // mean over the phases of |relative error|.
    auto errors = [&](const std::vector<ImpactResult>& runs) {
      std::vector<double> e(5, std::nan(""));
      for (int q = 0; q < 5; ++q)
        if ((q >= 3) == ic.oblique) e[q] = 0;
      for (const ImpactResult& r : runs) {
        const double n = double(runs.size());
        if (!ic.oblique) {
          e[0] += rel(r.contact_time, ex.contact_time) / n;
          e[1] += rel(r.max_overlap, ex.max_overlap) / n;
          e[2] += rel(r.restitution, ex.restitution) / n;
        } else {
          e[3] += rel(r.spin, ex.spin) / n;
          e[4] += rel(r.tangential, ex.tangential) / n;
        }
      }
      return e;
    };
    std::vector<double> x;
    std::vector<std::vector<double>> err(5);
    double blow_up = std::nan("");
    for (const ImpactRow& row : s.impacts) {
      if (row.c != c) continue;
      const std::vector<double> e = errors(row.r);
      bool ok = true;
      for (const ImpactResult& r : row.r) ok = ok && r.ok;
      std::vector<std::string> fields{ic.name, num(t_c / row.divisor), num(1 / row.divisor), num(row.divisor),
                                      num(row.seconds), yes_no(ok)};
      double worst = ok ? 0 : INFINITY;
      for (int q = 0; q < 5; ++q) {
        fields.push_back(std::isnan(e[q]) ? "" : num(e[q]));
        if (!std::isnan(e[q])) worst = std::max(worst, std::isfinite(e[q]) ? e[q] : INFINITY);
        err[q].push_back(e[q]);
      }
      x.push_back(1 / row.divisor);
      if (std::isnan(blow_up) && !(worst <= kBlowUp)) blow_up = 1 / row.divisor;
      t.add(fields);
    }
    // Sorted by dt ascending, the first blown-up row is where it starts.
    for (int q = 0; q < 5; ++q) {
      if (std::isnan(err[q].empty() ? NAN : err[q][0])) continue;
      const OrderFit f = fit_order(x, err[q], kAsymptotic);
      orders.add({ic.name, kQuantities[q], num(f.order), std::to_string(f.points), "dt <= t_c/50", num(blow_up)});
      char line[256];
      std::snprintf(line, sizeof line, "dt: %s, %s: %s on dt <= t_c/50, blows up at dt = %s t_c", ic.name.c_str(),
                    kQuantities[q].c_str(), order_text(f).c_str(), num(blow_up).c_str());
      out.say(line);
      auto series = [&](const char* x) {
        char text[512];
        std::snprintf(text, sizeof text,
                      "'dt_impacts.csv' using \"%s\":(strcol(\"case\") eq %s ? column(\"err_%s\") : NaN) "
                      "with linespoints linestyle %d title %s",
                      x, gp_quote(ic.name).c_str(), kQuantities[q].c_str(), style,
                      gp_quote(ic.name + ": " + spaced(kQuantities[q]) + " (" + order_text(f) + ")").c_str());
        return std::string(text);
      };
      auto append = [](std::string& target, const std::string& line) {
        target += (target.empty() ? "plot " : ", \\\n     ") + line;
      };
      append(elastic ? elastic_plot : damped_plot, series("dt_over_tc"));
      // The cost figure: the wall cases' contact time, restitution and spin.
      if (ic.spec.wall && (q == 0 || q == 2 || q == 3)) append(cost_plot, series("cpu_s"));
      ++style;
    }
    if (!ic.oblique) {
      ref.add({ic.name, "contact_time", num(ex.contact_time), elastic ? num(t_c) : "",
               elastic ? num(rel(t_c, ex.contact_time)) : "", "s"});
      const double d = closed_max_overlap(ic.spec);
      ref.add({ic.name, "max_overlap", num(ex.max_overlap), elastic ? num(d) : "",
               elastic ? num(rel(d, ex.max_overlap)) : "", "m"});
      ref.add({ic.name, "restitution", num(ex.restitution), num(ic.spec.material.restitution),
               num(rel(ic.spec.material.restitution, ex.restitution)), "1"});
    } else {
      ref.add({ic.name, "spin", num(ex.spin), num(closed_spin(ic.spec)), num(rel(closed_spin(ic.spec), ex.spin)),
               "rad/s"});
      ref.add({ic.name, "tangential", num(ex.tangential), num(closed_tangential(ic.spec)),
               num(rel(closed_tangential(ic.spec), ex.tangential)), "m/s"});
    }
  }
  for (const Table* tab : {&t, &ref, &orders}) out.files.push_back(tab->write(out.dir));
  if (!out.gnuplot) return;
  ImpactSpec wall = s.cases[0].spec;
  const double marker = reference_dt(wall.R, wall.material) / closed_contact_time(wall);
  const std::string axes =
      "set logscale xy\nset format y '10^{%L}'\nset xrange [*:1.2]\n"
      "set xlabel 'time step dt / Hertz contact time t_c (spec 8)'\n"
      "set ylabel 'relative error against the exact solution of the model'\n" +
      default_marker(marker, "default dt (reference step)");
  plot(out, "dt_impacts_elastic",
       "set title 'Elastic impacts (e_n = 1), R = 2 mm, v_n = 1 m/s, E = 1e7 Pa; mean error of 4 contact phases'\n" + axes + elastic_plot + "\n");
  plot(out, "dt_impacts_damped",
       "set title 'Damped impacts (e_n = 0.5), R = 2 mm, v_n = 1 m/s, E = 1e7 Pa; mean error of 4 contact phases'\n" + axes + damped_plot + "\n");
  plot(out, "dt_impacts_cost",
       "set title 'Impacts on a wall: error against the CPU time of one impact (dt from t_c to t_c/1000)'\n"
       "set logscale xy\nset format y '10^{%L}'\n"
       "set xlabel 'CPU time of one impact (s, one thread; the set-up of a World dominates above t_c/50)'\n"
       "set ylabel 'relative error against the exact solution of the model'\n" +
           cost_plot + "\n");
}

void finish_box(State& s, Output& out) {
  Table t{"dt_energy",
          {"dt", "dt_over_tc", "label", "is_default", "cpu_s", "steps", "ok", "max_error", "final_error",
           "collisions", "removed", "tunnelling_steps"},
          {}};
  const double t_c = box_contact_time(s.box);
  std::vector<double> x, e_max, e_final;
  double blow_up = std::nan("");
  std::vector<BoxRow> rows = s.boxes;
  std::sort(rows.begin(), rows.end(), [](const BoxRow& a, const BoxRow& b) { return a.divisor > b.divisor; });
  for (const BoxRow& row : rows) {
    t.add({num(t_c / row.divisor), num(1 / row.divisor), row.is_default ? "default" : tc_label(row.divisor),
           row.is_default ? "1" : "0", num(row.seconds), std::to_string(row.r.steps), yes_no(row.r.ok),
           num(row.r.max_error), num(row.r.final_error), num(row.r.collisions), std::to_string(row.r.removed),
           std::to_string(row.r.tunnelling_steps)});
    x.push_back(1 / row.divisor);
    e_max.push_back(row.r.max_error);
    e_final.push_back(std::fabs(row.r.final_error));
    if (std::isnan(blow_up) && !(row.r.ok && row.r.max_error <= kBlowUp)) blow_up = 1 / row.divisor;
  }
  out.files.push_back(t.write(out.dir));
  const OrderFit f = fit_order(x, e_max, 1.0 / 10), g = fit_order(x, e_final, 1.0 / 10);
  char line[320];
  std::snprintf(line, sizeof line,
                "dt: elastic box (%d spheres, %.2g s, about %.0f contacts): largest energy error %s, final energy "
                "error %s on dt <= t_c/10; blows up at dt = %s t_c",
                s.box.n, s.box.duration, rows.empty() ? 0.0 : rows.front().r.collisions, order_text(f).c_str(),
                order_text(g).c_str(), num(blow_up).c_str());
  out.say(line);
  if (!out.gnuplot) return;
  plot(out, "dt_energy",
       "set title 'Energy error, e_n = 1, no friction: " + std::to_string(s.box.n) +
           " spheres colliding in a closed box'\n"
           "set logscale xy\nset format y '10^{%L}'\n"
           "set xlabel 'CPU time of the run (s, one thread = wall time when idle)'\nset ylabel 'relative energy error |E - E_0| / E_0'\n"
           "plot 'dt_energy.csv' using \"cpu_s\":(strcol(\"ok\") eq \"yes\" ? column(\"max_error\") : NaN) with linespoints "
           "pointtype 7 title " +
           gp_quote("largest error during the run (" + order_text(f) + " in dt)") +
           ", \\\n     '' using \"cpu_s\":\"max_error\":\"label\" with labels offset 0,1 notitle"
           ", \\\n     '' using \"cpu_s\":(column(\"is_default\") == 1 ? column(\"max_error\") : NaN) with points "
           "pointtype 6 pointsize 3 linewidth 2 linecolor rgb 'black' title 'default dt (reference step)'\n");
}

void finish_bed(State& s, Output& out) {
  std::vector<BedRow> rows = s.beds;
  std::sort(rows.begin(), rows.end(), [](const BedRow& a, const BedRow& b) { return a.factor < b.factor; });
  const double phi_ref = rows.empty() ? NAN : rows.front().r.packing_fraction;
  // Seed-to-seed spread at the default step: the noise floor of a packing fraction.
  double mean = 0, var = 0;
  for (const BedRow& r : s.seeds) mean += r.r.packing_fraction / s.seeds.size();
  for (const BedRow& r : s.seeds) var += std::pow(r.r.packing_fraction - mean, 2) / std::max<double>(1, s.seeds.size() - 1);
  const double spread = std::sqrt(var);
  const double t_c = bed_contact_time(s.bed), dt_ref = bed_reference_dt(s.bed);
  Table t{"dt_bed",
          {"dt", "dt_over_reference", "dt_over_tc", "label", "is_default", "cpu_s", "steps", "ok",
           "packing_fraction", "abs_change", "max_overlap_over_R", "kinetic_over_mgR", "removed", "tunnelling_steps"},
          {}};
  std::vector<double> x, err;
  double blow_up = std::nan("");
  for (const BedRow& row : rows) {
    const double change = std::fabs(row.r.packing_fraction - phi_ref);
    char label[32];
    std::snprintf(label, sizeof label, "%g dt_{ref}", row.factor);
    t.add({num(row.factor * dt_ref), num(row.factor), num(row.factor * dt_ref / t_c), label,
           row.is_default ? "1" : "0", num(row.seconds), std::to_string(row.r.steps), yes_no(row.r.ok),
           num(row.r.packing_fraction), row.r.ok ? num(change) : "", num(row.r.max_overlap), num(row.r.kinetic),
           std::to_string(row.r.removed), std::to_string(row.r.tunnelling_steps)});
    if (row.factor > rows.front().factor) {
      x.push_back(row.factor);
      err.push_back(row.r.ok ? change : INFINITY);
    }
    if (std::isnan(blow_up) && !row.r.ok) blow_up = row.factor * dt_ref / t_c;
  }
  Table seeds{"dt_bed_seeds", {"seed", "dt", "packing_fraction"}, {}};
  for (const BedRow& r : s.seeds) seeds.add({std::to_string(r.seed), num(r.r.dt), num(r.r.packing_fraction)});
  out.files.push_back(t.write(out.dir));
  out.files.push_back(seeds.write(out.dir));
  const OrderFit f = fit_order(x, err, 1.0, 1e-12);
  char line[400];
  std::snprintf(line, sizeof line,
                "dt: settled bed (%d beads): packing fraction %.4f at the finest dt; change against it %s on dt <= "
                "dt_ref; seed-to-seed spread %.4f; blows up at dt = %s t_c (%s dt_ref)",
                s.bed.n, phi_ref, order_text(f).c_str(), spread, num(blow_up).c_str(),
                num(blow_up * t_c / dt_ref).c_str());
  out.say(line);
  if (!out.gnuplot) return;
  char band[200];
  std::snprintf(band, sizeof band, "%.6g with lines dashtype 3 linewidth 2 linecolor rgb 'red' title %s", spread,
                gp_quote("seed-to-seed spread of the packing fraction at the default dt").c_str());
  plot(out, "dt_bed",
       "set title 'Packing fraction of a settled bed of " + std::to_string(s.bed.n) +
           " beads against the time step'\n"
           "set logscale xy\nset format y '10^{%L}'\n"
           "set xlabel 'CPU time of the run (s, one thread = wall time when idle)'\n"
           "set ylabel '|packing fraction - that at the finest dt|'\n"
           "plot 'dt_bed.csv' using \"cpu_s\":(column(\"abs_change\") > 0 ? column(\"abs_change\") : NaN) with "
           "linespoints pointtype 7 title 'change of the packing fraction', \\\n"
           "     '' using \"cpu_s\":(column(\"abs_change\") > 0 ? column(\"abs_change\") : NaN):\"label\" with labels "
           "offset 0,1 notitle, \\\n"
           "     '' using \"cpu_s\":(column(\"is_default\") == 1 ? column(\"abs_change\") : NaN) with points "
           "pointtype 6 pointsize 3 linewidth 2 linecolor rgb 'black' title 'default dt (reference step)', \\\n     " +
           std::string(band) + "\n");
}

}  // namespace

Sweep dt_sweep(const Options& o, const Rates& rates) {
  auto s = std::make_shared<State>();
  Sweep sw{"dt", "time step", {}, {}};
  const std::vector<double> divisors = {1000, 500, 200, 100, 50, 20, 10, 5, 3, 2, 1};  // cheap: also in --quick
  s->impacts.reserve(s->cases.size() * divisors.size());
  for (std::size_t c = 0; c < s->cases.size(); ++c)
    for (double d : divisors) s->impacts.push_back({c, d, 0, std::vector<ImpactResult>(kPhases)});
  sw.jobs.push_back({"impacts", rates.impact * kPhases * s->impacts.size(), [s](const Progress& p) {
                       for (std::size_t k = 0; k < s->impacts.size(); ++k) {
                         ImpactRow& row = s->impacts[k];
                         ImpactSpec spec = s->cases[row.c].spec;
                         spec.dt = closed_contact_time(spec) / row.divisor;
                         row.seconds = timed([&] {
                                         for (int k = 0; k < kPhases; ++k) {
                                           spec.phase = double(k) / kPhases;
                                           row.r[k] = run_impact(spec);
                                         }
                                       }) /
                                       kPhases;
                         p(double(k + 1) / s->impacts.size());
                       }
                     }});

  s->box.n = o.quick ? 100 : 200;
  s->box.duration = o.quick ? 0.03 : 0.2;
  const double box_tc = box_contact_time(s->box);
  const std::vector<double> box_div = o.quick ? std::vector<double>{100, 30, 10, 5, 3}
                                              : std::vector<double>{1000, 300, 100, 30, 10, 5, 3, 2};
  for (double d : box_div) s->boxes.push_back({d, 0, false, {}});
  const double box_ref = box_tc / reference_dt(kBeadRmin, bead_material());
  s->boxes.push_back({box_ref, 0, true, {}});
  for (std::size_t k = 0; k < s->boxes.size(); ++k) {
    const double steps = s->box.duration / (box_tc / s->boxes[k].divisor);
    sw.jobs.push_back({"elastic box, dt = " + tc_label(s->boxes[k].divisor), rates.box * steps * s->box.n,
                       [s, k, box_tc](const Progress& p) {
                         BoxRow& row = s->boxes[k];
                         BoxSpec spec = s->box;
                         spec.dt = box_tc / row.divisor;
                         row.seconds = timed([&] { row.r = run_box(spec, p); });
                       }});
  }

  s->bed = bed_for(o.quick);
  const std::vector<double> factors = o.quick ? std::vector<double>{0.25, 0.5, 1, 2, 4, 6}
                                              : std::vector<double>{0.125, 0.25, 0.5, 1, 2, 3, 4, 5, 6};
  for (double f : factors) s->beds.push_back({f, 0, f == 1.0, 5, {}});
  for (std::uint64_t seed : o.quick ? std::vector<std::uint64_t>{5, 6} : std::vector<std::uint64_t>{5, 6, 7, 8})
    s->seeds.push_back({1.0, 0, true, seed, {}});
  const double dt_ref = bed_reference_dt(s->bed);
  auto bed_job = [&](std::vector<BedRow> State::*list, std::size_t k, const std::string& label) {
    const BedRow& row = (s.get()->*list)[k];
    const double steps = s->bed.duration / (row.factor * dt_ref);
    sw.jobs.push_back({label, rates.bed * steps * s->bed.n, [s, list, k, dt_ref](const Progress& p) {
                         BedRow& r = (s.get()->*list)[k];
                         BedSpec spec = s->bed;
                         spec.dt = r.factor * dt_ref;
                         spec.seed = r.seed;
                         r.seconds = timed([&] { r.r = run_bed(spec, p); });
                       }});
  };
  for (std::size_t k = 0; k < s->beds.size(); ++k) {
    char label[64];
    std::snprintf(label, sizeof label, "settled bed, dt = %g dt_ref", s->beds[k].factor);
    bed_job(&State::beds, k, label);
  }
  for (std::size_t k = 1; k < s->seeds.size(); ++k)  // seed 5 at dt_ref is a row of beds already
    bed_job(&State::seeds, k, "settled bed, seed " + std::to_string(s->seeds[k].seed));

  sw.finish = [s](Output& out) {
    for (const BedRow& b : s->beds)
      if (b.is_default) s->seeds[0].r = b.r;
    finish_impacts(*s, out);
    finish_box(*s, out);
    finish_bed(*s, out);
  };
  return sw;
}

}  // namespace tinydem::study
