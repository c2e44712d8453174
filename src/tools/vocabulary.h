// What the skill-layer contract and the planning domain provide, written as
// the ground terms the designers' tools of the engine read (rules/nmr/
// lint.pl): produced(resource,2), state(gps,captured), skill(move_to,2),
// domain_predicate(at,1), ...
#ifndef NMR_DELIBERATION_SRC_TOOLS_VOCABULARY_H_
#define NMR_DELIBERATION_SRC_TOOLS_VOCABULARY_H_

#include <string>
#include <vector>

#include "nmr_deliberation/contract/contract.h"
#include "nmr_deliberation/planning/pddl.h"

namespace nmr_deliberation::tools {

// The terms for a contract: `contract`, then produced/2, output/2,
// resource/2, state/2, datum/2, skill/2, status/1, cause/1.
std::vector<std::string> ContractVocabulary(const contract::Contract& contract);

// The terms for a domain: `domain`, then domain_predicate(Name, Arity).
std::vector<std::string> DomainVocabulary(const planning::Domain& domain);

}  // namespace nmr_deliberation::tools

#endif  // NMR_DELIBERATION_SRC_TOOLS_VOCABULARY_H_
