// Writing the parsed PDDL constructs (pddl.h) back as PDDL text.
#ifndef NMR_DELIBERATION_PLANNING_PDDL_WRITER_H_
#define NMR_DELIBERATION_PLANNING_PDDL_WRITER_H_

#include <string>

#include "nmr_deliberation/planning/pddl.h"

namespace nmr_deliberation::planning {

// PDDL text of a formula, e.g. "(on a b)" or "(not (= ?x ?y))".
std::string ToPddl(const Formula& formula);

}  // namespace nmr_deliberation::planning

#endif  // NMR_DELIBERATION_PLANNING_PDDL_WRITER_H_
