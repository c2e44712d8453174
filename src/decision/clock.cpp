#include "nmr_deliberation/decision/clock.h"

#include <chrono>

namespace nmr_deliberation::decision {

double SteadyClock::NowMs() {
  const auto now = std::chrono::steady_clock::now().time_since_epoch();
  return std::chrono::duration<double, std::milli>(now).count();
}

}  // namespace nmr_deliberation::decision
