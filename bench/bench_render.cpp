// The rendering benchmark (docs/rendering.md): 1280x720 frames of 2,000,
// 20,000 and 100,000 spheres (a loose random bed in an open box), with PNG
// encoding.
//   bench_render [--counts 2000,20000,100000] [--size 1280x720] [--frames 6] [--out DIR]
// Prints, per count: render time per frame (draw + read back; wall clock,
// and the CPU time of all the process's threads, llvmpipe's included), PNG
// encoding time per frame, and the wall time per frame of the pipeline a run
// uses (rendering on this thread, encoding on the PNG worker). On a machine
// shared with other jobs the CPU time is the steadier figure. --out keeps
// the last frame of each count as DIR/bench_<count>.png.
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "render/png.hpp"
#include "render/png_worker.hpp"
#include "render/renderer.hpp"

using namespace tinydem;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double cpu_seconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

Element rect(const Vec3& v0, const Vec3& v1, const Vec3& v3) {
  Element e;
  e.shape = Shape::Rectangle;
  e.v = {v0, v1, v1 + (v3 - v0), v3};
  return e;
}

struct Bed {
  std::vector<Vec3> x, v;
  std::vector<double> R;
  std::vector<Quat> q;
  Mesh mesh;
  Box box;
};

// n spheres of radius 2 to 3 mm at random in a square box filled to its half
// width (overlaps do not matter to the renderer), random orientations and speeds.
Bed make_bed(std::size_t n) {
  Bed b;
  const double r_mean = 0.0025, volume = n * 4.0 / 3.0 * M_PI * r_mean * r_mean * r_mean / 0.55;
  const double L = std::cbrt(volume / 4);  // box [-L, L]^2, filled to height L
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> gauss(0, 1);
  for (std::size_t i = 0; i < n; ++i) {
    b.x.push_back({L * (2 * u(rng) - 1), L * (2 * u(rng) - 1), L * u(rng)});
    b.R.push_back(0.002 + 0.001 * u(rng));
    b.v.push_back({0.3 * gauss(rng), 0.3 * gauss(rng), 0.3 * gauss(rng)});
    b.q.push_back(normalized(Quat{gauss(rng), gauss(rng), gauss(rng), gauss(rng)}));
  }
  const double H = 1.5 * L;
  b.mesh.groups.push_back({});
  b.mesh.elements.push_back(rect({-L, -L, 0}, {L, -L, 0}, {-L, L, 0}));
  b.mesh.elements.push_back(rect({-L, -L, 0}, {-L, L, 0}, {-L, -L, H}));
  b.mesh.elements.push_back(rect({L, -L, 0}, {L, -L, H}, {L, L, 0}));
  b.mesh.elements.push_back(rect({-L, -L, 0}, {-L, -L, H}, {L, -L, 0}));
  b.mesh.elements.push_back(rect({-L, L, 0}, {L, L, 0}, {-L, L, H}));
  b.box = {{-L, -L, 0}, {L, L, H}};
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> counts = {2000, 20000, 100000};
  int width = 1280, height = 720, frames = 6;
  std::string out;
  for (int k = 1; k + 1 < argc; k += 2) {
    const std::string a = argv[k], value = argv[k + 1];
    if (a == "--counts") {
      counts.clear();
      std::stringstream ss(value);
      for (std::string item; std::getline(ss, item, ',');) counts.push_back(std::stoul(item));
    } else if (a == "--size") {
      std::sscanf(value.c_str(), "%dx%d", &width, &height);
    } else if (a == "--frames") {
      frames = std::atoi(value.c_str());
    } else if (a == "--out") {
      out = value;
    } else {
      std::fprintf(stderr, "bench_render: unknown option '%s'\n", a.c_str());
      return 2;
    }
  }

  for (std::size_t n : counts) {
    const Bed bed = make_bed(n);
    render::RenderSettings s;
    s.width = width;
    s.height = height;
    s.camera.frame = bed.box;
    s.camera.target = {0, 0, 0.5 * bed.box.hi.z};
    s.color_by = render::ColorBy::Speed;
    s.range_hi = 1.0;
    s.title = "bench_render";
    render::Renderer renderer(s);
    render::FrameInput f;
    f.x = bed.x;
    f.R = bed.R;
    f.q = bed.q;
    f.v = bed.v;
    f.mesh = &bed.mesh;

    renderer.render(f);  // warm-up: shaders are compiled on first use
    double render_s = 0, render_cpu_s = 0, encode_s = 0;
    render::Image last;
    for (int k = 0; k < frames; ++k) {
      f.time = 0.01 * k;
      f.frame = k;
      auto t0 = Clock::now();
      const double c0 = cpu_seconds();
      last = renderer.render(f);
      render_s += seconds_since(t0);
      render_cpu_s += cpu_seconds() - c0;
      t0 = Clock::now();
      const std::vector<std::uint8_t> png = render::encode_png(last);
      encode_s += seconds_since(t0);
    }
    // The pipeline of a run: render here, encode and write on the worker.
    const std::string dir = out.empty() ? "/tmp" : out;
    const auto t0 = Clock::now();
    {
      render::PngWorker worker;
      for (int k = 0; k < frames; ++k) {
        f.frame = k;
        worker.submit(dir + "/bench_render_tmp.png", renderer.render(f));
      }
      worker.finish();
    }
    const double pipeline_s = seconds_since(t0);
    std::remove((dir + "/bench_render_tmp.png").c_str());
    if (!out.empty()) render::write_file_atomically(out + "/bench_" + std::to_string(n) + ".png", render::encode_png(last));
    std::printf(
        "%7zu spheres %dx%d: render %6.1f ms/frame (CPU %6.1f ms), PNG encode %5.1f ms/frame, pipelined %6.1f "
        "ms/frame\n",
        n, width, height, 1e3 * render_s / frames, 1e3 * render_cpu_s / frames, 1e3 * encode_s / frames,
        1e3 * pipeline_s / frames);
    std::fflush(stdout);
  }
  return 0;
}
