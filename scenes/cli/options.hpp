// Options several commands share, declared on a CLI11 subcommand. Each value
// is read by a function of ours rather than by CLI11's conversions (which read
// "010" as 8 and doubles through long double); bad values throw InputError
// "<flag>: expected ..., got '<text>'", which main prints after the command.
#pragma once
#include <CLI/CLI.hpp>
#include <array>
#include <string>
#include <vector>

namespace tinydem {

// The text as a base-10 integer in [lo, hi].
long parse_integer(const std::string& flag, const std::string& text, long lo, long hi);

// FLAG N, an integer in [lo, hi] (which what should say).
template <class Int>
CLI::Option* add_integer(CLI::App& cmd, const std::string& flag, Int& value, long lo, long hi,
                         const std::string& what) {
  return cmd
      .add_option_function<std::string>(
          flag, [flag, &value, lo, hi](const std::string& text) { value = Int(parse_integer(flag, text, lo, hi)); },
          what)
      ->option_text("N");
}

// FLAG M, a length in m: a finite number >= 0.
CLI::Option* add_length(CLI::App& cmd, const std::string& flag, double& value, const std::string& what);

// --size WxH (parse_size of scenes/output/); size stays {0, 0} unless given.
CLI::Option* add_size(CLI::App& cmd, std::array<int, 2>& size, const std::string& what);

// --set section.key=value, repeatable, one value each; the scene (or render.toml)
// reader checks the text, naming the file it overrides.
CLI::Option* add_set(CLI::App& cmd, std::vector<std::string>& overrides, const std::string& what);

}  // namespace tinydem
