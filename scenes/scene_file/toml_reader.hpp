// Typed access to a parsed TOML scene document, with the one-line error
// messages of the scene format ("<file>:<line>: <section.key>: <expected>").
// Shared by the readers of the scene's sections (scenes/scene_file/*.cpp).
#pragma once
#include <toml++/toml.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "solver/effects.hpp"
#include "solver/vec3.hpp"
#include "scenes/files/atomic_file.hpp"
#include "scenes/files/input_error.hpp"

namespace tinydem::scene_toml {

namespace fs = std::filesystem;

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// A table of the scene and the name messages use for it: "run", "particle[3]".
struct Section {
  const toml::table& table;
  std::string name;
};

// An accepted interval for a number, and how to say it in a message.
struct Range {
  double lo, hi;
  bool lo_open, hi_open;
  const char* text;  // empty: any finite number

  bool contains(double x) const {
    return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi);
  }
};

inline const Range kAnyNumber{-kInf, kInf, false, false, ""};
inline const Range kPositive{0, kInf, true, false, "> 0"};
inline const Range kNonNegative{0, kInf, false, false, ">= 0"};
inline const Range kRestitution{0, 1, true, false, "in (0, 1]"};
inline const Range kPoisson{-1, 0.5, true, true, "in (-1, 0.5)"};

inline std::string one_line(std::string_view text) {
  std::string s(text);
  std::replace(s.begin(), s.end(), '\n', ' ');
  return s;
}

inline std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

inline std::string join(const std::vector<std::string>& items) {
  std::string s;
  for (const auto& it : items) s += (s.empty() ? "" : ", ") + it;
  return s;
}

inline std::string all_effect_names() {
  std::vector<std::string> names;
  for (unsigned k = 0; k < kEffectCount; ++k) names.push_back(effect_name(1u << k));
  return join(names);
}

