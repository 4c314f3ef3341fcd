// The fast path's step for the effect sets with rotation and cohesion (step_batched.hpp).
#include "solver/fast/step_batched.hpp"

namespace tinydem {
template void FastPath::step_family<kRotation | kCohesion>(World& w);
}  // namespace tinydem
