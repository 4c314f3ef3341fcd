// CSV frames of particle state: id,x,y,z,R,vx,vy,vz,q0,q1,q2,q3,wx,wy,wz,species,material
// (files without the material column, without the species column, and
// without the id column read too).
#include <array>
#include <cerrno>
#include <cfloat>
#include <climits>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "solver/material.hpp"
#include "scenes/files/atomic_file.hpp"
#include "scenes/files/input_error.hpp"
#include "scenes/files/particle_table.hpp"

namespace tinydem {

const char* const kParticleCsvHeader = "id,x,y,z,R,vx,vy,vz,q0,q1,q2,q3,wx,wy,wz,species,material";
const char* const kParticleCsvHeaderWithoutMaterial = "id,x,y,z,R,vx,vy,vz,q0,q1,q2,q3,wx,wy,wz,species";
const char* const kParticleCsvHeaderWithoutSpecies = "id,x,y,z,R,vx,vy,vz,q0,q1,q2,q3,wx,wy,wz";
const char* const kParticleCsvHeaderWithoutId = "x,y,z,R,vx,vy,vz,q0,q1,q2,q3,wx,wy,wz";

namespace {

constexpr int kColumns = 14;
using Columns = std::array<double, kColumns>;
constexpr const char* kColumnNames[kColumns] = {"x",  "y",  "z",  "R",  "vx", "vy", "vz",
                                                "q0", "q1", "q2", "q3", "wx", "wy", "wz"};

// How far |q| may be from 1 in the file before the row is rejected.
constexpr double kUnitTolerance = 1e-6;
// |q|^2 of a quaternion that was normalised in double precision is this close
// to 1; such a quaternion is kept bit for bit, so that frames round-trip exactly.
constexpr double kRoundOff = 8 * DBL_EPSILON;

// Where a row came from; fail() throws the one-line "<file>:<line>: ..." error.
struct Where {
  const std::string& path;
  int line;
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path + ":" + std::to_string(line) + ": " + what);
  }
};

// Splits text into lines, dropping "\n" or "\r\n"; a final newline ends the last line.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}

  bool next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    line = text_.substr(pos_, end - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end + 1;
    ++number_;
    return true;
  }
  int number() const { return number_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  int number_ = 0;
};

std::string_view trim(std::string_view s) {
  const std::size_t first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

// The text quoted in a message: at most 40 characters, control characters shown as '?'.
std::string quoted(std::string_view s) {
  std::string out(s.substr(0, 40));
  for (char& c : out)
    if (static_cast<unsigned char>(c) < 0x20) c = '?';
  return "\"" + out + (s.size() > 40 ? "...\"" : "\"");
}

std::vector<std::string_view> split(std::string_view line, char separator) {
  std::vector<std::string_view> fields;
  for (std::size_t start = 0;;) {
    const std::size_t end = line.find(separator, start);
    fields.push_back(line.substr(start, end == std::string_view::npos ? end : end - start));
    if (end == std::string_view::npos) return fields;
    start = end + 1;
  }
}

// q as read, if it is unit to round-off; normalised if it is unit to kUnitTolerance.
Quat unit_quaternion(const Quat& q, int shift, const Where& at) {
  const double n2 = norm2(q);
  if (!(std::abs(std::sqrt(n2) - 1) <= kUnitTolerance)) {
    char found[32];
    std::snprintf(found, sizeof found, "%.9g", std::sqrt(n2));
    at.fail("columns " + std::to_string(8 + shift) + "-" + std::to_string(11 + shift) +
            " (q0..q3): expected a unit quaternion (|q| = 1 to 1e-6), found |q| = " + found);
  }
  return std::abs(n2 - 1) <= kRoundOff ? q : normalized(q);
}

// Which of the optional columns a file has: the id first, then the species
// and the material last (a file with the material has the species too).
struct Layout {
  bool id = true, species = true, material = true;
  std::size_t columns() const { return kColumns + (id ? 1 : 0) + (species ? 1 : 0) + (material ? 1 : 0); }
  const char* header() const {
    return material  ? kParticleCsvHeader
           : species ? kParticleCsvHeaderWithoutMaterial
           : id      ? kParticleCsvHeaderWithoutSpecies
                     : kParticleCsvHeaderWithoutId;
  }
};

// A whole number in [0, max] of column `column` (1-based) named `name`.
std::int64_t parse_whole(std::string_view field, long long max, int column, const char* name, const Where& at) {
  const std::string text(trim(field));
  char* end = nullptr;
  errno = 0;
  const long long n = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno != 0 || n < 0 || n > max)
    at.fail("column " + std::to_string(column) + " (" + name + "): expected a whole number " +
            (max == LLONG_MAX ? std::string(">= 0") : "in 0.." + std::to_string(max)) + ", found " + quoted(field));
  return n;
}

