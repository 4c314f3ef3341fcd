// Bit-for-bit comparison of two arrays of the solver's state, for the
// determinism, resume and thread-count tests.
#pragma once
#include <cstring>
#include <vector>

namespace tinydem::test {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

}  // namespace tinydem::test
