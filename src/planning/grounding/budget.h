// The bounds of one grounding (GroundingLimits): a wall-clock deadline and
// an estimate of the bytes the ground actions and facts hold.
#ifndef NMR_DELIBERATION_SRC_PLANNING_GROUNDING_BUDGET_H_
#define NMR_DELIBERATION_SRC_PLANNING_GROUNDING_BUDGET_H_

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "facts.h"
#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/planning/grounding.h"

namespace nmr_deliberation::planning::grounding {

class Budget {
 public:
  // The deadline counts from now. `facts` and `actions` are what the
  // grounding holds; they must outlive the budget.
  Budget(const GroundingLimits& limits, const std::string& file,
         const FactTable& facts, const std::vector<GroundAction>& actions);

  // Accounts for an action about to be kept.
  void Hold(const GroundAction& action) { action_bytes_ += Bytes(action); }

  // What a conjunction of a normal form holds.
  static size_t Bytes(const std::vector<int>& conjunction) {
    return kVectorBytes + conjunction.capacity() * sizeof(int);
  }

  // True, with the error kept, once the time limit passed or the bytes held
  // plus `transient` (a normal form being built) exceed the memory limit.
  // The clock is read every 4096 calls.
  bool Spent(size_t transient) {
    if (error_) return true;
    if (limits_.max_bytes > 0 && held() + transient > limits_.max_bytes) {
      return OutOfMemory();
    }
    if (limits_.time_limit_seconds <= 0 || ++clock_calls_ % 4096 != 0) {
      return false;
    }
    if (Clock::now() < deadline_) return false;
    return OutOfTime();
  }

  // The error of a computation that gave up: the limit it ran into, else
  // kResource with `message`.
  Unexpected Error(const std::string& message) const;

 private:
  using Clock = std::chrono::steady_clock;

  // What a fact costs in the tables that hold it (its key, its entries in
  // the hash maps and indexes, its name's slot), and a vector's share of
  // its heap block beyond its elements.
  static constexpr size_t kFactBytes = sizeof(Key) * 3 + 64;
  static constexpr size_t kVectorBytes = sizeof(std::vector<int>) + 16;

  static size_t Bytes(const GroundAction& a);
  size_t held() const { return facts_.size() * kFactBytes + action_bytes_; }
  bool OutOfMemory();
  bool OutOfTime();

  const GroundingLimits limits_;
  const std::string& file_;
  const FactTable& facts_;
  const std::vector<GroundAction>& actions_;
  Clock::time_point deadline_;
  long long clock_calls_ = 0;
  size_t action_bytes_ = 0;
  std::optional<Unexpected> error_;
};

}  // namespace nmr_deliberation::planning::grounding

#endif  // NMR_DELIBERATION_SRC_PLANNING_GROUNDING_BUDGET_H_
