// GLSL sources, version 330 core (so that a 3.3 context works too). Choices
// fixed for a renderer (pattern, shadows) are compiled in with #define:
// llvmpipe runs both sides of a branch.
#pragma once
#include <string>

namespace tinydem::render::shaders {

// Spheres: a point sprite per sphere (a quad for the few too large for a
// sprite); the fragment shader finds the exact sphere, writes its depth and
// either its index (the picture) or nothing (shadow map).
std::string sphere_vertex(bool quads, bool shadow_pass);  // shadow pass: orthographic
std::string sphere_fragment(bool shadow_pass);
// Spheres, second step: lit and textured once per pixel, from the indices;
// pattern 0 plain, 1 checker, 2 beach ball.
std::string sphere_shade_fragment(bool antialias, int pattern, bool shadows);
// Mesh triangles: lit (picture) or depth only (shadow map).
std::string mesh_vertex();
std::string mesh_fragment(bool shadow_pass, bool shadows);
std::string screen_vertex();        // one triangle covering the viewport
std::string overlay_vertex();       // 2D, positions in pixels from the top left
std::string overlay_fragment();

}  // namespace tinydem::render::shaders
