// [[measure]]: quantities a run samples at every frame (docs/scene-format.md, "Measures").
#include <algorithm>
#include <cctype>

#include "scenes/scene_file/sections.hpp"

namespace tinydem::scene_toml {

namespace {

const std::vector<std::string> kTypes = {"flow", "repose", "rolling", "packing", "bagnold", "segregation"};
const MeasureType kTypeValues[] = {MeasureType::Flow, MeasureType::Repose, MeasureType::Rolling, MeasureType::Packing,
                                   MeasureType::Bagnold, MeasureType::Segregation};

MeasureSpec read_measure(const Reader& r, const Section& s, const Scene& scene) {
  MeasureSpec m;
  const toml::node* type = r.find(s, "type", true);
  m.type = kTypeValues[std::find(kTypes.begin(), kTypes.end(), choice(r, s, "type", kTypes, "")) - kTypes.begin()];
  const toml::node* name = r.find(s, "name", false);
  m.name = name ? r.string(*name, s.name + ".name") : r.string(*type, s.name + ".type");
  const bool plain = !m.name.empty() && std::all_of(m.name.begin(), m.name.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-';
  });
  if (!plain || m.name == "energy" || m.name == "summary" || m.name.rfind("particles", 0) == 0)
    r.fail(name ? name : type, s.name + ".name",
           "expected a file name of letters, digits, '_' and '-', other than energy, summary and particles*");
  for (const MeasureSpec& other : scene.measures)
    if (other.name == m.name)
      r.fail(name ? name : type, s.name + ".name", "duplicate measure name '" + m.name + "' (give each a name)");

  switch (m.type) {
    case MeasureType::Flow:
      r.check_keys(s, {"type", "name", "below", "interval"});
      m.below = r.number(s, "below", kAnyNumber);
      break;
    case MeasureType::Repose:
      r.check_keys(s, {"type", "name", "axis", "base", "interval"});
      m.axis = r.vec3(s, "axis", Vec3{});
      m.base = r.number(s, "base", kAnyNumber, 0.0);
      break;
    case MeasureType::Rolling:
      r.check_keys(s, {"type", "name", "region", "finish", "min_speed", "interval"});
      if (r.find(s, "region", false)) m.region = r.box(s, "region");
      m.finish = r.number(s, "finish", kAnyNumber);
      m.min_speed = r.number(s, "min_speed", kPositive, m.min_speed);
      break;
    case MeasureType::Packing:
      r.check_keys(s, {"type", "name", "region", "interval"});
      m.region = r.box(s, "region");
      break;
    case MeasureType::Bagnold:
      r.check_keys(s, {"type", "name", "base", "from", "bin", "interval"});
      m.base = r.number(s, "base", kAnyNumber, 0.0);
      m.from = r.number(s, "from", kNonNegative, -1.0);
      m.bin = r.number(s, "bin", kNonNegative, 0.0);
      break;
    case MeasureType::Segregation:
      r.check_keys(s, {"type", "name", "axis", "start", "interval"});
      m.axis = r.vec3(s, "axis", Vec3{0, 1, 0});
      if (!(norm(m.axis) > 0)) r.fail(r.find(s, "axis", true), s.name + ".axis", "expected a nonzero vector");
      m.start = r.number(s, "start", kNonNegative, 0.0);
      break;
    case MeasureType::Series: break;  // [[probe]], read by probes.cpp
  }
  m.interval = r.number(s, "interval", kNonNegative, 0.0);
  return m;
}

}  // namespace

void read_measures(const Reader& r, const toml::table& root, Scene& scene) {
  for (const Section& s : entries(r, root, "measure")) scene.measures.push_back(read_measure(r, s, scene));
}

}  // namespace tinydem::scene_toml
