// The fast path's step for the effect sets with cohesion, without rotation (step_batched.hpp).
#include "solver/fast/step_batched.hpp"

namespace tinydem {
template void FastPath::step_family<kCohesion>(World& w);
}  // namespace tinydem
