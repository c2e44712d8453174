// Timing statistics of one stage of the cycle over the latest N cycles:
// last, mean and 99th percentile, for the node's /diagnostics.
#ifndef NMR_DELIBERATION_DECISION_STAGE_STATISTICS_H_
#define NMR_DELIBERATION_DECISION_STAGE_STATISTICS_H_

#include <cstddef>
#include <deque>

namespace nmr_deliberation::decision {

class StageStatistics {
 public:
  explicit StageStatistics(std::size_t window);  // window >= 1

  void Add(double value);
  std::size_t count() const { return values_.size(); }
  // All three are 0 before the first value.
  double last() const { return values_.empty() ? 0.0 : values_.back(); }
  double Mean() const;
  // Nearest-rank 99th percentile of the window.
  double P99() const;

 private:
  std::size_t window_;
  std::deque<double> values_;
};

}  // namespace nmr_deliberation::decision

#endif  // NMR_DELIBERATION_DECISION_STAGE_STATISTICS_H_
