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
#include "scenes/cli/options.hpp"
#include "scenes/files/input_error.hpp"

namespace tinydem {

namespace {

render::Image read(const std::string& path) {
  try {
    return render::read_png_rgba(path);
  } catch (const render::ImageError& e) {
    throw InputError(e.what());
  }
}

struct CompareArgs {
  std::string a, b;
  long tolerance = 0, max_pixels = 0;
};

int compare(const CompareArgs& args) {
  const std::string files[2] = {args.a, args.b};
  const render::Image a = read(files[0]), b = read(files[1]);
  if (a.width != b.width || a.height != b.height)
    throw InputError(files[0] + " is " + std::to_string(a.width) + "x" + std::to_string(a.height) + " but " + files[1] +
                     " is " + std::to_string(b.width) + "x" + std::to_string(b.height) + ": sizes differ");
  const render::ImageDiff d = render::compare_images(a, b, static_cast<int>(args.tolerance));
  char psnr[32];
  if (std::isinf(d.psnr)) std::snprintf(psnr, sizeof psnr, "inf");
  else std::snprintf(psnr, sizeof psnr, "%.2f", d.psnr);
  std::printf("%s vs %s: %dx%d, %zu of %zu pixels differ by more than %ld, largest channel difference %d, PSNR %s dB\n",
              files[0].c_str(), files[1].c_str(), a.width, a.height, d.differing, d.pixels, args.tolerance, d.largest,
              psnr);
  return static_cast<long>(d.differing) > args.max_pixels ? 1 : 0;
}

}  // namespace

Command add_compare(CLI::App& app) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "image regression: the pixels of B.png that differ from A.png; exit 1 beyond --max-pixels");
  cmd->add_option("A.png", a->a, "a PNG file");
  cmd->add_option("B.png", a->b, "the PNG file to compare with it, of the same size");
  add_integer(*cmd, "--tolerance", a->tolerance, 0, 255,
              "a pixel differs when a channel differs by more, 0 to 255 (default 0)")
      ->option_text("T");
  add_integer(*cmd, "--max-pixels", a->max_pixels, 0, 1L << 40, "exit 1 when more pixels differ (default 0)");
  cmd->callback([a] {
    if (a->b.empty()) throw InputError("expected two PNG files, A.png B.png");
  });
  return [a] { return compare(*a); };
}

}  // namespace tinydem
