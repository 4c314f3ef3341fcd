// Solver state to pictures, headless: a frame is drawn offscreen by OSMesa
// (Mesa's llvmpipe on the CPU), read back, and returned as an RGB image.
// The renderer reads its input and never changes it.
#pragma once
#include <memory>
#include <string>

#include "render/camera.hpp"
#include "render/frame_input.hpp"
#include "render/image.hpp"
#include "render/settings.hpp"

namespace tinydem::render {

class Renderer {
 public:
  // Creates the OpenGL context, the shaders and the targets. Throws
  // std::invalid_argument for settings out of range, std::runtime_error
  // when OpenGL fails.
  explicit Renderer(const RenderSettings& settings);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  Image render(const FrameInput& frame);

  const RenderSettings& settings() const;
  View view(double time) const;  // the camera at simulated time t
  std::string gl_version() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tinydem::render
