// CSV frames, atomic writes and ParaView output.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "scenes/files/atomic_file.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/files/particle_table.hpp"
#include "scenes/output/vtk_writer.hpp"

namespace fs = std::filesystem;
using namespace tinydem;

namespace {

// A fresh directory, removed with its content at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    static int count = 0;
    path = fs::temp_directory_path() /
           ("tinydem_io_" + std::to_string(::getpid()) + "_" + std::to_string(count++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ignored;
    fs::permissions(path, fs::perms::owner_all, fs::perm_options::add, ignored);
    fs::remove_all(path, ignored);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
  std::size_t entries() const {
    return std::distance(fs::directory_iterator(path), fs::directory_iterator());
  }
};

void write_raw(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  REQUIRE(f);
  REQUIRE(std::fwrite(text.data(), 1, text.size(), f) == text.size());
  REQUIRE(std::fclose(f) == 0);
}

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// Values over the whole double range: random magnitudes 1e-300..1e300 of
// either sign, and now and then a special one (subnormal, extreme, zero).
struct ValueSource {
  std::mt19937_64 rng{20240611};

  double any() {
    static const double special[] = {0.0,      -0.0, DBL_TRUE_MIN, -DBL_TRUE_MIN, DBL_MIN,        DBL_MAX,
                                     -DBL_MAX, 1.0,  0.1,          1.0 / 3.0,     5e-324 * 12345, 1e-310};
    if (std::uniform_int_distribution<int>(0, 9)(rng) == 0)
      return special[std::uniform_int_distribution<std::size_t>(0, std::size(special) - 1)(rng)];
    const double mantissa = std::uniform_real_distribution<double>(-10, 10)(rng);
    return mantissa * std::pow(10.0, std::uniform_int_distribution<int>(-300, 297)(rng));
  }
  double positive() {
    double r = std::abs(any());
    return r > 0 ? r : 1e-3;
  }
  Quat unit_quaternion() {
    std::normal_distribution<double> normal;
    Quat q{normal(rng), normal(rng), normal(rng), normal(rng)};
    if (std::uniform_int_distribution<int>(0, 4)(rng) == 0) q.x *= 1e-200;  // a tiny component
    return normalized(q);
  }
  Vec3 vec() { return {any(), any(), any()}; }
  ParticleRow row() {
    return {-1, vec(), positive(), vec(), unit_quaternion(), vec(), std::uniform_int_distribution<std::uint32_t>(0, 255)(rng)};
  }
};

void require_bitwise_equal(const ParticleRow& a, const ParticleRow& b) {
  const double va[] = {a.x.x, a.x.y, a.x.z, a.R,   a.v.x, a.v.y, a.v.z,
                       a.q.w, a.q.x, a.q.y, a.q.z, a.w.x, a.w.y, a.w.z};
  const double vb[] = {b.x.x, b.x.y, b.x.z, b.R,   b.v.x, b.v.y, b.v.z,
                       b.q.w, b.q.x, b.q.y, b.q.z, b.w.x, b.w.y, b.w.z};
  for (int k = 0; k < 14; ++k) {
    INFO("column " << k + 1 << ": wrote " << va[k] << ", read " << vb[k]);
    REQUIRE(bits(va[k]) == bits(vb[k]));
  }
  REQUIRE(a.species == b.species);
}

// The reading tests below write files without the id column (the format
// before it, still read); the id column has its own test.
const std::string kHeader = std::string(kParticleCsvHeaderWithoutId) + "\n";
const std::string kRow = "1,2,3,0.5,0,0,0,1,0,0,0,0,0,0\n";

// The message of the InputError that reading text as a CSV frame throws.
std::string csv_error(const TempDir& dir, const std::string& text) {
  const std::string path = dir.file("bad.csv");
  write_raw(path, text);
  try {
    read_particles_csv(path);
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("no InputError for:\n" << text);
  return {};
}

}  // namespace

TEST_CASE("CSV frames round-trip bit for bit", "[io]") {
  TempDir dir;
  ValueSource values;
  ParticleTable rows;
  for (int i = 0; i < 2000; ++i) rows.push_back(values.row());
  const std::string path = dir.file("frame.csv");
  write_particles_csv(path, rows);

  const ParticleTable back = read_particles_csv(path);
  REQUIRE(back.size() == rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    INFO("row " << i);
    require_bitwise_equal(rows[i], back[i]);
  }
  const std::string text = read_file(path);
  CHECK(text.rfind(std::string(kParticleCsvHeader) + "\n", 0) == 0);
  write_particles_csv(path, back);
  CHECK(read_file(path) == text);
  CHECK(dir.entries() == 1);  // no temporary file left
}

TEST_CASE("CSV frames carry each particle's id, and files without ids still read", "[io]") {
  TempDir dir;
  const std::string path = dir.file("frame.csv");
  ParticleTable rows(3);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    rows[k].R = 0.001;
    rows[k].x = {0.01 * double(k), 0, 0};
  }
  rows[0].id = 4, rows[1].id = 7, rows[2].id = 12;  // particles 0-3 and others have left
  write_particles_csv(path, rows);
  const std::string text = read_file(path);
  CHECK(text.rfind("id,x,y,z,R,", 0) == 0);
  CHECK(text.find("\n7,") != std::string::npos);
  const ParticleTable back = read_particles_csv(path);
  REQUIRE(back.size() == 3);
  CHECK(back[0].id == 4);
  CHECK(back[1].id == 7);
  CHECK(back[2].id == 12);
  CHECK(back[2].x == rows[2].x);
  // A row without ids gets none (-1); written again, its row number.
  write_raw(path, std::string(kParticleCsvHeaderWithoutId) + "\n1,2,3,0.5,4,5,6,1,0,0,0,7,8,9\n");
  const ParticleTable old = read_particles_csv(path);
  REQUIRE(old.size() == 1);
  CHECK(old[0].id == -1);
  CHECK(old[0].x == Vec3{1, 2, 3});
  // A bad id is an error naming the column.
  write_raw(path, std::string(kParticleCsvHeaderWithoutSpecies) + "\n-3,1,2,3,0.5,4,5,6,1,0,0,0,7,8,9\n");
  CHECK_THROWS_WITH(read_particles_csv(path), Catch::Contains("column 1 (id)"));
}

TEST_CASE("CSV frames carry each particle's species before the material; files without it read as species 0",
          "[io][species]") {
  TempDir dir;
  const std::string path = dir.file("frame.csv");
  CHECK(std::string(kParticleCsvHeader) == "id,x,y,z,R,vx,vy,vz,q0,q1,q2,q3,wx,wy,wz,species,material");
  ParticleTable rows(2);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    rows[k].id = std::int64_t(k);
    rows[k].R = 0.001;
  }
  rows[0].species = 3, rows[1].species = 255;
  write_particles_csv(path, rows);
  const std::string text = read_file(path);
  CHECK(text.rfind("id,x,y,z,R,vx,vy,vz,q0,q1,q2,q3,wx,wy,wz,species,material\n", 0) == 0);
  CHECK(text.find(",0,0,0,3,0\n") != std::string::npos);
  CHECK(text.find(",0,0,0,255,0\n") != std::string::npos);
  const ParticleTable back = read_particles_csv(path);
  REQUIRE(back.size() == 2);
  CHECK(back[0].species == 3);
  CHECK(back[1].species == 255);
  // The header before the species column: species 0.
  write_raw(path, std::string(kParticleCsvHeaderWithoutSpecies) + "\n5,1,2,3,0.5,4,5,6,1,0,0,0,7,8,9\n");
  const ParticleTable old = read_particles_csv(path);
  REQUIRE(old.size() == 1);
  CHECK(old[0].id == 5);
  CHECK(old[0].species == 0);
  CHECK(old[0].w == Vec3{7, 8, 9});
  // A species that is not a whole number in 0..255 names its column.
  for (const char* bad : {"256", "-1", "1.5", "", "x"}) {
    INFO("species '" << bad << "'");
    write_raw(path, std::string(kParticleCsvHeader) + "\n5,1,2,3,0.5,4,5,6,1,0,0,0,7,8,9," + bad + ",0\n");
    CHECK_THROWS_WITH(read_particles_csv(path), Catch::Contains(":2: column 16 (species): expected a whole number in 0..255"));
  }
}

