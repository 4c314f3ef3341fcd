#include "render/image_compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace tinydem::render {

ImageDiff compare_images(const Image& a, const Image& b, int tolerance) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels)
    throw std::invalid_argument("images differ in size");
  ImageDiff d;
  d.pixels = static_cast<std::size_t>(a.width) * a.height;
  const int n = a.channels;
  double squares = 0;
  for (std::size_t p = 0; p < d.pixels; ++p) {
    int worst = 0;
    for (int c = 0; c < n; ++c) {
      const int diff = std::abs(int(a.data[p * n + c]) - int(b.data[p * n + c]));
      worst = std::max(worst, diff);
      squares += double(diff) * diff;
    }
    d.largest = std::max(d.largest, worst);
    if (worst > tolerance) ++d.differing;
  }
  const double mse = squares / (double(d.pixels) * n);
  d.psnr = mse == 0 ? std::numeric_limits<double>::infinity() : 10 * std::log10(255.0 * 255.0 / mse);
  return d;
}

}  // namespace tinydem::render
