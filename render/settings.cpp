#include "render/settings.hpp"

namespace tinydem::render {

const char* color_by_name(ColorBy c) {
  switch (c) {
    case ColorBy::Id: return "id";
    case ColorBy::Radius: return "radius";
    case ColorBy::Speed: return "speed";
    case ColorBy::Uniform: return "none";
    case ColorBy::Force: return "force";
    case ColorBy::Species: return "species";
    case ColorBy::Value: return "value";
    case ColorBy::Material: return "material";
  }
  return "?";
}

const char* pattern_name(Pattern p) {
  switch (p) {
    case Pattern::Checker: return "checker";
    case Pattern::BeachBall: return "beachball";
    case Pattern::Plain: return "plain";
  }
  return "?";
}

}  // namespace tinydem::render