TEST_CASE("CSV frames: header only, CRLF, blank lines and a missing final newline", "[io]") {
  TempDir dir;
  const std::string path = dir.file("frame.csv");
  write_raw(path, kHeader);
  CHECK(read_particles_csv(path).empty());
  write_raw(path, kParticleCsvHeader);
  CHECK(read_particles_csv(path).empty());
  write_particles_csv(path, {});
  CHECK(read_particles_csv(path).empty());

  write_raw(path, std::string(kParticleCsvHeaderWithoutId) + "\r\n\r\n1,2,3,0.5,4,5,6,1,0,0,0,7,8,9\r\n  \r\n" +
                      " -1 , 2e-3 ,3,\t0.25,0,0,0,0,0,0,1,0,0,0");
  const ParticleTable rows = read_particles_csv(path);
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].x == Vec3{1, 2, 3});
  CHECK(rows[0].R == 0.5);
  CHECK(rows[0].v == Vec3{4, 5, 6});
  CHECK(rows[0].w == Vec3{7, 8, 9});
  CHECK(rows[1].x == Vec3{-1, 2e-3, 3});
  CHECK(rows[1].R == 0.25);
  CHECK(rows[1].q.z == 1.0);
}

TEST_CASE("CSV frames: a quaternion close to unit length is normalised", "[io]") {
  TempDir dir;
  const std::string path = dir.file("frame.csv");
  write_raw(path, kHeader + "0,0,0,1,0,0,0,0.6000003,0.8,0,0,0,0,0\n");
  const ParticleTable rows = read_particles_csv(path);
  REQUIRE(rows.size() == 1);
  CHECK(std::abs(norm2(rows[0].q) - 1) < 4 * DBL_EPSILON);
  CHECK(rows[0].q.w == Approx(0.6).epsilon(1e-6));
}

