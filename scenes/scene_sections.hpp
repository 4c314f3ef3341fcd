// Readers of scene-file sections that live in their own files
// (scene_file_events.cpp, scene_file_measures.cpp); read_scene calls them.
#pragma once
#include "scene.hpp"
#include "toml_reader.hpp"

namespace tinydem::scene_toml {

CameraKeys read_camera(const Reader& r, const Section& s);   // scene_file.cpp
// [[event]] entries, sorted by time (stable); needs the scene's groups and spawns.
void read_events(const Reader& r, const toml::table& root, Scene& scene);
// The [[event]] entries of a render.toml: camera events only, no run to check times against.
std::vector<EventSpec> read_camera_events(const Reader& r, const toml::table& root);
// [[measure]] entries.
void read_measures(const Reader& r, const toml::table& root, Scene& scene);

}  // namespace tinydem::scene_toml
