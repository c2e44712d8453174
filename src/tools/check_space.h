// The space of cases nmr_check decides properties over, from the
// skill-layer contract and a mission: every observation the skill layer can
// send, every literal the cycle can add (doc/rule_designers.md, "nmr_check").
#ifndef NMR_DELIBERATION_SRC_TOOLS_CHECK_SPACE_H_
#define NMR_DELIBERATION_SRC_TOOLS_CHECK_SPACE_H_

#include <string>
#include <vector>

#include "nmr_deliberation/common/expected.h"
#include "nmr_deliberation/contract/contract.h"
#include "nmr_deliberation/decision/mission.h"

namespace nmr_deliberation::tools {

// The slots of the space, written as the ground terms rules/nmr/check.pl
// reads: one(Id, [Literal, ...]) (at most one holds), any(Id, Literal)
// (it holds or not), number(Id, Functor, [FixedArg], Size, Min, Max) (a
// datum of Size numbers in [Min, Max]). Arguments of kind waypoint (and
// skill parameters) range over the mission's waypoints. A form of the
// contract whose instances cannot be enumerated (an argument of kind any)
// is a kInvalidArgument error naming the contract's file and line.
Expected<std::vector<std::string>> CheckSpace(
    const contract::Contract& contract, const decision::Mission& mission);

}  // namespace nmr_deliberation::tools

#endif  // NMR_DELIBERATION_SRC_TOOLS_CHECK_SPACE_H_