TEST_CASE("CSV frames: each error names the file and the line", "[io]") {
  TempDir dir;
  const std::string at = dir.file("bad.csv") + ":";
  struct Case {
    const char* what;
    std::string text;
    int line;
    const char* says;
  };
  const std::string ok = kHeader + kRow;  // rows follow on line 3
  const Case cases[] = {
      {"empty file", "", 1, "empty file"},
      {"no header", kRow, 1, "header"},
      {"header with a column missing", "x,y,z,R,vx,vy,vz,q0,q1,q2,q3,wx,wy\n" + kRow, 1, "header"},
      {"blank first line", "\n" + kHeader + kRow, 1, "header"},
      {"13 columns", ok + "1,2,3,0.5,0,0,0,1,0,0,0,0,0\n", 3, "found 13"},
      {"15 columns", ok + "1,2,3,0.5,0,0,0,1,0,0,0,0,0,0,0\n", 3, "found 15"},
      {"trailing comma", ok + "1,2,3,0.5,0,0,0,1,0,0,0,0,0,0,\n", 3, "found 15"},
      {"word", ok + "1,abc,3,0.5,0,0,0,1,0,0,0,0,0,0\n", 3, "column 2 (y): expected a number"},
      {"empty field", ok + "1,2,,0.5,0,0,0,1,0,0,0,0,0,0\n", 3, "column 3 (z): expected a number"},
      {"trailing junk", ok + "1,2,3,0.5,0,0,0,1,0,0,0,0,0,7x\n", 3, "column 14 (wz): expected a number"},
      {"two points", ok + "1,2,3,0.5,1.2.3,0,0,1,0,0,0,0,0,0\n", 3, "column 5 (vx)"},
      {"space inside", ok + "1,2,3,0.5,0,1 2,0,1,0,0,0,0,0,0\n", 3, "column 6 (vy)"},
      {"after blank lines", ok + "\n\r\n" + "1,2,3,0.5,0,0,0,1,0,0,0,0,0,#\n", 5, "column 14"},
      {"nan", ok + "nan,2,3,0.5,0,0,0,1,0,0,0,0,0,0\n", 3, "column 1 (x): expected a finite number"},
      {"inf", ok + "1,2,3,0.5,0,0,-inf,1,0,0,0,0,0,0\n", 3, "column 7 (vz): expected a finite number"},
      {"overflow", ok + "1,2,3,1e400,0,0,0,1,0,0,0,0,0,0\n", 3, "column 4 (R): expected a finite number"},
      {"zero radius", ok + "1,2,3,0,0,0,0,1,0,0,0,0,0,0\n", 3, "expected a radius > 0"},
      {"negative radius", ok + "1,2,3,-0.5,0,0,0,1,0,0,0,0,0,0\n", 3, "expected a radius > 0"},
      {"long quaternion", ok + "1,2,3,0.5,0,0,0,1,0.1,0,0,0,0,0\n", 3, "expected a unit quaternion"},
      {"zero quaternion", ok + "1,2,3,0.5,0,0,0,0,0,0,0,0,0,0\n", 3, "expected a unit quaternion"},
      {"quaternion off by 2e-6", ok + "1,2,3,0.5,0,0,0,1.000002,0,0,0,0,0,0\n", 3,
       "expected a unit quaternion"},
      {"huge quaternion", ok + "1,2,3,0.5,0,0,0,1e200,1e200,0,0,0,0,0\n", 3, "expected a unit quaternion"},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    const std::string message = csv_error(dir, c.text);
    INFO(message);
    CHECK(message.rfind(at + std::to_string(c.line) + ": ", 0) == 0);
    CHECK(message.find(c.says) != std::string::npos);
    CHECK(message.find('\n') == std::string::npos);
  }
}

