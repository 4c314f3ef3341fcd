// Readers of scene-file sections that live in their own files
// (scenes/scene_file/events.cpp, measures.cpp, probes.cpp, validate.cpp);
// read_scene calls them.
#pragma once
#include "scenes/scene_file/scene.hpp"
#include "scenes/scene_file/toml_reader.hpp"

namespace tinydem::scene_toml {

CameraKeys read_camera(const Reader& r, const Section& s);   // scenes/scene_file/read_scene.cpp
// [[event]] entries, sorted by time (stable); needs the scene's groups and spawns.
void read_events(const Reader& r, const toml::table& root, Scene& scene);
// The [[event]] entries of a render.toml: camera events only, no run to check times against.
std::vector<EventSpec> read_camera_events(const Reader& r, const toml::table& root);
// [[measure]] entries.
void read_measures(const Reader& r, const toml::table& root, Scene& scene);
// [[probe]] entries (scenes/scene_file/probes.cpp), as measures of type series;
// after read_measures, so that names are unique across both.
void read_probes(const Reader& r, const toml::table& root, Scene& scene);
// The scene as a whole, once every section is read and before the effects are
// made canonical (scenes/scene_file/validate.cpp): particles inside the domain and
// not deep inside each other, spawns that fit, a time step within a frame,
// rolling and twisting only with rotation; adds scene.warnings (coefficients
// of effects that are off). particle_entries: how many of scene.particles
// are [[particle]] entries (the rest are rows of run.particles_file).
void validate_scene(const Reader& r, const toml::table& root, Scene& scene, std::size_t particle_entries);

}  // namespace tinydem::scene_toml
