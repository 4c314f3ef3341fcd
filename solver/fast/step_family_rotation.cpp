// The fast path's step for the effect sets with rotation, without cohesion (step_batched.hpp).
#include "solver/fast/step_batched.hpp"

namespace tinydem {
template void FastPath::step_family<kRotation>(World& w);
}  // namespace tinydem
