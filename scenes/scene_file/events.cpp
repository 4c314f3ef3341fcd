// [[event]]: what happens when (docs/scene-format.md, "Events").
#include <algorithm>
#include <limits>

#include "scenes/scene_file/sections.hpp"

namespace tinydem::scene_toml {

namespace {

const std::vector<std::string> kActions = {"remove", "add", "move", "stop", "start_spawn", "stop_spawn", "camera"};

int find_name(const Reader& r, const Section& s, const char* key, const std::vector<std::string>& names,
              const char* what) {
  const toml::node* n = r.find(s, key, true);
  const std::string name = r.string(*n, s.name + "." + key);
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end())
    r.fail(n, s.name + "." + key,
           std::string("unknown ") + what + " '" + name + "'; the scene has: " + (names.empty() ? "none" : join(names)));
  return static_cast<int>(it - names.begin());
}

EventSpec read_event(const Reader& r, const Section& s, const Scene& scene) {
  EventSpec e;
  const std::string action = choice(r, s, "action", kActions, "");
  if (action.empty()) r.find(s, "action", true);  // reports the missing key
  e.action = static_cast<EventAction>(std::find(kActions.begin(), kActions.end(), action) - kActions.begin());
  const toml::node* t = r.find(s, "time", true);
  e.time = r.number(*t, s.name + ".time", kNonNegative);
  if (e.time > scene.duration)
    r.fail(t, s.name + ".time", "is after the end of the run (run.duration = " + std::to_string(scene.duration) + " s)");

  std::vector<std::string> spawn_names;
  for (const SpawnSpec& sp : scene.spawns) spawn_names.push_back(sp.name);
  switch (e.action) {
    case EventAction::Remove:
    case EventAction::Add:
    case EventAction::Stop:
      r.check_keys(s, {"time", "action", "group"});
      e.group = find_name(r, s, "group", scene.group_names, "mesh group");
      break;
    case EventAction::Move: {
      r.check_keys(s, {"time", "action", "group", "velocity", "angular_velocity", "centre", "duration", "axis", "angle"});
      e.group = find_name(r, s, "group", scene.group_names, "mesh group");
      e.velocity = r.vec3(s, "velocity", Vec3{});
      if (r.find(s, "centre", false)) e.centre = r.vec3(s, "centre");
      e.duration = r.number(s, "duration", kNonNegative, 0.0);
      // A turn by an angle about an axis over the duration, or an angular velocity.
      const toml::node* angle = r.find(s, "angle", false);
      const toml::node* axis = r.find(s, "axis", false);
      if (angle || axis) {
        if (r.find(s, "angular_velocity", false))
          r.fail(angle ? angle : axis, s.name, "expected either 'angular_velocity' or 'axis' and 'angle', not both");
        if (!angle || !axis) r.fail(&s.table, s.name, "'axis' and 'angle' go together");
        if (e.duration <= 0) r.fail(angle, s.name + ".angle", "needs a 'duration' > 0 to turn over");
        const Vec3 a = r.vec3(s, "axis");
        if (!(norm(a) > 0)) r.fail(axis, s.name + ".axis", "expected a nonzero vector");
        const double degrees = r.number(*angle, s.name + ".angle");
        e.angular_velocity = (degrees * M_PI / 180 / e.duration / norm(a)) * a;
      } else {
        e.angular_velocity = r.vec3(s, "angular_velocity", Vec3{});
      }
      if (e.time + e.duration > scene.duration)
        r.fail(r.find(s, "duration", false), s.name + ".duration", "the motion would last past the end of the run");
      break;
    }
    case EventAction::StartSpawn:
    case EventAction::StopSpawn:
      r.check_keys(s, {"time", "action", "spawn"});
      e.spawn = find_name(r, s, "spawn", spawn_names, "spawn");
      break;
    case EventAction::Camera: {
      r.check_keys(s, {"time", "action", "camera", "transition"});
      const toml::node* c = r.find(s, "camera", true);
      const toml::table* ct = c->as_table();
      if (!ct) r.fail(c, s.name + ".camera", "expected an inline table { position = [...], target = [...], ... }");
      e.camera = read_camera(r, Section{*ct, s.name + ".camera"});
      e.transition = r.number(s, "transition", kNonNegative, 0.0);
      break;
    }
  }
  return e;
}

}  // namespace

void read_events(const Reader& r, const toml::table& root, Scene& scene) {
  for (const Section& s : entries(r, root, "event")) {
    const EventSpec e = read_event(r, s, scene);
    if (!scene.events.empty() && e.time < scene.events.back().time)
      r.fail(r.find(s, "time", true), s.name + ".time",
             "events must be listed in time order (the one before is at " + std::to_string(scene.events.back().time) +
                 " s)");
    scene.events.push_back(e);
  }
}

std::vector<EventSpec> read_camera_events(const Reader& r, const toml::table& root) {
  Scene none;
  none.duration = std::numeric_limits<double>::infinity();
  std::vector<EventSpec> out;
  for (const Section& s : entries(r, root, "event")) {
    const EventSpec e = read_event(r, s, none);
    if (e.action != EventAction::Camera) r.fail(r.find(s, "action", true), s.name + ".action", "expected \"camera\"");
    if (!out.empty() && e.time < out.back().time)
      r.fail(r.find(s, "time", true), s.name + ".time", "events must be listed in time order");
    out.push_back(e);
  }
  return out;
}

}  // namespace tinydem::scene_toml
