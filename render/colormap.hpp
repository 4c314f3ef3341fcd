// Base colours of particles: a categorical palette by id, species or
// material, or the viridis map (perceptually uniform, readable in grey and
// by colour-blind viewers).
#pragma once
#include <cstdint>

#include <glm/glm.hpp>

#include "render/settings.hpp"

namespace tinydem::render {

glm::vec3 viridis(double t);            // t in [0, 1], clamped
glm::vec3 id_color(std::uint32_t id);   // one of 9 distinct colours, scattered over ids
glm::vec3 species_color(std::uint32_t species);  // the same palette, in order: species 0, 1, ... 8, then again
glm::vec3 material_color(std::uint32_t material);  // the same palette, in order, as species_color
glm::vec3 uniform_color();
glm::vec3 network_color();  // the lines of the force network

// Where value falls in [lo, hi], clamped to [0, 1] (0.5 when lo == hi).
double normalized(double value, double lo, double hi);

}  // namespace tinydem::render
