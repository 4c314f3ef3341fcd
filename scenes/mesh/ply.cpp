// PLY meshes (ascii 1.0, binary_little_endian 1.0, binary_big_endian 1.0):
// the `vertex` element's x, y, z and the `face` element's vertex_indices (or
// vertex_index) lists of 3 vertices (triangles) or 4 (parallelograms in
// cyclic order: rectangles). Other elements and properties are read past.
// Errors name the line in the header and in ASCII data, the element index in
// binary data.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <sstream>

#include "scenes/mesh/readers.hpp"

namespace tinydem::mesh_io {

namespace {

enum class Type { i8, u8, i16, u16, i32, u32, f32, f64 };

bool parse_type(const std::string& name, Type& t) {
  static const std::pair<const char*, Type> names[] = {
      {"char", Type::i8},   {"int8", Type::i8},     {"uchar", Type::u8},   {"uint8", Type::u8},
      {"short", Type::i16}, {"int16", Type::i16},   {"ushort", Type::u16}, {"uint16", Type::u16},
      {"int", Type::i32},   {"int32", Type::i32},   {"uint", Type::u32},   {"uint32", Type::u32},
      {"float", Type::f32}, {"float32", Type::f32}, {"double", Type::f64}, {"float64", Type::f64}};
  for (const auto& [n, type] : names)
    if (name == n) return t = type, true;
  return false;
}

int size_of(Type t) {
  switch (t) {
    case Type::i8: case Type::u8: return 1;
    case Type::i16: case Type::u16: return 2;
    case Type::i32: case Type::u32: case Type::f32: return 4;
    case Type::f64: return 8;
  }
  return 1;
}

struct Property {
  std::string name;
  bool list = false;
  Type count = Type::u8, type = Type::f32;
};

struct Declared {
  std::string name;
  long long count = 0;
  std::vector<Property> properties;
};

enum class Format { ascii, little, big };

struct Header {
  Format format = Format::ascii;
  std::vector<Declared> elements;
  std::size_t body = 0;  // byte offset of the data
  int lines = 0;         // lines of the header
};

Header read_header(const std::string& path, const std::string& data) {
  Header h;
  bool has_format = false;
  std::size_t pos = 0;
  for (int line = 1;; ++line) {
    if (pos >= data.size()) fail(path, line, "file ends early: expected 'end_header'");
    const std::size_t eol = data.find('\n', pos);
    std::string text = data.substr(pos, eol == std::string::npos ? std::string::npos : eol - pos);
    pos = eol == std::string::npos ? data.size() : eol + 1;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    std::istringstream words(text);
    const std::vector<std::string> t{std::istream_iterator<std::string>(words), std::istream_iterator<std::string>()};
    if (line == 1) {
      if (t.size() != 1 || t[0] != "ply") fail(path, line, "expected the header 'ply'");
      continue;
    }
    if (t.empty() || t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "end_header") {
      if (!has_format) fail(path, line, "expected a 'format' line before 'end_header'");
      h.body = pos;
      h.lines = line;
      return h;
    }
    if (t[0] == "format") {
      if (t.size() != 3 || t[2] != "1.0")
        fail(path, line, "expected 'format ascii|binary_little_endian|binary_big_endian 1.0'");
      if (t[1] == "ascii") h.format = Format::ascii;
      else if (t[1] == "binary_little_endian") h.format = Format::little;
      else if (t[1] == "binary_big_endian") h.format = Format::big;
      else fail(path, line, "unknown format '" + t[1] + "': expected ascii, binary_little_endian or binary_big_endian");
      has_format = true;
    } else if (t[0] == "element") {
      long long n = 0;
      if (t.size() != 3 || !parse_integer(t[2], n) || n < 0)
        fail(path, line, "expected 'element NAME COUNT' (COUNT >= 0)");
      h.elements.push_back({t[1], n, {}});
    } else if (t[0] == "property") {
      if (h.elements.empty()) fail(path, line, "a property before any 'element' line");
      Property p;
      const bool list = t.size() >= 2 && t[1] == "list";
      if (list ? t.size() != 5 : t.size() != 3)
        fail(path, line, "expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
      p.list = list;
      p.name = t.back();
      if (!parse_type(t[t.size() - 2], p.type)) fail(path, line, "unknown property type '" + t[t.size() - 2] + "'");
      if (list && (!parse_type(t[2], p.count) || p.count == Type::f32 || p.count == Type::f64))
        fail(path, line, "list count type '" + t[2] + "': expected an integer type (uchar, int, ...)");
      h.elements.back().properties.push_back(p);
    } else {
      fail(path, line, "unknown header line '" + t[0] + "': expected format, element, property, comment or end_header");
    }
  }
}

// The values of the data, in order; errors say which element they belong to.
class Body {
 public:
  Body(const std::string& path, const std::string& data, const Header& h)
      : path_(path), data_(data), format_(h.format), pos_(h.body), line_(h.lines + 1), last_line_(h.lines) {}

  double next(Type t, const std::string& what) {
    return format_ == Format::ascii ? next_text(what) : next_binary(t, what);
  }
  // An integer value in [0, hi).
  long long index(Type t, const std::string& what, long long hi, const std::string& name) {
    const double x = next(t, what);
    if (!(x >= 0 && x < static_cast<double>(hi)) || x != std::floor(x))
      error(what, name + " " + number(x) + " is not an integer in [0, " + std::to_string(hi) + ")");
    return static_cast<long long>(x);
  }
  [[noreturn]] void error(const std::string& what, const std::string& message) const {
    if (format_ == Format::ascii) fail(path_, line_, what + ": " + message);
    throw InputError(path_ + ": " + what + ": " + message);
  }
  void expect_end() {
    if (format_ != Format::ascii) {
      if (pos_ != data_.size())
        throw InputError(path_ + ": " + std::to_string(data_.size() - pos_) +
                         " bytes after the last element declared in the header");
      return;
    }
    if (!token().empty()) fail(path_, line_, "data after the last element declared in the header");
  }

 private:
  static std::string number(double x) {
    std::ostringstream s;
    s << x;
    return s.str();
  }
  // The next whitespace-separated word of ASCII data ("" at the end), counting lines.
  std::string token() {
    while (pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_])))
      if (data_[pos_++] == '\n') ++line_;
    const std::size_t start = pos_;
    while (pos_ < data_.size() && !std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
    if (pos_ > start) last_line_ = line_;
    return data_.substr(start, pos_ - start);
  }
  double next_text(const std::string& what) {
    const std::string w = token();
    if (w.empty()) fail(path_, last_line_, "file ends early (truncated?): expected more of " + what);
    double x = 0;
    if (!parse_double(w, x)) fail(path_, line_, what + ": malformed number '" + w + "'");
    return x;
  }
  double next_binary(Type t, const std::string& what) {
    const int n = size_of(t);
    if (data_.size() - pos_ < static_cast<std::size_t>(n))
      throw InputError(path_ + ": " + what + ": the binary data ends early (truncated?)");
    std::uint64_t u = 0;
    for (int b = 0; b < n; ++b) {
      const int k = format_ == Format::little ? n - 1 - b : b;
      u = (u << 8) | static_cast<unsigned char>(data_[pos_ + k]);
    }
    pos_ += n;
    switch (t) {
      case Type::i8: return static_cast<std::int8_t>(u);
      case Type::u8: return static_cast<std::uint8_t>(u);
      case Type::i16: return static_cast<std::int16_t>(u);
      case Type::u16: return static_cast<std::uint16_t>(u);
      case Type::i32: return static_cast<std::int32_t>(u);
      case Type::u32: return static_cast<std::uint32_t>(u);
      case Type::f32: {
        const std::uint32_t u32 = static_cast<std::uint32_t>(u);
        float f = 0;
        std::memcpy(&f, &u32, sizeof f);
        return f;
      }
      case Type::f64: {
        double d = 0;
        std::memcpy(&d, &u, sizeof d);
        return d;
      }
    }
    return 0;
  }

