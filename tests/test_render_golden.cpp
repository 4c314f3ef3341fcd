// Golden frames: tests/golden/scene (six spheres with given orientations, a
// floor, a rod, a ball, a triangle; two frames) drawn by `tinydem render`, the
// command line's own path, must match tests/golden/<variant>/frame%06d.png.
// On the machine that made them the bytes are the same; elsewhere llvmpipe
// may round a few edge pixels differently, so the match allows 0.5% of the
// pixels to differ by more than 24 levels and needs a PSNR of 35 dB.
//
// To make the golden frames again, on purpose (see docs/rendering.md):
//   TINYDEM_REFRESH_GOLDEN=1 ./build/tinydem_tests "[golden]"
#include <catch2/catch.hpp>
#include <cstdlib>
#include <string>
#include <vector>

#include "render/image_compare.hpp"
#include "render/png.hpp"
#include "test_render_util.hpp"

using namespace render_test;
using tinydem::render::compare_images;
using tinydem::render::ImageDiff;
using tinydem::render::read_png_rgba;

namespace {

const fs::path kGolden = fs::path(TINYDEM_SOURCE_DIR) / "tests" / "golden";

struct Variant {
  const char* name;
  std::vector<std::string> sets;
};

const std::vector<Variant> kVariants = {
    {"checker", {}},
    {"beachball",
     {"--set", "render.pattern=\"beachball\"", "--set", "render.color_by=\"speed\"", "--set", "render.range=[0, 1]"}},
};

bool matches(const ImageDiff& d) { return d.differing * 200 <= d.pixels && d.psnr >= 35; }

ImageDiff against_golden(const fs::path& picture, const fs::path& golden, bool warn_on_bytes = true) {
  REQUIRE(fs::exists(picture));
  INFO("golden frame " << golden << " (make it with TINYDEM_REFRESH_GOLDEN=1 ./build/tinydem_tests \"[golden]\")");
  REQUIRE(fs::exists(golden));
  if (warn_on_bytes && slurp(picture) != slurp(golden)) WARN(picture.filename() << " differs in its bytes from " << golden);
  return compare_images(read_png_rgba(picture.string()), read_png_rgba(golden.string()), 24);
}

// Draws scene with the variant's keys into out.
void draw(const fs::path& scene, const Variant& v, const fs::path& out, const TempDir& tmp) {
  std::vector<std::string> args{"render", scene.string(), "--out", out.string()};
  args.insert(args.end(), v.sets.begin(), v.sets.end());
  const Run r = run_tinydem(args, tmp.dir);
  INFO("stderr: " << r.err);
  REQUIRE(r.exited);
  REQUIRE(r.code == 0);
}

}  // namespace

TEST_CASE("render: the golden scene matches its golden frames", "[render][golden]") {
  const bool refresh = std::getenv("TINYDEM_REFRESH_GOLDEN") != nullptr;
  TempDir tmp;
  for (const Variant& v : kVariants) {
    const fs::path out = tmp.dir / v.name;
    draw(kGolden / "scene", v, out, tmp);
    for (int k = 0; k <= 1; ++k) {
      const std::string name = frame_name("frame", k, "png");
      const fs::path golden = kGolden / v.name / name;
      if (refresh) {
        fs::create_directories(golden.parent_path());
        fs::copy_file(out / name, golden, fs::copy_options::overwrite_existing);
        WARN("refreshed " << golden);
        continue;
      }
      const ImageDiff d = against_golden(out / name, golden);
      INFO(v.name << "/" << name << ": " << d.differing << " of " << d.pixels << " pixels beyond 24, largest "
                  << d.largest << ", PSNR " << d.psnr);
      CHECK(matches(d));
    }
  }
}

TEST_CASE("render: a changed scene fails the golden frames", "[render][golden]") {
  TempDir tmp;
  const fs::path scene = tmp.dir / "scene";
  fs::copy(kGolden / "scene", scene);
  // One sphere of frame 1 moved by 2 cm (about half its radius) and turned.
  const std::string csv = slurp(scene / "particles000001.csv");
  const auto line = csv.find('\n', csv.find('\n') + 1) + 1;  // the second sphere
  const auto comma = csv.find(',', line);
  std::string changed = csv.substr(0, line) + "0.035" + csv.substr(comma);
  write_text(scene / "particles000001.csv", changed);
  draw(scene, kVariants[0], tmp.dir / "moved", tmp);
  const ImageDiff moved =
      against_golden(tmp.dir / "moved" / "frame000001.png", kGolden / "checker" / "frame000001.png", false);
  INFO("moved: " << moved.differing << " pixels beyond 24, PSNR " << moved.psnr);
  CHECK_FALSE(matches(moved));
  // Frame 0 is unchanged and still matches.
  CHECK(matches(against_golden(tmp.dir / "moved" / "frame000000.png", kGolden / "checker" / "frame000000.png")));

  // A wider field of view, and the overlay off: each fails too.
  for (const std::string& set : {std::string("camera.fov=44"), std::string("render.overlay=false")}) {
    draw(kGolden / "scene", Variant{"set", {"--set", set}}, tmp.dir / "set", tmp);
    INFO(set);
    CHECK_FALSE(
        matches(against_golden(tmp.dir / "set" / "frame000000.png", kGolden / "checker" / "frame000000.png", false)));
  }
}
