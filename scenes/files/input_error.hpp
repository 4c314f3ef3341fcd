// Bad input of any kind (scene file, mesh, CSV, command line). The message is
// one line that names the file and the line or key and says what was expected;
// the command line prints it and exits with code 2.
#pragma once
#include <stdexcept>
#include <string>

namespace tinydem {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace tinydem
