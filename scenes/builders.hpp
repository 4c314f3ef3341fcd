// Parametric geometry builders: hourglass, funnel, silo, box, plate, disc,
// track, bend and any surface of revolution, as mesh elements (solver/mesh.hpp).
// A builder reads its parameters through BuilderArgs, so that it knows
// nothing of TOML; docs/scene-format.md lists every builder's keys.
#pragma once
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "solver/mesh.hpp"

namespace tinydem {

// The numbers a parameter accepts, and how a message says so ("> 0").
struct ParamRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;

  bool contains(double x) const { return (lo_open ? x > lo : x >= lo) && (hi_open ? x < hi : x <= hi); }
  std::string text() const;  // "" for any finite number

  static ParamRange any() { return {}; }
  static ParamRange positive() { return {0, std::numeric_limits<double>::infinity(), true, false}; }
  static ParamRange non_negative() { return {0, std::numeric_limits<double>::infinity(), false, false}; }
  static ParamRange closed(double lo, double hi) { return {lo, hi, false, false}; }
  static ParamRange open(double lo, double hi) { return {lo, hi, true, true}; }
};

// The parameters of one builder call. Every getter reports a missing
// required key, a wrong type or a value out of range with fail(); a fallback
// of nullopt makes the key required. Implementations remember which keys a
// builder asked for, so that the caller can reject the keys it never asked
// for (a typo is then an error naming it).
class BuilderArgs {
 public:
  virtual ~BuilderArgs() = default;

  virtual double number(const std::string& key, std::optional<double> fallback,
                        const ParamRange& range = ParamRange::any()) const = 0;
  virtual int integer(const std::string& key, std::optional<int> fallback, int lo, int hi) const = 0;
  virtual bool boolean(const std::string& key, std::optional<bool> fallback) const = 0;
  virtual Vec3 vec3(const std::string& key, std::optional<Vec3> fallback) const = 0;
  // [a, b]
  virtual std::array<double, 2> pair(const std::string& key, std::optional<std::array<double, 2>> fallback) const = 0;
  // [[a, b], ...], at least one pair; required.
  virtual std::vector<std::array<double, 2>> pairs(const std::string& key) const = 0;
  // Whether the key is given; does not count as asking for it.
  virtual bool has(const std::string& key) const = 0;
  // An InputError naming the key (and where it is) and what was expected.
  [[noreturn]] virtual void fail(const std::string& key, const std::string& what) const = 0;
};

// One rigid group of a builder's output. name "" is the entry's own group;
// any other name is a sub-group ("gate", "plug") that a scene can remove or
// move on its own, named "<group>.<name>" in the scene.
struct BuiltPart {
  std::string name;
  std::vector<Element> elements;  // group indices are left 0; the scene assigns them
  Vec3 centre;                    // the point the part turns about when it moves
};

// Runs the named builder; an unknown name fails on key "builder" listing
// the known ones. Throws whatever args.fail throws on a bad parameter.
std::vector<BuiltPart> build(const std::string& builder, const BuilderArgs& args);

std::vector<std::string> builder_names();

}  // namespace tinydem
