// Pictures framed for slides: on the first and the last frame of each
// built-in scene the content (pixels that differ from the background) spans
// at least 60% of the picture's width or height, and a bead of the mean
// radius is about 15 px across or more in the default 1280x720 picture. The
// first frames of the full and the quick forms are drawn in process from the
// scene's initial state (mesh, particles); the last frames come from quick
// runs of the command line (pour has no [quick] table: a shortened pour
// stands in), which `tinydem render` then draws again byte for byte. TINYDEM_FRAMING_REPORT=1 prints the figures (span, filled
// share, bead size).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "render/png.hpp"
#include "render/renderer.hpp"
#include "scenes/output/picture_settings.hpp"
#include "scenes/scene_file/builtin_scenes.hpp"
#include "scenes/scene_file/scene.hpp"
#include "test_render_util.hpp"

using namespace tinydem;
using namespace render_test;

namespace {

constexpr int kWidth = 640, kHeight = 360;  // the default pictures' 16:9, at half the size

struct Span2 {
  double x = 0, y = 0, filled = 0;  // shares of the width, the height, the pixels
};

// Where img differs from the background by more than a few levels.
Span2 content_span(const render::Image& img, const Vec3& background) {
  const int bg[3] = {int(std::lround(background.x * 255)), int(std::lround(background.y * 255)),
                     int(std::lround(background.z * 255))};
  int x0 = img.width, x1 = -1, y0 = img.height, y1 = -1;
  long long n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* p = img.pixel(x, y);
      bool differs = false;
      for (int c = 0; c < 3; ++c) differs = differs || std::abs(int(p[c]) - bg[c]) > 6;
      if (!differs) continue;
      ++n;
      x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
    }
  if (x1 < 0) return {};
  return {double(x1 - x0 + 1) / img.width, double(y1 - y0 + 1) / img.height, double(n) / (double(img.width) * img.height)};
}

bool report() { return std::getenv("TINYDEM_FRAMING_REPORT") != nullptr; }

void check_span(const std::string& what, const Span2& s) {
  if (report())
    std::printf("framing: %-28s width %5.1f%%  height %5.1f%%  filled %5.1f%%\n", what.c_str(), 100 * s.x, 100 * s.y,
                100 * s.filled);
  INFO(what << ": content spans " << 100 * s.x << "% of the width, " << 100 * s.y << "% of the height");
  CHECK(std::max(s.x, s.y) >= 0.6);
}

render::RenderSettings scene_settings(const Scene& scene) {
  std::vector<EventSpec> cues;
  for (const EventSpec& e : scene.events)
    if (e.action == EventAction::Camera) cues.push_back(e);
  return picture_settings({scene.camera, scene.render, cues}, scene_defaults(scene), {kWidth, kHeight}, scene.file);
}

// The diameter in pixels of a bead of the scene's mean radius at the point
// the camera looks at, in a 1280x720 picture.
double bead_pixels(const render::RenderSettings& s, const PictureDefaults& d) {
  const render::View v = render::camera_view(s, 0);
  const double pixels = 0.5 * 720 * v.proj[1][1];
  return 2 * 0.5 * (d.radius_lo + d.radius_hi) * pixels / glm::length(v.target - v.eye);
}

// The initial state of the scene (frame 0 of a run: mesh and particles).
render::Image first_frame(const Scene& scene) {
  render::RenderSettings s = scene_settings(scene);
  s.overlay = false;
  std::vector<Vec3> x, v;
  std::vector<double> R;
  std::vector<Quat> q;
  for (const ParticleRow& p : scene.particles) {
    x.push_back(p.x);
    v.push_back(p.v);
    R.push_back(p.R);
    q.push_back(p.q);
  }
  render::FrameInput f;
  f.x = x;
  f.v = v;
  f.R = R;
  f.q = q;
  f.mesh = &scene.mesh;
  render::Renderer renderer(s);
  return renderer.render(f);
}

bool has_quick(const std::string& name) {
  return slurp(resolve_scene(name)).find("\n[quick]") != std::string::npos;
}

}  // namespace

TEST_CASE("render framing: the first frames of the built-in scenes fill the picture", "[render][framing]") {
  for (const std::string& name : builtin_scenes()) {
    for (const bool quick : {false, true}) {
      if (quick && !has_quick(name)) continue;
      const Scene scene = read_scene(resolve_scene(name), {}, quick);
      const render::RenderSettings s = scene_settings(scene);
      const double beads = bead_pixels(s, scene_defaults(scene));
      if (report())
        std::printf("framing: %-28s beads %.1f px across at 1280x720\n", (name + (quick ? " --quick" : "")).c_str(),
                    beads);
      // Large enough that a bead's pattern, and so its rotation, shows.
      INFO(name << (quick ? " --quick" : "") << ": beads " << beads << " px across in a 1280x720 picture");
      CHECK(beads >= 14.5);
      check_span(name + (quick ? " --quick" : "") + " first frame", content_span(first_frame(scene), s.background));
    }
  }
}

// Named "scene ..." like the other whole-scene runs: scripts/test.sh runs
// them in the Release build only (minutes each under the sanitizers). The
// same runs serve `tinydem render`, which must draw every frame again byte
// for byte from what the run left.
TEST_CASE("scene quick runs: their last frames fill the picture and tinydem render redraws them byte for byte",
          "[render][framing][redraw]") {
  TempDir tmp;
  for (const std::string& name : builtin_scenes()) {
    const fs::path out = tmp.dir / name;
    std::vector<std::string> args{"run", name, "--out", out.string(), "--size", "640x360",
                                  "--set", "render.overlay=false"};
    if (has_quick(name)) {
      args.push_back("--quick");
    } else {  // a short pour: fewer beads, half a second
      for (const char* o : {"spawn[0].count=400", "run.duration=0.5", "run.frames=5"}) {
        args.push_back("--set");
        args.push_back(o);
      }
    }
    const Run r = run_tinydem(args, tmp.dir);
    INFO(r.err);
    REQUIRE(r.code == 0);
    std::vector<std::string> frames;
    for (int k = 0; fs::exists(out / frame_name("frame", k, "png")); ++k)
      frames.push_back((out / frame_name("frame", k, "png")).string());
    REQUIRE(frames.size() >= 2);
    const Scene scene = read_scene(resolve_scene(name), {}, has_quick(name));
    const Vec3 background = scene_settings(scene).background;
    check_span(name + " run, frame 0", content_span(render::read_png_rgba(frames.front()), background));
    check_span(name + " run, last frame", content_span(render::read_png_rgba(frames.back()), background));
    const fs::path again = tmp.dir / (name + "_again");
    const Run redraw = run_tinydem({"render", out.string(), "--out", again.string()}, tmp.dir);
    INFO(redraw.err);
    REQUIRE(redraw.code == 0);
    CHECK(numbers_of(again, "frame", "png").size() == frames.size());
    const std::vector<int> differ = differing_frames(out, again);
    INFO("frames that differ: " << differ.size());
    CHECK(differ.empty());
    fs::remove_all(out);
    fs::remove_all(again);
  }
}
