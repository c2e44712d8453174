#include "budget.h"

#include <string>

namespace nmr_deliberation::planning::grounding {

Budget::Budget(const GroundingLimits& limits, const std::string& file,
               const FactTable& facts, const std::vector<GroundAction>& actions)
    : limits_(limits), file_(file), facts_(facts), actions_(actions) {
  if (limits.time_limit_seconds > 0) {
    deadline_ = Clock::now() +
                std::chrono::duration_cast<Clock::duration>(
                    std::chrono::duration<double>(limits.time_limit_seconds));
  }
}

size_t Budget::Bytes(const GroundAction& a) {
  size_t bytes = sizeof(GroundAction) + 2 * kVectorBytes +
                 (a.pre.capacity() + a.args.capacity()) * sizeof(int);
  for (const GroundEffect& e : a.effects) {
    bytes += sizeof(GroundEffect) + 3 * kVectorBytes +
             (e.condition.capacity() + e.add.capacity() + e.del.capacity()) *
                 sizeof(int);
  }
  return bytes;
}

bool Budget::OutOfMemory() {
  error_ = Unexpected(ErrorCode::kResource,
                      file_ + ": grounding needs more than " +
                          std::to_string(limits_.max_bytes >> 20) +
                          " MiB of memory (" + std::to_string(actions_.size()) +
                          " ground actions, " + std::to_string(facts_.size()) +
                          " facts so far)");
  return true;
}

bool Budget::OutOfTime() {
  error_ = Unexpected(ErrorCode::kTimeout,
                      file_ + ": time limit reached while grounding (" +
                          std::to_string(actions_.size()) +
                          " ground actions so far)");
  return true;
}

Unexpected Budget::Error(const std::string& message) const {
  if (error_) return *error_;
  return Unexpected(ErrorCode::kResource, message);
}

}  // namespace nmr_deliberation::planning::grounding
