// The solver's one threshold for parallel loops.
#pragma once
#include <cstdint>

namespace tinydem {

// Loops over fewer items than this run on one thread: waking a team costs
// more than it saves. Results do not depend on it.
constexpr std::int64_t kParallelMin = 2048;

}  // namespace tinydem
