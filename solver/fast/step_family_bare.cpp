// The fast path's step for the effect sets without rotation or cohesion (step_batched.hpp).
#include "solver/fast/step_batched.hpp"

namespace tinydem {
template void FastPath::step_family<0>(World& w);
}  // namespace tinydem
