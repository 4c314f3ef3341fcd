// Image regression: how far two pictures of the same size are apart.
#pragma once
#include <cstddef>

#include "render/image.hpp"

namespace tinydem::render {

struct ImageDiff {
  std::size_t pixels = 0;     // in each picture
  std::size_t differing = 0;  // pixels with some channel differing by more than the tolerance
  int largest = 0;            // the largest channel difference, 0..255
  double psnr = 0;            // dB over all channels; infinite when identical
};

// a and b must have the same size and channels (std::invalid_argument otherwise).
ImageDiff compare_images(const Image& a, const Image& b, int tolerance);

}  // namespace tinydem::render
