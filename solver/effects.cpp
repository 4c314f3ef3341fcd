#include "solver/effects.hpp"

namespace tinydem {

namespace {
const char* const kNames[kEffectCount] = {"rotation", "sliding", "rolling", "twisting", "drag", "mesh", "cohesion"};
}

unsigned effect_from_name(const std::string& name) {
  for (unsigned k = 0; k < kEffectCount; ++k)
    if (name == kNames[k]) return 1u << k;
  return 0;
}

const char* effect_name(unsigned bit) {
  for (unsigned k = 0; k < kEffectCount; ++k)
    if (bit == (1u << k)) return kNames[k];
  return "?";
}

std::string effects_to_string(unsigned e) {
  std::string s;
  for (unsigned k = 0; k < kEffectCount; ++k) {
    if (!(e & (1u << k))) continue;
    if (!s.empty()) s += ",";
    s += kNames[k];
  }
  return s.empty() ? "none" : s;
}

}  // namespace tinydem