ParticleRow parse_row(std::string_view line, const Layout& layout, const Where& at) {
  std::vector<std::string_view> fields = split(line, ',');
  const std::size_t expected = layout.columns();
  if (fields.size() != expected)
    at.fail("expected " + std::to_string(expected) + " columns " + layout.header() + ", found " +
            std::to_string(fields.size()));
  ParticleRow row;
  const int shift = layout.id ? 1 : 0;  // column numbers in messages count the id column
  const int species_at = kColumns + shift;  // 0-based; the material follows it
  if (layout.species)
    row.species =
        static_cast<std::uint32_t>(parse_whole(fields[species_at], kMaxSpecies, species_at + 1, "species", at));
  if (layout.material)
    row.material = static_cast<std::uint32_t>(
        parse_whole(fields[species_at + 1], kMaxMaterials - 1, species_at + 2, "material", at));
  if (layout.id) row.id = parse_whole(fields[0], LLONG_MAX, 1, "id", at);
  Columns c;
  for (int k = 0; k < kColumns; ++k) {
    const std::string_view field = fields[k + shift];
    const std::string text(trim(field));
    char* end = nullptr;
    c[k] = std::strtod(text.c_str(), &end);
    const std::string label = "column " + std::to_string(k + 1 + shift) + " (" + kColumnNames[k] + ")";
    if (text.empty() || end != text.c_str() + text.size()) at.fail(label + ": expected a number, found " + quoted(field));
    if (!std::isfinite(c[k])) at.fail(label + ": expected a finite number, found " + quoted(field));
  }
  row.x = {c[0], c[1], c[2]};
  row.R = c[3];
  if (!(row.R > 0))
    at.fail("column " + std::to_string(4 + shift) + " (R): expected a radius > 0, found " +
            quoted(trim(fields[3 + shift])));
  row.v = {c[4], c[5], c[6]};
  row.q = unit_quaternion({c[7], c[8], c[9], c[10]}, shift, at);
  row.w = {c[11], c[12], c[13]};
  return row;
}

// The columns the header names.
Layout check_header(LineReader& lines, const std::string& path) {
  const std::string expected = std::string("expected the header line ") + kParticleCsvHeader + " (or " +
                               kParticleCsvHeaderWithoutMaterial + ", or " + kParticleCsvHeaderWithoutSpecies +
                               ", or " + kParticleCsvHeaderWithoutId + ")";
  std::string_view line;
  if (!lines.next(line)) Where{path, 1}.fail(expected + ", found an empty file");
  if (line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);  // a UTF-8 byte order mark
  if (line == kParticleCsvHeader) return {true, true, true};
  if (line == kParticleCsvHeaderWithoutMaterial) return {true, true, false};
  if (line == kParticleCsvHeaderWithoutSpecies) return {true, false, false};
  if (line == kParticleCsvHeaderWithoutId) return {false, false, false};
  Where{path, 1}.fail(expected + ", found " + quoted(line));
}

Columns columns(const ParticleRow& r) {
  return {r.x.x, r.x.y, r.x.z, r.R, r.v.x, r.v.y, r.v.z, r.q.w, r.q.x, r.q.y, r.q.z, r.w.x, r.w.y, r.w.z};
}

}  // namespace

ParticleTable read_particles_csv(const std::string& path) {
  const std::string text = read_input_file(path);
  LineReader lines(text);
  const Layout layout = check_header(lines, path);
  ParticleTable rows;
  for (std::string_view line; lines.next(line);)
    if (!trim(line).empty()) rows.push_back(parse_row(line, layout, Where{path, lines.number()}));
  return rows;
}

void write_particles_csv(const std::string& path, const ParticleTable& rows) {
  write_file_atomically(path, [&](std::FILE* f) {
    put(f, "%s\n", kParticleCsvHeader);
    for (std::size_t r = 0; r < rows.size(); ++r) {
      const ParticleRow& row = rows[r];
      put(f, "%lld,", static_cast<long long>(row.id >= 0 ? row.id : std::int64_t(r)));
      const Columns c = columns(row);
      for (int k = 0; k < kColumns; ++k) put(f, "%.17g,", c[k]);
      put(f, "%u,%u\n", static_cast<unsigned>(row.species), static_cast<unsigned>(row.material));
    }
  });
}

}  // namespace tinydem
