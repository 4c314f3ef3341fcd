// A scene as plain data: what a scene file says, validated, in SI units.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "solver/material.hpp"
#include "solver/mesh.hpp"
#include "particle_table.hpp"

namespace tinydem {

// Random polydisperse insertion without overlap, like pouring.
struct SpawnSpec {
  std::string name;              // its `name` key, or "spawn<k>"; events refer to it
  Box box;
  int count = 0;
  double r_min = 0, r_max = 0;   // radii uniform in [r_min, r_max]
  Vec3 velocity;
  int rate = 100;                // insertion attempts per step
  std::uint64_t seed = 1;
};

// [camera], optional, every key optional (docs/rendering.md). Without a
// position the camera frames `frame` automatically.
struct CameraKeys {
  std::optional<Vec3> position, target, up;  // target omitted: the centre of frame; up: against gravity
  double fov = 35;                // vertical field of view, degrees
  double orbit = 0;               // degrees per simulated second about up through the target
  std::optional<Box> frame;       // omitted: what the scene occupies (mesh, particles, spawn boxes)
};

// [render], optional, every key optional (docs/rendering.md).
struct RenderKeys {
  std::optional<std::array<int, 2>> size;       // pixels; --size overrides
  std::string color_by = "id";                  // id | radius | speed | none
  std::optional<std::array<double, 2>> range;   // of radius (m) or speed (m/s); omitted: from the scene
  std::string pattern = "checker";              // checker | beachball | plain
  bool overlay = true, antialias = true, shadows = true;
  std::optional<std::string> title;             // omitted: the scene name
  double mesh_opacity = 0.3;
  bool mesh_glass = false;                      // every face translucent, not only the near ones
};

// [[event]]: something that happens at a time of the run, between steps.
enum class EventAction { Remove, Add, Move, Stop, StartSpawn, StopSpawn, Camera };

struct EventSpec {
  double time = 0;                 // s; fires before the first step that starts at or after it
  EventAction action = EventAction::Remove;
  int group = -1;                  // remove, add, move, stop: index into Scene::group_names
  int spawn = -1;                  // start_spawn, stop_spawn: index into Scene::spawns
  Vec3 velocity, angular_velocity; // move: of the group's centre, and about it (rad/s)
  std::optional<Vec3> centre;      // move: a new centre to turn about
  double duration = 0;             // move: the group stops after this long; 0 = until a stop event
  CameraKeys camera;               // camera: the keys that apply from this time
  double transition = 0;           // camera: seconds of blending from the camera before
};

// [[measure]]: a quantity sampled at every frame into DIR/<name>.csv, with its
// summary in DIR/summary.csv (scenes/measure*.cpp, docs/scene-format.md).
enum class MeasureType { Flow, Repose, Rolling };

struct MeasureSpec {
  std::string name;
  MeasureType type = MeasureType::Flow;
  double below = 0;          // flow: particles whose centre is lower than this z have passed
  double interval = 0;       // s between samples; 0 = at the frames only
  Vec3 axis;                 // repose: the heap's vertical axis passes through (axis.x, axis.y)
  double base = 0;           // repose: z of the surface the heap stands on
  std::optional<Box> region; // rolling: only samples inside it count for the spin ratio
  double finish = 0;         // rolling: a marble has arrived when its centre is lower than this z
  double min_speed = 0.05;   // rolling: slower samples do not count for the spin ratio, m/s
};

// The largest side --size and render.size accept, and the smallest.
constexpr int kImageSideMin = 16, kImageSideMax = 8192;

struct Scene {
  std::string file;   // path of the scene file as given
  std::string name;   // file name without directory and extension

  // [run]
  double duration = 0;     // s
  int frames = 0;          // frames after frame 0
  double dt = 0;           // s; 0 = the spec's reference step
  Vec3 gravity{0, 0, -9.81};
  unsigned effects = 0;    // Effect bits as named in the file (mesh added when there are elements)
  Box domain;
  double skin = 0;         // neighbour-list skin, m; 0 = the default (a fraction of the smallest radius)

  Material material;       // [material]
  Material wall;           // [wall_material]; young = infinity when omitted (rigid)

  ParticleTable particles;  // [[particle]] entries, then the particles_file rows
  std::vector<SpawnSpec> spawns;
  Mesh mesh;                // all [[mesh]] entries; one group per entry (per part of a builder's output)
  std::vector<std::string> group_names;  // per mesh group: its `group` key, or "mesh<k>"; "<that>.<part>" for a builder's sub-part
  std::vector<std::vector<std::string>> group_accepts;  // per mesh group: mesh-check problems its `accept` key allows

  std::vector<EventSpec> events;     // [[event]] in time order
  std::vector<MeasureSpec> measures; // [[measure]]
  bool quick = false;                // read with the scene's [quick] overrides (tinydem run --quick)

  CameraKeys camera;        // [camera]
  RenderKeys render;        // [render]
};

// Reads and validates a scene file. overrides are "section.key=value" strings
// (the command line's --set; "spawn[0].count=300" for an entry of an array of
// tables) applied before validation; value is TOML. quick applies the
// scene's [quick] overrides first (a shortened run for tests and CI).
// Throws InputError with a one-line message naming the file and the line or key.
Scene read_scene(const std::string& path, const std::vector<std::string>& overrides = {}, bool quick = false);

// Reads a file of only [camera] and [render] tables (the render.toml a run
// leaves in its output directory); a path that does not exist reads as an
// empty file. overrides ("camera.key=value", "render.key=value") apply first.
// Throws InputError like read_scene.
struct PictureKeys {
  CameraKeys camera;
  RenderKeys render;
  std::vector<EventSpec> camera_events;  // action = "camera" only, in time order
};
PictureKeys read_picture_keys(const std::string& path, const std::vector<std::string>& overrides = {});

// Reads an OFF, STL, OBJ or PLY mesh (by extension, case-insensitive) into
// elements with the given radius; OFF faces may have 1-4 vertices and an
// optional trailing integer that indexes radii (OBJ: f, l and p statements;
// PLY: faces of 3 or 4). Throws InputError naming file and line.
std::vector<Element> read_mesh_file(const std::string& path, double radius, const std::vector<double>& radii,
                                    int group);

}  // namespace tinydem
