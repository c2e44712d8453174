// The decision layer's mission: the mission file of the skill-layer
// contract (nmr_deliberation/contract/mission.h), which the simulator reads
// too, and the way back from a trace's mission facts to the mission.
#ifndef NMR_DELIBERATION_DECISION_MISSION_H_
#define NMR_DELIBERATION_DECISION_MISSION_H_

#include <string>
#include <vector>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/contract/mission.h"

namespace nmr_deliberation::decision {

using contract::LoadMission;
using contract::Mission;
using contract::ParseMission;
using contract::Transect;
using contract::Waypoint;

// The mission whose Facts() are `facts` (a trace records them in W_obs):
// waypoint(W), transect(A,B) and waypoint_at(W,X,Y,Z) literals; others are
// ignored. The name is empty. kSemantic naming the literal when the facts
// are not those of any mission: a transect or position of an undeclared
// waypoint, a waypoint without a position, not in Facts()'s order.
Expected<Mission> MissionFromFacts(const std::vector<std::string>& facts);

}  // namespace nmr_deliberation::decision

#endif  // NMR_DELIBERATION_DECISION_MISSION_H_
