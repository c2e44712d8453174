// Ground Prolog terms as text: the literals of W_obs and of an extension
// ("at(home)", "~usbl_captured", "do_safe(move_to(home,t1_start))") read into
// a tree and written back the way Prolog's writeq/1 writes them.
#ifndef NMR_DELIBERATION_DECISION_TERM_H_
#define NMR_DELIBERATION_DECISION_TERM_H_

#include <string>
#include <string_view>
#include <vector>

#include "nmr_deliberation/common/expected.h"

namespace nmr_deliberation::decision {

struct Term {
  enum class Kind { kAtom, kNumber, kCompound };
  Kind kind = Kind::kAtom;
  // The atom's or functor's name (unquoted), or the number's text.
  std::string name;
  std::vector<Term> args;  // kCompound only

  bool is_atom() const { return kind == Kind::kAtom; }
  std::size_t arity() const { return args.size(); }
};

// A literal: a term, or "~" and a term (classical negation).
struct TermLiteral {
  bool negated = false;
  Term atom;
};

// Reads one ground term: atoms (`home`, `'Quoted atom'`), numbers (`3`,
// `-2.5`, `1.0e3`), compounds `f(t, ...)`. Blanks between tokens are
// allowed. Variables, operators other than a leading `~`, lists and strings
// are kSyntax errors naming the column.
Expected<Term> ParseTerm(std::string_view text);
Expected<TermLiteral> ParseLiteral(std::string_view text);

// The text Prolog's writeq/1 gives: no blanks, atoms quoted when needed.
std::string ToString(const Term& term);
std::string ToString(const TermLiteral& literal);

// An atom as writeq/1 writes it: `home`, `'Home'`, `'t 1'`, `[]`.
std::string FormatAtom(std::string_view name);
// A float Prolog reads back as a float: "87.5", "3.0", "-1.0e-7". Not
// finite values have no Prolog syntax: callers must not pass them.
std::string FormatNumber(double value);
// `name` or `name(a1,...,an)` of atoms.
std::string FormatCompound(std::string_view name,
                           const std::vector<std::string>& args);

// True for an atom that needs no quotes: a lower-case letter followed by
// letters, digits and underscores.
bool IsPlainAtom(std::string_view name);

}  // namespace nmr_deliberation::decision

#endif  // NMR_DELIBERATION_DECISION_TERM_H_
