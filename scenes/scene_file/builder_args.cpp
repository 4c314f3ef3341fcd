#include "scenes/scene_file/builder_args.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "scenes/files/input_error.hpp"

namespace tinydem {

namespace {

std::string show(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

}  // namespace

TomlBuilderArgs::TomlBuilderArgs(const toml::table& table, std::string file, std::string section,
                                 std::vector<std::string> reader_keys)
    : table_(table), file_(std::move(file)), section_(std::move(section)), reader_keys_(std::move(reader_keys)) {}

void TomlBuilderArgs::fail_at(const toml::node* n, const std::string& key, const std::string& what) const {
  std::string where = file_;
  if (n && n->source().begin.line > 0) where += ":" + std::to_string(n->source().begin.line);
  throw InputError(where + ": " + section_ + (key.empty() ? "" : "." + key) + ": " + what);
}

void TomlBuilderArgs::fail(const std::string& key, const std::string& what) const {
  const toml::node* n = table_.get(key);
  fail_at(n ? n : &table_, key, what);
}

const toml::node* TomlBuilderArgs::get(const std::string& key, bool required) const {
  if (std::find(asked_.begin(), asked_.end(), key) == asked_.end()) asked_.push_back(key);
  const toml::node* n = table_.get(key);
  if (!n && required) fail_at(&table_, "", "missing key '" + key + "'");
  return n;
}

bool TomlBuilderArgs::has(const std::string& key) const { return table_.contains(key); }

double TomlBuilderArgs::number_of(const toml::node& n, const std::string& key, const ParamRange& range) const {
  const std::string expected = range.text().empty() ? "expected a number" : "expected a number " + range.text();
  double x = 0;
  if (const auto* i = n.as_integer())
    x = static_cast<double>(i->get());
  else if (const auto* f = n.as_floating_point())
    x = f->get();
  else
    fail_at(&n, key, expected);
  if (!std::isfinite(x)) fail_at(&n, key, "must be finite");
  if (!range.contains(x)) fail_at(&n, key, "must be " + range.text() + " (got " + show(x) + ")");
  return x;
}

double TomlBuilderArgs::number(const std::string& key, std::optional<double> fallback, const ParamRange& range) const {
  const toml::node* n = get(key, !fallback);
  return n ? number_of(*n, key, range) : *fallback;
}

int TomlBuilderArgs::integer(const std::string& key, std::optional<int> fallback, int lo, int hi) const {
  const toml::node* n = get(key, !fallback);
  if (!n) return *fallback;
  const auto* i = n->as_integer();
  const std::string expected = "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (!i) fail_at(n, key, expected);
  if (i->get() < lo || i->get() > hi) fail_at(n, key, expected + " (got " + std::to_string(i->get()) + ")");
  return static_cast<int>(i->get());
}

bool TomlBuilderArgs::boolean(const std::string& key, std::optional<bool> fallback) const {
  const toml::node* n = get(key, !fallback);
  if (!n) return *fallback;
  const auto* b = n->as_boolean();
  if (!b) fail_at(n, key, "expected true or false");
  return b->get();
}

Vec3 TomlBuilderArgs::vec3(const std::string& key, std::optional<Vec3> fallback) const {
  const toml::node* n = get(key, !fallback);
  if (!n) return *fallback;
  const toml::array* a = n->as_array();
  if (!a || a->size() != 3) fail_at(n, key, "expected an array of 3 numbers");
  Vec3 v;
  for (int k = 0; k < 3; ++k) {
    const toml::node& e = *a->get(static_cast<std::size_t>(k));
    if (!e.is_number()) fail_at(&e, key, "expected an array of 3 numbers");
    v[k] = number_of(e, key, ParamRange::any());
  }
  return v;
}

std::array<double, 2> TomlBuilderArgs::pair_of(const toml::node& n, const std::string& key) const {
  const toml::array* a = n.as_array();
  if (!a || a->size() != 2) fail_at(&n, key, "expected an array of 2 numbers");
  std::array<double, 2> out{};
  for (std::size_t k = 0; k < 2; ++k) {
    const toml::node& e = *a->get(k);
    if (!e.is_number()) fail_at(&e, key, "expected an array of 2 numbers");
    out[k] = number_of(e, key, ParamRange::any());
  }
  return out;
}

std::array<double, 2> TomlBuilderArgs::pair(const std::string& key,
                                            std::optional<std::array<double, 2>> fallback) const {
  const toml::node* n = get(key, !fallback);
  return n ? pair_of(*n, key) : *fallback;
}

std::vector<std::array<double, 2>> TomlBuilderArgs::pairs(const std::string& key) const {
  const toml::node* n = get(key, true);
  const toml::array* a = n->as_array();
  if (!a || a->empty()) fail_at(n, key, "expected an array of [a, b] pairs");
  std::vector<std::array<double, 2>> out;
  for (std::size_t k = 0; k < a->size(); ++k) out.push_back(pair_of(*a->get(k), key + "[" + std::to_string(k) + "]"));
  return out;
}

void TomlBuilderArgs::check_all_used(const std::string& builder) const {
  for (auto&& [k, v] : table_) {
    const std::string key(k.str());
    if (std::find(reader_keys_.begin(), reader_keys_.end(), key) != reader_keys_.end()) continue;
    if (std::find(asked_.begin(), asked_.end(), key) != asked_.end()) continue;
    std::string known;
    for (const std::string& a : reader_keys_) known += (known.empty() ? "" : ", ") + a;
    for (const std::string& a : asked_) known += (known.empty() ? "" : ", ") + a;
    fail_at(&v, key, "unknown key for builder '" + builder + "' (or one it does not use with the other keys given); it reads: " + known);
  }
}

}  // namespace tinydem