TEST_CASE("CSV frames: a file that cannot be read", "[io]") {
  TempDir dir;
  const std::string missing = dir.file("missing.csv");
  CHECK_THROWS_WITH(read_particles_csv(missing), missing + ": cannot open: " + std::strerror(ENOENT));
  CHECK_THROWS_AS(read_particles_csv(missing), InputError);
  CHECK_THROWS_WITH(read_particles_csv(dir.path.string()), Catch::Contains(dir.path.string() + ": cannot "));
  CHECK_THROWS_AS(read_particles_csv(dir.path.string()), InputError);
}

TEST_CASE("Atomic writes replace the file and leave nothing behind", "[io]") {
  TempDir dir;
  const std::string path = dir.file("out.txt");
  write_file_atomically(path, [](std::FILE* f) { put(f, "old %d\n", 1); });
  CHECK(read_file(path) == "old 1\n");
  write_file_atomically(path, [](std::FILE* f) { put(f, "new %s\n", "text"); });
  CHECK(read_file(path) == "new text\n");
  CHECK(dir.entries() == 1);

  SECTION("an exception from fill is passed on and the old file kept") {
    CHECK_THROWS_WITH(write_file_atomically(path,
                                            [](std::FILE* f) {
                                              put(f, "partial");
                                              throw std::logic_error("stop");
                                            }),
                      "stop");
  }
  SECTION("a stream error left by fill is reported") {
    CHECK_THROWS_WITH(write_file_atomically(path,
                                            [](std::FILE* f) {
                                              put(f, "partial");
                                              std::fgetc(f);  // reading a write-only stream fails
                                            }),
                      Catch::StartsWith(path + ": cannot write: "));
  }
  SECTION("a directory in the way of the rename") {
    const std::string target = dir.file("subdir");
    fs::create_directory(target);
    CHECK_THROWS_WITH(write_file_atomically(target, [](std::FILE* f) { put(f, "x"); }),
                      Catch::StartsWith(target + ": cannot write: "));
    fs::remove(target);
  }
  CHECK(read_file(path) == "new text\n");
  CHECK(dir.entries() == 1);
}

