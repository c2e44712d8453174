// The timed stages of the decision cycle, what the Deliberator tells about
// them while it runs (StageObserver), and their timing statistics over the
// latest N cycles (last, mean and 99th percentile, for the node's
// /diagnostics).
#ifndef NMR_DELIBERATION_DECISION_STAGE_STATISTICS_H_
#define NMR_DELIBERATION_DECISION_STAGE_STATISTICS_H_

#include <cstddef>
#include <deque>
#include <string_view>

#include "nmr_deliberation/decision/decision.h"

namespace nmr_deliberation::decision {

// The stages a Decision times (its extension_ms ... total_ms). kTotal spans
// the whole cycle and the others lie inside it; kExtension is the first
// extension only.
enum class Stage { kExtension, kPlanning, kVerification, kFallback, kTotal };
inline constexpr Stage kStages[] = {Stage::kExtension, Stage::kPlanning,
                                    Stage::kVerification, Stage::kFallback,
                                    Stage::kTotal};

// "extension", "planning", "verification", "fallback", "total".
std::string_view StageName(Stage stage);

// The wall time `decision` records for `stage`, ms (0 for a stage the cycle
// did not run).
double StageMs(const Decision& decision, Stage stage);

// Told where each stage begins and ends, on the thread that runs the cycle,
// right after the Deliberator reads its clock for the stage: a caller
// measures what the clock does not (the CPU time of a stage, say) without
// knowing in which order the cycle reads its clock. StageEnded's `wall_ms`
// is the span the Decision records. A stage may end without the Decision
// keeping it (a what-if's), and runs at most once per cycle.
class StageObserver {
 public:
  virtual ~StageObserver() = default;
  virtual void StageBegan(Stage stage) = 0;
  virtual void StageEnded(Stage stage, double wall_ms) = 0;
};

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
