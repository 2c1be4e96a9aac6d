#include "pipelines/pipeline.h"

#include <chrono>

namespace bench {

double monotonicSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace bench
