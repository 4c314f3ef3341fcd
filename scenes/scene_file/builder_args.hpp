// BuilderArgs over the TOML table of one [[mesh]] entry. Messages are the
// scene reader's: "<file>:<line>: mesh[2].neck_radius: <what was expected>".
#pragma once
#include <toml++/toml.h>

#include <string>
#include <vector>

#include "scenes/builders/builders.hpp"

namespace tinydem {

class TomlBuilderArgs final : public BuilderArgs {
 public:
  // section names the entry in messages ("mesh[2]"); reader_keys are the keys
  // the scene reader itself takes from the table ("builder", "group").
  TomlBuilderArgs(const toml::table& table, std::string file, std::string section,
                  std::vector<std::string> reader_keys);

  double number(const std::string& key, std::optional<double> fallback, const ParamRange& range) const override;
  int integer(const std::string& key, std::optional<int> fallback, int lo, int hi) const override;
  bool boolean(const std::string& key, std::optional<bool> fallback) const override;
  Vec3 vec3(const std::string& key, std::optional<Vec3> fallback) const override;
  std::array<double, 2> pair(const std::string& key, std::optional<std::array<double, 2>> fallback) const override;
  std::vector<std::array<double, 2>> pairs(const std::string& key) const override;
  bool has(const std::string& key) const override;
  [[noreturn]] void fail(const std::string& key, const std::string& what) const override;

  // After the builder ran: fails on the first key of the table that neither
  // the reader nor the builder asked for, listing the ones they did.
  void check_all_used(const std::string& builder) const;

 private:
  const toml::node* get(const std::string& key, bool required) const;  // remembers the key as asked for
  [[noreturn]] void fail_at(const toml::node* n, const std::string& key, const std::string& what) const;
  double number_of(const toml::node& n, const std::string& key, const ParamRange& range) const;
  std::array<double, 2> pair_of(const toml::node& n, const std::string& key) const;

  const toml::table& table_;
  std::string file_, section_;
  std::vector<std::string> reader_keys_;
  mutable std::vector<std::string> asked_;
};

}  // namespace tinydem
