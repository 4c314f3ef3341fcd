// Helpers for tests of bad input: the message an InputError carries, and a
// check that it is one line naming what it should.
#pragma once
#include <catch2/catch.hpp>

#include <string>
#include <vector>

#include "scenes/files/input_error.hpp"

namespace tinydem_test {

// The message of the InputError that f throws (a test failure if it throws none).
template <class F>
std::string input_error(F&& f) {
  try {
    f();
  } catch (const tinydem::InputError& e) {
    return e.what();
  }
  FAIL("expected an InputError");
  return {};
}

inline void check_message(const std::string& message, const std::vector<std::string>& parts) {
  CAPTURE(message);
  CHECK(message.find('\n') == std::string::npos);
  for (const std::string& p : parts) CHECK_THAT(message, Catch::Contains(p));
}

}  // namespace tinydem_test