TEST_CASE("Atomic writes into a missing or unwritable directory throw", "[io]") {
  TempDir dir;
  const auto fill = [](std::FILE* f) { put(f, "data\n"); };

  const std::string missing = dir.file("no/such/dir/out.csv");
  CHECK_THROWS_WITH(write_file_atomically(missing, fill),
                    missing + ": cannot write: " + std::strerror(ENOENT));

  write_raw(dir.file("plain"), "");
  const std::string under_file = dir.file("plain/out.csv");
  CHECK_THROWS_WITH(write_file_atomically(under_file, fill),
                    under_file + ": cannot write: " + std::strerror(ENOTDIR));
  CHECK(dir.entries() == 1);

  const std::string csv = dir.file("no/out.csv");
  CHECK_THROWS_AS(write_particles_csv(csv, {}), std::runtime_error);
  CHECK_THROWS_WITH(write_particles_vtp(csv, {}), Catch::StartsWith(csv + ": cannot write: "));
  CHECK_THROWS_WITH(write_pvd(csv, {}), Catch::StartsWith(csv + ": cannot write: "));

  const fs::path locked = dir.path / "locked";
  fs::create_directory(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  if (::access(locked.c_str(), W_OK) == 0) {
    WARN("running with permission to write everywhere (root?): unwritable directory not tested");
  } else {
    const std::string path = (locked / "out.csv").string();
    CHECK_THROWS_WITH(write_file_atomically(path, fill), path + ": cannot write: " + std::strerror(EACCES));
  }
  fs::permissions(locked, fs::perms::owner_all);
  CHECK(fs::is_empty(locked));
}

TEST_CASE("Atomic writes on a full disk throw and remove the temporary file", "[io]") {
  if (!fs::exists("/dev/full")) {
    WARN("no /dev/full: disk full not tested");
    return;
  }
  TempDir dir;
  const std::string path = dir.file("out.csv");
  // The temporary file, made a link to a device on which every write fails with ENOSPC.
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  fs::create_symlink("/dev/full", tmp);
  ParticleTable rows(10);
  for (ParticleRow& r : rows) r.R = 1;
  CHECK_THROWS_WITH(write_particles_csv(path, rows), path + ": cannot write: " + std::strerror(ENOSPC));
  CHECK(dir.entries() == 0);
}

namespace {

// "" if the tags of xml nest properly, else what is wrong.
std::string xml_nesting_error(const std::string& xml) {
  std::vector<std::string> open;
  for (std::size_t pos = xml.find('<'); pos != std::string::npos; pos = xml.find('<', pos)) {
    const std::size_t end = xml.find('>', pos);
    if (end == std::string::npos) return "unterminated tag";
    const std::string tag = xml.substr(pos + 1, end - pos - 1);
    pos = end + 1;
    if (tag.empty()) return "empty tag";
    if (tag.front() == '?') continue;
    if (tag.front() == '/') {
      if (open.empty() || open.back() != tag.substr(1)) return "unexpected <" + tag + ">";
      open.pop_back();
    } else if (tag.back() != '/') {
      open.push_back(tag.substr(0, tag.find_first_of(" \t\n")));
    }
  }
  return open.empty() ? "" : "unclosed <" + open.back() + ">";
}

// The value of attribute name in the first tag that contains marker.
std::string attribute(const std::string& xml, const std::string& marker, const std::string& name) {
  const std::size_t tag = xml.find(marker);
  if (tag == std::string::npos) return "(no " + marker + ")";
  const std::size_t start = xml.rfind('<', tag);
  const std::string text = xml.substr(start, xml.find('>', tag) - start);
  const std::size_t at = text.find(" " + name + "=\"");
  if (at == std::string::npos) return "(no " + name + ")";
  const std::size_t value = at + name.size() + 3;
  return text.substr(value, text.find('"', value) - value);
}

// The numbers of the DataArray called name.
std::vector<double> data_array(const std::string& xml, const std::string& name) {
  const std::size_t tag = xml.find("Name=\"" + name + "\"");
  REQUIRE(tag != std::string::npos);
  const std::size_t begin = xml.find('>', tag) + 1;
  const std::string body = xml.substr(begin, xml.find("</DataArray>", begin) - begin);
  std::vector<double> values;
  const char* s = body.c_str();
  for (char* end;; s = end) {
    const double v = std::strtod(s, &end);
    if (end == s) break;
    values.push_back(v);
  }
  REQUIRE(std::string(s).find_first_not_of(" \t\n") == std::string::npos);
  return values;
}

}  // namespace

TEST_CASE("VTP frames are well-formed PolyData with the particle arrays", "[io]") {
  TempDir dir;
  ValueSource values;
  ParticleTable rows;
  for (int i = 0; i < 7; ++i) rows.push_back(values.row());
  const std::string path = dir.file("frame.vtp");
  write_particles_vtp(path, rows);
  const std::string xml = read_file(path);
  INFO(xml);

  CHECK(xml.rfind("<?xml", 0) == 0);
  CHECK(xml_nesting_error(xml) == "");
  CHECK(attribute(xml, "<VTKFile", "type") == "PolyData");
  CHECK(attribute(xml, "<Piece", "NumberOfPoints") == "7");
  CHECK(attribute(xml, "<Piece", "NumberOfVerts") == "7");
  CHECK(attribute(xml, "Name=\"radius\"", "NumberOfComponents") == "1");
  CHECK(attribute(xml, "Name=\"velocity\"", "NumberOfComponents") == "3");
  CHECK(attribute(xml, "Name=\"angular_velocity\"", "NumberOfComponents") == "3");
  CHECK(attribute(xml, "Name=\"orientation\"", "NumberOfComponents") == "4");
  CHECK(attribute(xml, "Name=\"species\"", "NumberOfComponents") == "1");
  CHECK(attribute(xml, "Name=\"species\"", "type") == "Int32");

  const std::vector<double> x = data_array(xml, "position"), R = data_array(xml, "radius");
  const std::vector<double> v = data_array(xml, "velocity"), w = data_array(xml, "angular_velocity");
  const std::vector<double> q = data_array(xml, "orientation"), species = data_array(xml, "species");
  const std::vector<double> connectivity = data_array(xml, "connectivity"),
                            offsets = data_array(xml, "offsets");
  REQUIRE(x.size() == 21);
  REQUIRE(R.size() == 7);
  REQUIRE(v.size() == 21);
  REQUIRE(w.size() == 21);
  REQUIRE(q.size() == 28);
  REQUIRE(species.size() == 7);
  REQUIRE(connectivity.size() == 7);
  REQUIRE(offsets.size() == 7);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ParticleRow back{-1,
                           {x[3 * i], x[3 * i + 1], x[3 * i + 2]},
                           R[i],
                           {v[3 * i], v[3 * i + 1], v[3 * i + 2]},
                           {q[4 * i], q[4 * i + 1], q[4 * i + 2], q[4 * i + 3]},
                           {w[3 * i], w[3 * i + 1], w[3 * i + 2]},
                           static_cast<std::uint32_t>(species[i])};
    require_bitwise_equal(rows[i], back);
    CHECK(connectivity[i] == static_cast<double>(i));
    CHECK(offsets[i] == static_cast<double>(i + 1));
  }
  CHECK(dir.entries() == 1);
}