  const std::string& path_;
  const std::string& data_;
  Format format_;
  std::size_t pos_;
  int line_;       // ASCII: the line pos_ is on
  int last_line_;  // ASCII: the line of the last word read
};

// A list property's length, then its items are skipped.
void skip(Body& body, const Property& p, const std::string& what) {
  if (!p.list) return void(body.next(p.type, what));
  const long long n = body.index(p.count, what, 1LL << 32, "list length");
  for (long long k = 0; k < n; ++k) body.next(p.type, what);
}

bool is_index_list(const Property& p) { return p.list && (p.name == "vertex_indices" || p.name == "vertex_index"); }

}  // namespace

std::vector<Element> read_ply(const std::string& path, const std::string& data, double radius, int group) {
  const Header h = read_header(path, data);
  const Declared* vertex_decl = nullptr;
  const Declared* face_decl = nullptr;
  for (const Declared& d : h.elements) {
    if (d.name == "vertex") vertex_decl = &d;
    if (d.name == "face") face_decl = &d;
  }
  for (const char* c : {"x", "y", "z"}) {
    bool found = false;
    for (const Property& p : vertex_decl ? vertex_decl->properties : std::vector<Property>{})
      found = found || (!p.list && p.name == c);
    if (!found) fail(path, h.lines, std::string("the header declares no 'vertex' element with a property '") + c + "'");
  }
  bool has_list = false;
  for (const Property& p : face_decl ? face_decl->properties : std::vector<Property>{}) has_list |= is_index_list(p);
  if (!has_list)
    fail(path, h.lines, "the header declares no 'face' element with a 'vertex_indices' list: expected a mesh of faces");
  if (face_decl->count == 0) fail(path, h.lines, "zero faces");

  Body body(path, data, h);
  std::vector<Vec3> vertices;
  std::vector<Element> elements;
  for (const Declared& d : h.elements) {
    if (d.properties.empty()) continue;  // holds no data
    for (long long i = 0; i < d.count; ++i) {
      const std::string what = d.name + " " + std::to_string(i);
      Vec3 v;
      Element e;
      e.radius = radius;
      e.group = group;
      bool face_read = false;
      for (const Property& p : d.properties) {
        if (&d == vertex_decl && !p.list && (p.name == "x" || p.name == "y" || p.name == "z")) {
          const double x = body.next(p.type, what);
          if (!std::isfinite(x)) body.error(what, "coordinate " + p.name + " must be finite");
          v[p.name[0] - 'x'] = x;
        } else if (&d == face_decl && is_index_list(p) && !face_read) {
          face_read = true;
          const long long n = body.index(p.count, what, 1LL << 32, "vertex count");
          if (n != 3 && n != 4)
            body.error(what, "expected 3 or 4 vertices (a triangle or a parallelogram), got " + std::to_string(n) +
                                 "; triangulate the mesh");
          e.shape = n == 3 ? Shape::Triangle : Shape::Rectangle;
          for (long long k = 0; k < n; ++k) {
            // Vertices come before faces in every PLY writer we know; required here.
            const long long index = body.index(p.type, what, static_cast<long long>(vertices.size()), "vertex index");
            e.v[k] = vertices[index];
          }
          if (n == 4 && !is_parallelogram(e))
            body.error(what, "the 4 vertices are not a parallelogram in cyclic order (v0 + v2 = v1 + v3); "
                             "triangulate the mesh");
        } else {
          skip(body, p, what);
        }
      }
      if (&d == vertex_decl) vertices.push_back(v);
      if (&d == face_decl) elements.push_back(e);
    }
  }
  body.expect_end();
  return elements;
}

}  // namespace tinydem::mesh_io
