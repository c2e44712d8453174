// PDDL text of the parsed constructs.
#include "nmr_deliberation/planning/pddl_writer.h"

#include <cstddef>
#include <string>

namespace nmr_deliberation::planning {

std::string ToPddl(const Formula& f) {
  auto terms = [&]() {
    std::string s;
    for (const Term& t : f.terms) s += " " + t.name;
    return s;
  };
  auto children = [&]() {
    std::string s;
    for (const Formula& c : f.children) s += " " + ToPddl(c);
    return s;
  };
  auto vars = [&]() {
    std::string s;
    for (size_t i = 0; i < f.variables.size(); ++i) {
      if (i > 0) s += " ";
      s += f.variables[i].name;
      if (!f.variables[i].types.empty() &&
          f.variables[i].types[0] != "object") {
        s += " - ";
        if (f.variables[i].types.size() == 1) {
          s += f.variables[i].types[0];
        } else {
          s += "(either";
          for (const std::string& t : f.variables[i].types) s += " " + t;
          s += ")";
        }
      }
    }
    return s;
  };
  switch (f.kind) {
    case FormulaKind::kTrue:
      return "()";
    case FormulaKind::kAtom:
      return "(" + f.predicate + terms() + ")";
    case FormulaKind::kEquals:
      return "(=" + terms() + ")";
    case FormulaKind::kNot:
      return "(not" + children() + ")";
    case FormulaKind::kAnd:
      return "(and" + children() + ")";
    case FormulaKind::kOr:
      return "(or" + children() + ")";
    case FormulaKind::kImply:
      return "(imply" + children() + ")";
    case FormulaKind::kExists:
      return "(exists (" + vars() + ")" + children() + ")";
    case FormulaKind::kForall:
      return "(forall (" + vars() + ")" + children() + ")";
  }
  return "()";
}

}  // namespace nmr_deliberation::planning