TEST_CASE("VTP frames without particles are well-formed", "[io]") {
  TempDir dir;
  const std::string path = dir.file("empty.vtp");
  write_particles_vtp(path, {});
  const std::string xml = read_file(path);
  CHECK(xml_nesting_error(xml) == "");
  CHECK(attribute(xml, "<Piece", "NumberOfPoints") == "0");
  CHECK(data_array(xml, "radius").empty());
}

TEST_CASE("PVD collections list the frames by time", "[io]") {
  TempDir dir;
  const std::string path = dir.file("run.pvd");
  write_pvd(path, {{0.0, "frames/f_0000.vtp"}, {0.1, "frames/f_0001.vtp"}, {1e-7, "a&b <\"c\">.vtp"}});
  const std::string xml = read_file(path);
  INFO(xml);
  CHECK(xml_nesting_error(xml) == "");
  CHECK(attribute(xml, "<VTKFile", "type") == "Collection");
  CHECK(attribute(xml, "frames/f_0000.vtp", "timestep") == "0");
  CHECK(std::strtod(attribute(xml, "frames/f_0001.vtp", "timestep").c_str(), nullptr) == 0.1);
  CHECK(attribute(xml, "a&amp;b &lt;&quot;c&quot;&gt;.vtp", "timestep") == "9.9999999999999995e-08");
  CHECK(attribute(xml, "timestep=\"0.1", "file") == "frames/f_0001.vtp");
  write_pvd(path, {});
  CHECK(xml_nesting_error(read_file(path)) == "");
}
