// An 8-bit picture, rows from the top: RGB from the renderer, RGBA from a
// PNG file read for comparison.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace tinydem::render {

struct Image {
  int width = 0, height = 0;
  int channels = 3;
  std::vector<std::uint8_t> data;  // width * height * channels

  const std::uint8_t* pixel(int x, int y) const {
    return &data[static_cast<std::size_t>(channels) * (static_cast<std::size_t>(y) * width + x)];
  }
};

}  // namespace tinydem::render
