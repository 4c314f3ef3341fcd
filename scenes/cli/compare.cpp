// `tinydem compare A.png B.png [--tolerance T] [--max-pixels N]`: image
// regression for CI. Prints how many pixels differ by more than T in some
// channel (0..255, default 0), the largest channel difference and the PSNR;
// exits 1 when more than N pixels (default 0) differ, 0 otherwise.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "render/image_compare.hpp"
#include "render/png.hpp"
#include "scenes/cli/commands.hpp"
#include "scenes/files/input_error.hpp"

namespace tinydem {

namespace {

long parse_integer(const std::string& flag, const std::string& text, long lo, long hi) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || v < lo || v > hi)
    throw InputError(flag + ": expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got '" +
                     text + "'");
  return v;
}

render::Image read(const std::string& path) {
  try {
    return render::read_png_rgba(path);
  } catch (const render::ImageError& e) {
    throw InputError(e.what());
  }
}

}  // namespace

int cli_compare(const Args& args) {
  std::vector<std::string> files;
  long tolerance = 0, max_pixels = 0;
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    auto value = [&]() -> const std::string& {
      if (k + 1 >= args.size()) throw InputError(a + ": expected a value after it");
      return args[++k];
    };
    if (a == "--tolerance") tolerance = parse_integer(a, value(), 0, 255);
    else if (a == "--max-pixels") max_pixels = parse_integer(a, value(), 0, 1L << 40);
    else if (!a.empty() && a[0] == '-') throw InputError("compare: unknown option '" + a + "'");
    else files.push_back(a);
  }
  if (files.size() != 2) throw InputError("compare: expected two PNG files, A.png B.png");
  const render::Image a = read(files[0]), b = read(files[1]);
  if (a.width != b.width || a.height != b.height)
    throw InputError(files[0] + " is " + std::to_string(a.width) + "x" + std::to_string(a.height) + " but " + files[1] +
                     " is " + std::to_string(b.width) + "x" + std::to_string(b.height) + ": sizes differ");
  const render::ImageDiff d = render::compare_images(a, b, static_cast<int>(tolerance));
  char psnr[32];
  if (std::isinf(d.psnr)) std::snprintf(psnr, sizeof psnr, "inf");
  else std::snprintf(psnr, sizeof psnr, "%.2f", d.psnr);
  std::printf("%s vs %s: %dx%d, %zu of %zu pixels differ by more than %ld, largest channel difference %d, PSNR %s dB\n",
              files[0].c_str(), files[1].c_str(), a.width, a.height, d.differing, d.pixels, tolerance, d.largest, psnr);
  return static_cast<long>(d.differing) > max_pixels ? 1 : 0;
}

}  // namespace tinydem
