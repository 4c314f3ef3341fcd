#include "scenes/builders/builders.hpp"

#include <cmath>

#include "scenes/builders/geometry.hpp"

namespace tinydem {

namespace {

struct Entry {
  const char* name;
  std::vector<BuiltPart> (*build)(const BuilderArgs&);
};

const Entry kBuilders[] = {
    {"revolution", geometry::build_revolution}, {"hourglass", geometry::build_hourglass},
    {"funnel", geometry::build_funnel},         {"silo", geometry::build_silo},
    {"box", geometry::build_box},               {"plate", geometry::build_plate},
    {"disc", geometry::build_disc},             {"track", geometry::build_track},
    {"bend", geometry::build_bend},
    {"rough_base", geometry::build_rough_base},
    {"drum", geometry::build_drum},
};

}  // namespace

std::string ParamRange::text() const {
  const bool low = std::isfinite(lo), high = std::isfinite(hi);
  if (low && high)
    return std::string("in ") + (lo_open ? "(" : "[") + geometry::show(lo) + ", " + geometry::show(hi) + (hi_open ? ")" : "]");
  if (low) return (lo_open ? "> " : ">= ") + geometry::show(lo);
  if (high) return (hi_open ? "< " : "<= ") + geometry::show(hi);
  return {};
}

std::vector<BuiltPart> build(const std::string& builder, const BuilderArgs& args) {
  for (const Entry& e : kBuilders)
    if (builder == e.name) return e.build(args);
  std::string known;
  for (const std::string& n : builder_names()) known += (known.empty() ? "" : ", ") + n;
  args.fail("builder", "unknown builder '" + builder + "'; known: " + known);
  return {};  // not reached: fail throws
}

std::vector<std::string> builder_names() {
  std::vector<std::string> names;
  for (const Entry& e : kBuilders) names.push_back(e.name);
  return names;
}

}  // namespace tinydem
