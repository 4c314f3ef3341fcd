// Regression tests from fuzzing the readers (tests/fuzz, scripts/fuzz.sh).
//
// Every seed of tests/fuzz/corpus/<reader>/ is replayed through its reader
// here too, so that the normal and the sanitizer test builds check them on
// every run: valid seeds must read, invalid ones must throw InputError, and
// nothing may throw anything else. Inputs that made a fuzz target crash,
// hang or report go below as their own cases (see docs/stability.md).
#include <unistd.h>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "scenes/files/input_error.hpp"
#include "scenes/files/particle_table.hpp"
#include "scenes/scene_file/scene.hpp"
#include "scenes/mesh/read_mesh.hpp"

using namespace tinydem;
namespace fs = std::filesystem;

namespace {

const fs::path kCorpus = fs::path(TINYDEM_SOURCE_DIR) / "tests" / "fuzz" / "corpus";

// A private directory with the helper files the scene seeds refer to (the
// same as the fuzz target writes), removed at the end.
struct ScratchDir {
  fs::path dir;
  ScratchDir() {
    static int count = 0;
    dir = fs::temp_directory_path() / ("tinydem_fuzzreg_" + std::to_string(::getpid()) + "_" + std::to_string(count++));
    fs::remove_all(dir);
    fs::create_directories(dir);
    write("particles.csv", "x,y,z,R,vx,vy,vz,q0,q1,q2,q3,wx,wy,wz\n0,0,0.5,0.01,0,0,0,1,0,0,0,0,0,0\n");
    write("mesh.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2 1\n4 0 1 2 3\n");
    write("mesh.stl",
          "solid s\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
          "endsolid s\n");
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(dir, ignored);
  }
  std::string write(const std::string& name, const std::string& bytes) const {
    const fs::path p = dir / name;
    std::ofstream out(p, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return p.string();
  }
};

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

enum class Outcome { Read, InputErrorThrown, OtherException };

// Feeds bytes to the reader of `kind` the way its fuzz target does.
Outcome feed(const std::string& kind, const std::string& bytes, std::string& message) {
  ScratchDir scratch;
  try {
    if (kind == "scene") {
      read_scene(scratch.write("scene.toml", bytes));
    } else if (kind == "off") {
      read_mesh_file(scratch.write("mesh_in.off", bytes), 0.0005, {0.001, 0.002, 0.0}, 3);
    } else if (kind == "stl") {
      read_mesh_file(scratch.write("mesh_in.stl", bytes), 0.0005, {}, 1);
    } else if (kind == "csv") {
      read_particles_csv(scratch.write("particles_in.csv", bytes));
    } else {
      FAIL("unknown reader " << kind);
    }
    return Outcome::Read;
  } catch (const InputError& e) {
    message = e.what();
    return Outcome::InputErrorThrown;
  } catch (const std::exception& e) {
    message = std::string("not an InputError: ") + e.what();
    return Outcome::OtherException;
  } catch (...) {
    message = "a non-std exception";
    return Outcome::OtherException;
  }
}

}  // namespace

TEST_CASE("fuzz seeds: valid inputs read, invalid ones throw InputError", "[stability][fuzz]") {
  // The seeds that are valid input; every other seed is invalid. (off/colour.off
  // has trailing colour values, allowed only when no radii table is given: the
  // fuzz target and this test give one.)
  const std::set<std::string> valid = {"scene/pour.toml",     "scene/particles.toml",    "scene/files.toml",
                                       "scene/builders.toml",
                                       "off/all_shapes.off",  "off/radius_index.off",
                                       "stl/ascii_two.stl",   "stl/binary_two.stl",      "stl/binary_solid_header.stl",
                                       "csv/two_rows.csv",    "csv/bom_crlf.csv",        "csv/header_only.csv"};
  int seeds = 0;
  for (const std::string kind : {"scene", "off", "stl", "csv"}) {
    REQUIRE(fs::is_directory(kCorpus / kind));
    for (const auto& entry : fs::directory_iterator(kCorpus / kind)) {
      const std::string name = kind + "/" + entry.path().filename().string();
      std::string message;
      const Outcome out = feed(kind, read_bytes(entry.path()), message);
      INFO(name << ": " << message);
      CHECK(out != Outcome::OtherException);
      if (valid.count(name))
        CHECK(out == Outcome::Read);
      else
        CHECK(out == Outcome::InputErrorThrown);
      ++seeds;
    }
  }
  CHECK(seeds >= 4 * 5);
}