// Typed access to the parsed document with the error messages of the format.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  // "<file>:<line>" for a node read from the file, "<file>: --set <text>" for
  // one that came from an override, plain "<file>" when there is no source.
  std::string where(const toml::node* n) const {
    if (!n) return file_;
    const toml::source_region& src = n->source();
    if (src.path && *src.path != file_) return file_ + ": " + *src.path;
    if (src.begin.line == 0) return file_;
    return file_ + ":" + std::to_string(src.begin.line);
  }

  [[noreturn]] void fail(const toml::node* n, const std::string& key, const std::string& what) const {
    throw InputError(where(n) + ": " + key + ": " + what);
  }

  // Relative paths in a scene are relative to the scene file's directory.
  std::string resolve(const std::string& path) const {
    const fs::path p(path);
    if (p.is_absolute()) return path;
    return (fs::path(file_).parent_path() / p).string();
  }

  toml::table parse() const {
    std::error_code ec;
    if (!fs::exists(file_, ec)) throw InputError(file_ + ": no such file");
    if (fs::is_directory(file_, ec)) throw InputError(file_ + ": is a directory, expected a scene file");
    // At most 1 GiB, of a regular file only (no FIFO, no /dev/zero).
    const std::string text = read_input_file(file_);

    toml::table root;
    try {
      root = toml::parse(text, file_);
    } catch (const toml::parse_error& e) {
      const std::string line = file_ + ":" + std::to_string(e.source().begin.line);
      const std::string what = one_line(e.description());
      // One [material] and [[material]] entries: TOML's own words say "redefine".
      if (what.find("redefine existing") != std::string::npos && what.find("'material'") != std::string::npos)
        throw InputError(line + ": material: both [material] and [[material]]: expected either one [material] "
                                "table or named [[material]] entries");
      throw InputError(line + ": TOML syntax error: " + what);
    }
    if (root.empty()) throw InputError(file_ + ": the file is empty: expected at least [run] and [material]");
    return root;
  }

  // Rejects keys of s that are not in allowed, naming the ones that are.
  void check_keys(const Section& s, const std::vector<std::string>& allowed) const {
    for (auto&& [k, v] : s.table) {
      if (std::find(allowed.begin(), allowed.end(), k.str()) == allowed.end())
        fail(&v, s.name + "." + std::string(k.str()), "unknown key; allowed: " + join(allowed));
    }
  }

  // The node of key in s; nullptr when it is absent and not required.
  const toml::node* find(const Section& s, const char* key, bool required) const {
    const toml::node* n = s.table.get(key);
    if (!n && required) {
      const bool entry = s.name.find('[') != std::string::npos;  // "particle[3]" vs "[material]"
      fail(&s.table, entry ? s.name : "[" + s.name + "]", std::string("missing key '") + key + "'");
    }
    return n;
  }

  // --- values of nodes ---

  // Integers are accepted where a number is expected (2500 as 2500.0).
  double number(const toml::node& n, const std::string& key, const Range& range = kAnyNumber) const {
    double x = 0;
    if (const auto* i = n.as_integer())
      x = static_cast<double>(i->get());
    else if (const auto* f = n.as_floating_point())
      x = f->get();
    else
      fail(&n, key, range.text[0] ? std::string("expected a number ") + range.text : "expected a number");
    if (!std::isfinite(x)) fail(&n, key, "must be finite");
    if (!range.contains(x)) fail(&n, key, std::string("must be ") + range.text + " (got " + format(x) + ")");
    return x;
  }

  long long integer(const toml::node& n, const std::string& key, long long lo, long long hi = INT_MAX) const {
    const auto* i = n.as_integer();
    const std::string expected = "expected an integer >= " + std::to_string(lo);
    if (!i) fail(&n, key, expected);
    const long long x = i->get();
    if (x < lo) fail(&n, key, expected + " (got " + std::to_string(x) + ")");
    if (x > hi) fail(&n, key, "must be <= " + std::to_string(hi) + " (got " + std::to_string(x) + ")");
    return x;
  }

  template <std::size_t N>
  std::array<double, N> numbers(const toml::node& n, const std::string& key) const {
    const toml::array* a = n.as_array();
    const std::string expected = "expected an array of " + std::to_string(N) + " numbers";
    if (!a || a->size() != N) fail(&n, key, expected);
    std::array<double, N> out{};
    for (std::size_t k = 0; k < N; ++k) {
      const toml::node& e = *a->get(k);
      if (!e.is_number()) fail(&e, key, expected);
      out[k] = number(e, key);
    }
    return out;
  }

  Vec3 vec3(const toml::node& n, const std::string& key) const {
    const auto a = numbers<3>(n, key);
    return {a[0], a[1], a[2]};
  }

  // [[lo x, lo y, lo z], [hi x, hi y, hi z]] with lo < hi in every component.
  Box box(const toml::node& n, const std::string& key) const {
    const toml::array* a = n.as_array();
    if (!a || a->size() != 2) fail(&n, key, "expected [[lo x, lo y, lo z], [hi x, hi y, hi z]]");
    const Box b{vec3(*a->get(0), key + "[0]"), vec3(*a->get(1), key + "[1]")};
    if (!(b.lo.x < b.hi.x && b.lo.y < b.hi.y && b.lo.z < b.hi.z))
      fail(&n, key, "expected lo < hi in every component");
    return b;
  }

  std::string string(const toml::node& n, const std::string& key) const {
    const auto* s = n.as_string();
    if (!s) fail(&n, key, "expected a string");
    return s->get();
  }

  // --- keys of sections; fallback = nullopt means the key is required ---

  double number(const Section& s, const char* key, const Range& range,
                std::optional<double> fallback = std::nullopt) const {
    const toml::node* n = find(s, key, !fallback);
    return n ? number(*n, s.name + "." + key, range) : *fallback;
  }

  long long integer(const Section& s, const char* key, long long lo,
                    std::optional<long long> fallback = std::nullopt) const {
    const toml::node* n = find(s, key, !fallback);
    return n ? integer(*n, s.name + "." + key, lo) : *fallback;
  }

  Vec3 vec3(const Section& s, const char* key, std::optional<Vec3> fallback = std::nullopt) const {
    const toml::node* n = find(s, key, !fallback);
    return n ? vec3(*n, s.name + "." + key) : *fallback;
  }

  Box box(const Section& s, const char* key) const { return box(*find(s, key, true), s.name + "." + key); }

 private:
  static std::string format(double x) {
    std::ostringstream os;
    os << x;
    return os.str();
  }

  std::string file_;
};

inline bool is_one_of(const std::string& s, const std::vector<std::string>& list) {
  return std::find(list.begin(), list.end(), s) != list.end();
}

inline bool boolean(const Reader& r, const Section& s, const char* key, bool fallback) {
  const toml::node* n = r.find(s, key, false);
  if (!n) return fallback;
  const auto* b = n->as_boolean();
  if (!b) r.fail(n, s.name + "." + key, "expected true or false");
  return b->get();
}

inline std::string choice(const Reader& r, const Section& s, const char* key, const std::vector<std::string>& allowed,
                          const std::string& fallback) {
  const toml::node* n = r.find(s, key, false);
  if (!n) return fallback;
  const std::string value = r.string(*n, s.name + "." + key);
  if (!is_one_of(value, allowed)) r.fail(n, s.name + "." + key, "unknown value '" + value + "'; allowed: " + join(allowed));
  return value;
}

// The entries of an array of tables, named "<name>[<index>]".
inline std::vector<Section> entries(const Reader& r, const toml::table& root, const std::string& name) {
  std::vector<Section> out;
  const toml::node* n = root.get(name);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a) r.fail(n, name, "expected an array of tables [[" + name + "]]");
  for (std::size_t i = 0; i < a->size(); ++i) {
    const std::string label = name + "[" + std::to_string(i) + "]";
    const toml::table* t = a->get(i)->as_table();
    if (!t) r.fail(a->get(i), label, "expected a table");
    out.push_back(Section{*t, label});
  }
  return out;
}

}  // namespace tinydem::scene_toml
