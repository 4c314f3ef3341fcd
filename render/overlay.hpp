// The overlay: scene name, simulated time, frame number and particle count
// in the top left corner; the colour bar, when colours map a quantity, in the
// bottom right one.
// Text from stb_easy_font (a built-in vector font made of rectangles).
#pragma once
#include <GL/glcorearb.h>

#include <vector>

#include "render/frame_input.hpp"
#include "render/settings.hpp"

namespace tinydem::render {

struct OverlayVertex {
  float pos[2];    // pixels from the top left
  float color[4];
};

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
