// The overlay: scene name, simulated time, frame number and particle count
// in the top left corner; the colour bar, when colours map a quantity, or
// the legend of the materials, when colours are by material, in the bottom
// right one. With settings.layout the panel keeps one size for a whole
// run and the numbers are right-aligned in fields as wide as the widest the
// run shows; times are rounded to the decimals the frame interval needs.
// Text from stb_easy_font (a built-in vector font made of rectangles).
#pragma once
#include <GL/glcorearb.h>

#include <cstdint>
#include <string>
#include <vector>

#include "render/frame_input.hpp"
#include "render/settings.hpp"

namespace tinydem::render {

struct OverlayVertex {
  float pos[2];    // pixels from the top left
  float color[4];
};

// The decimals a time needs on a grid of frame_interval (1/30 s: 2, 0.1 s: 1,
// 0.25 s: 2), -1 when the interval is not known (0).
int time_decimals(double frame_interval);
// The time as the overlay prints it: rounded to those decimals (4
// significant digits when the interval is not known).
std::string time_text(double time, double frame_interval);
// The colour bar's label ("speed m/s", ...): empty when colours map no quantity.
std::string color_bar_label(const RenderSettings& s);

// A line of the material legend: the material (its colour) and its name.
struct LegendEntry {
  std::uint32_t material = 0;
  std::string name;
};
// The materials the legend lists, in order: every material that
// settings.material_names names and every material of the frame (material 0
// for a frame without the material column). Each is named by
// material_names, or "material k" when it has no name there; a name longer
// than 24 characters is cut, ending in "...".
std::vector<LegendEntry> material_legend_entries(const RenderSettings& s, const FrameInput& f);

// Triangles for a width x height target; unit is the size of a font pixel.
std::vector<OverlayVertex> overlay_geometry(const RenderSettings& s, const FrameInput& f, int width, int height,
                                            float unit);

class OverlayPass {
 public:
  OverlayPass();
  ~OverlayPass();
  OverlayPass(const OverlayPass&) = delete;
  OverlayPass& operator=(const OverlayPass&) = delete;

  void draw(const std::vector<OverlayVertex>& triangles, int width, int height) const;

 private:
  GLuint program_ = 0, vao_ = 0, buffer_ = 0;
};

}  // namespace tinydem::render
