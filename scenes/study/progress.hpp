// How a long study run reports how far it is: a callback with the fraction
// of the run done, in [0, 1]. An empty one is fine.
#pragma once
#include <functional>

namespace tinydem::study {

using Progress = std::function<void(double)>;

}  // namespace tinydem::study
