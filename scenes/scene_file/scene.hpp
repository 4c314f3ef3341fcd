// A scene as plain data: what a scene file says, validated, in SI units.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "solver/material.hpp"
#include "solver/mesh.hpp"
#include "scenes/files/particle_table.hpp"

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
  std::uint32_t species = 0;     // of every particle it places, 0..255
  std::uint32_t material = 0;    // of every particle it places: index into the scene's materials
};

// [camera], optional, every key optional (docs/rendering.md). Without a
// position the camera frames `frame` automatically.
struct CameraKeys {
  std::optional<Vec3> position, target, up;  // target omitted: the centre of frame; up: against gravity
  double fov = 35;                // vertical field of view, degrees
  double orbit = 0;               // degrees per simulated second about up through the target
  std::optional<Box> frame;       // omitted: what the scene occupies (mesh, particles, spawn boxes)
  std::optional<double> frame_cut;  // in [1, 2]: the frame's octagonal cross-section; omitted: from the scene
};

// [render], optional, every key optional (docs/rendering.md).
struct RenderKeys {
  std::optional<std::array<int, 2>> size;       // pixels; --size overrides
  std::string color_by = "id";                  // id | radius | speed | none | force | species | value
  std::optional<std::array<double, 2>> range;   // of radius (m), speed (m/s), force (N) or value; omitted: from the scene
  std::string pattern = "checker";              // checker | beachball | plain
  bool overlay = true, antialias = true, shadows = true;
  std::optional<std::string> title;             // omitted: the scene name
  double mesh_opacity = 0.3;
  bool mesh_glass = false;                      // every face translucent, not only the near ones
  std::optional<Vec3> background;               // RGB in [0, 1]; omitted: the renderer's slate blue
  bool force_network = false;                   // contacts as lines between centres, width by |F_n|
  std::optional<double> force_scale;            // N drawn at full width; omitted: from the scene's weights
  std::string value = "z";                      // the per-particle quantity of color_by = "value" (particle_quantity.hpp)
  std::optional<std::string> value_name;        // colour bar label of color_by = "value"; omitted: the quantity and its unit
  std::vector<std::string> material_names;      // legend of color_by = "material"; empty: the scene's [[material]] names
  // The overlay's fixed layout (render::OverlayLayout); omitted: from the run.
  std::optional<double> frame_interval, max_time;
  std::optional<long long> max_frame, max_count;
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
enum class MeasureType { Flow, Repose, Rolling, Series, Packing, Bagnold, Segregation };

struct MeasureSpec {
  std::string name;
  MeasureType type = MeasureType::Flow;
  double below = 0;          // flow: particles whose centre is lower than this z have passed
  double interval = 0;       // s between samples; 0 = at the frames only
  Vec3 axis;                 // repose: the heap's vertical axis passes through (axis.x, axis.y); segregation: the drum's axis (a direction)
  double base = 0;           // repose: z of the surface the heap stands on
  std::optional<Box> region; // rolling: only samples inside it count for the spin ratio; packing: the box measured
  double finish = 0;         // rolling: a marble has arrived when its centre is lower than this z
  double min_speed = 0.05;   // rolling: slower samples do not count for the spin ratio, m/s
  double from = -1;          // bagnold: samples from this time on make the profile; < 0: the second half of the run
  double bin = 0;            // bagnold: height of the profile's layers, m; 0 = the mean diameter
  double start = 0;          // segregation: the start figures are those of the first sample at or after this time, s
  // series ([[probe]]): time series of chosen quantities at their own
  // interval, not at the frames.
  std::vector<std::uint32_t> ids;        // the particles; empty: sums over all of them
  std::vector<std::string> quantities;   // column names (docs/scene-format.md, "Probes")
  std::string group;                     // the mesh group of the wall_* quantities
  bool at_frames = true;                 // sampled at every frame too (measures); probes: interval only
};

// The largest side --size and render.size accept, and the smallest.
constexpr int kImageSideMin = 16, kImageSideMax = 8192;

struct Scene {
  std::string file;   // path of the scene file as given
  std::string name;   // file name without directory and extension

  // [run]
  double duration = 0;     // s
  int frames = 0;          // frames after frame 0
  double dt = 0;           // s; 0 = the reference step (docs/physics.md section 11)
  Vec3 gravity{0, 0, -9.81};
  unsigned effects = 0;    // Effect bits as named in the file (mesh added when there are elements)
  Box domain;
  double skin = 0;         // neighbour-list skin, m; 0 = the default (a fraction of the smallest radius)
  unsigned periodic = 0;   // periodic axes of the domain (kPeriodicX | kPeriodicY | kPeriodicZ)

  Material material;       // [material], or the first [[material]] (material 0)
  Material wall;           // [wall_material]; young = infinity when omitted (rigid)
  // [[material]] entries in file order (entry k is material k) with their
  // names; both empty for a scene of one [material]. A particle's material
  // is ParticleRow::material, a spawn's SpawnSpec::material, a mesh group's
  // MeshGroup::material (0: [wall_material], m + 1: material m).
  std::vector<Material> materials;
  std::vector<std::string> material_names;
  std::vector<PairOverride> pair_overrides;  // [[pair]]: indices into materials
  std::size_t material_count() const { return materials.empty() ? 1 : materials.size(); }

  ParticleTable particles;  // [[particle]] entries, then the particles_file rows
  std::vector<SpawnSpec> spawns;
  Mesh mesh;                // all [[mesh]] entries; one group per entry (per part of a builder's output)
  std::vector<std::string> group_names;  // per mesh group: its `group` key, or "mesh<k>"; "<that>.<part>" for a builder's sub-part
  std::vector<std::vector<std::string>> group_accepts;  // per mesh group: mesh-check problems its `accept` key allows

  std::vector<EventSpec> events;     // [[event]] in time order
  std::vector<MeasureSpec> measures; // [[measure]]
  bool quick = false;                // read with the scene's [quick] overrides (tinydem run --quick)

  bool output_contacts = false;  // [output] contacts: DIR/contacts%06d.csv (and .vtp with --vtk) per frame
  CameraKeys camera;        // [camera]
  RenderKeys render;        // [render]

  // What the scene sets but the run will not use (a friction coefficient of
  // an effect that is off), one line each naming the file, line and key;
  // the command line prints each as "tinydem: warning: <line>".
  std::vector<std::string> warnings;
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


}  // namespace tinydem
