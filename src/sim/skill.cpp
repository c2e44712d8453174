#include "nmr_deliberation/sim/skill.h"

#include <cstdlib>

namespace nmr_deliberation::sim {

std::string_view SkillStatusName(SkillStatus status) {
  switch (status) {
    case SkillStatus::kRunning:
      return "running";
    case SkillStatus::kSuccess:
      return "success";
    case SkillStatus::kFailure:
      return "failure";
    case SkillStatus::kInterrupted:
      return "interrupted";
  }
  std::abort();
}

std::string SkillTerm(const SkillCall& call) {
  if (call.args.empty()) {
    return call.name;
  }
  std::string term = call.name + "(";
  for (std::size_t i = 0; i < call.args.size(); ++i) {
    term += (i == 0 ? "" : ",") + call.args[i];
  }
  return term + ")";
}

}  // namespace nmr_deliberation::sim
