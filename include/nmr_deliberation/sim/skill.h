// Skill triggers and execution statuses of the simulated skill layer.
#ifndef NMR_DELIBERATION_SIM_SKILL_H_
#define NMR_DELIBERATION_SIM_SKILL_H_

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace nmr_deliberation::sim {

enum class SkillStatus { kRunning, kSuccess, kFailure, kInterrupted };

// "running", "success", "failure", "interrupted".
std::string_view SkillStatusName(SkillStatus status);

// One trigger: an id (statuses carry the same one), a skill and its args.
struct SkillCall {
  std::uint64_t id = 0;
  std::string name;
  std::vector<std::string> args;
};

// The skill written as a term: "move_to(home,t1_start)", "dive".
std::string SkillTerm(const SkillCall& call);

// One status change of a triggered skill, at sim time `time` (seconds).
struct SkillStatusEvent {
  SkillCall call;
  SkillStatus status = SkillStatus::kRunning;
  std::string reason;  // empty unless kFailure or kInterrupted
  double time = 0.0;
};

}  // namespace nmr_deliberation::sim

#endif  // NMR_DELIBERATION_SIM_SKILL_H_
