// Options several commands share (scenes/cli/options.hpp).
#include "scenes/cli/options.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "scenes/files/input_error.hpp"
#include "scenes/output/pictures.hpp"

namespace tinydem {

long parse_integer(const std::string& flag, const std::string& text, long lo, long hi) {
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || v < lo || v > hi)
    throw InputError(flag + ": expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                     "], got '" + text + "'");
  return v;
}

CLI::Option* add_length(CLI::App& cmd, const std::string& flag, double& value, const std::string& what) {
  auto parse = [flag, &value](const std::string& text) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno != 0 || !std::isfinite(v) || v < 0)
      throw InputError(flag + ": expected a length in m, a finite number >= 0, got '" + text + "'");
    value = v;
  };
  return cmd.add_option_function<std::string>(flag, parse, what)->option_text("M");
}

CLI::Option* add_size(CLI::App& cmd, std::array<int, 2>& size, const std::string& what) {
  auto parse = [&size](const std::string& text) { size = parse_size("--size", text); };
  return cmd.add_option_function<std::string>("--size", parse, what)->option_text("WxH");
}

CLI::Option* add_set(CLI::App& cmd, std::vector<std::string>& overrides, const std::string& what) {
  return cmd.add_option("--set", overrides, what)
      ->option_text("section.key=value")
      ->take_all()               // every --set, in order
      ->allow_extra_args(false);  // one value after each --set: the next word is not another
}

}  // namespace tinydem
