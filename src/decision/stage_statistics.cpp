#include "nmr_deliberation/decision/stage_statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <vector>

namespace nmr_deliberation::decision {

std::string_view StageName(Stage stage) {
  switch (stage) {
    case Stage::kExtension:
      return "extension";
    case Stage::kPlanning:
      return "planning";
    case Stage::kVerification:
      return "verification";
    case Stage::kFallback:
      return "fallback";
    case Stage::kTotal:
      return "total";
  }
  return "total";
}

double StageMs(const Decision& decision, Stage stage) {
  switch (stage) {
    case Stage::kExtension:
      return decision.extension_ms;
    case Stage::kPlanning:
      return decision.planning_ms;
    case Stage::kVerification:
      return decision.verification_ms;
    case Stage::kFallback:
      return decision.fallback_ms;
    case Stage::kTotal:
      return decision.total_ms;
  }
  return decision.total_ms;
}

StageStatistics::StageStatistics(std::size_t window) : window_(window) {
  if (window_ == 0) {
    std::fprintf(stderr, "StageStatistics: the window must hold a value\n");
    std::abort();
  }
}

void StageStatistics::Add(double value) {
  values_.push_back(value);
  while (values_.size() > window_) values_.pop_front();
}

double StageStatistics::Mean() const {
  if (values_.empty()) return 0.0;
  return std::accumulate(values_.begin(), values_.end(), 0.0) /
         static_cast<double>(values_.size());
}

double StageStatistics::P99() const {
  if (values_.empty()) return 0.0;
  std::vector<double> sorted(values_.begin(), values_.end());
  std::sort(sorted.begin(), sorted.end());
  const auto rank = static_cast<std::size_t>(
      std::ceil(0.99 * static_cast<double>(sorted.size())));
  return sorted[std::max<std::size_t>(rank, 1) - 1];
}

}  // namespace nmr_deliberation::decision
