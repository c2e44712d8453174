// The simulator's mission: the mission file of the skill-layer contract
// (nmr_deliberation/contract/mission.h), which the decision layer reads too.
#ifndef NMR_DELIBERATION_SIM_MISSION_H_
#define NMR_DELIBERATION_SIM_MISSION_H_

#include "nmr_deliberation/contract/mission.h"

namespace nmr_deliberation::sim {

using contract::LoadMission;
using contract::Mission;
using contract::ParseMission;
using contract::Transect;
using contract::Waypoint;

}  // namespace nmr_deliberation::sim

#endif  // NMR_DELIBERATION_SIM_MISSION_H_
