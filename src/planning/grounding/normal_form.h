// Formulas and effects of one binding in disjunctive normal form over
// fluent facts: static atoms and equalities are evaluated away, atoms never
// added and not initially true are FALSE, quantifiers are expanded over
// their objects, a negated fluent is the fact of its negation.
#ifndef NMR_DELIBERATION_SRC_PLANNING_GROUNDING_NORMAL_FORM_H_
#define NMR_DELIBERATION_SRC_PLANNING_GROUNDING_NORMAL_FORM_H_

#include <algorithm>
#include <cstddef>
#include <map>
#include <vector>

#include "budget.h"
#include "facts.h"
#include "keys.h"
#include "nmr_deliberation/planning/grounding.h"
#include "normalise.h"

namespace nmr_deliberation::planning::grounding {

using Conj = std::vector<int>;  // facts, sorted
using Dnf = std::vector<Conj>;  // {} is FALSE, {{}} is TRUE

// A normal form holds at most this many conjunctions.
constexpr size_t kMaxNormalForm = 200000;

// The objects of the variable slots of the binding being grounded.
struct Binding {
  std::vector<int> slots;
  Key key;  // scratch: the last key made

  int Object(int term) const { return term >= 0 ? term : slots[-term - 1]; }
  // The atom of `predicate` over `terms` under the current slots.
  const Key& AtomKey(int predicate, const std::vector<int>& terms) {
    key = Key{};
    PutKeyField(&key, 0, predicate + 1);
    for (size_t i = 0; i < terms.size(); ++i) {
      PutKeyField(&key, i + 1, Object(terms[i]) + 1);
    }
    return key;
  }
  const Key& KeyOf(const CFormula& f) { return AtomKey(f.predicate, f.terms); }
};

// The adds and deletes of the effects that share one condition.
struct EffectSets {
  std::vector<int> add, del;
};

// An effect's lists sorted, without duplicates; a fact both added and
// deleted is added (PDDL applies the deletes first).
inline void SortUnique(std::vector<int>* v) {
  std::sort(v->begin(), v->end());
  v->erase(std::unique(v->begin(), v->end()), v->end());
}
inline void Normalize(GroundEffect* e) {
  SortUnique(&e->condition);
  SortUnique(&e->add);
  SortUnique(&e->del);
  // e->del minus e->add, in place.
  auto out = e->del.begin();
  auto add = e->add.begin();
  for (int f : e->del) {
    while (add != e->add.end() && *add < f) ++add;
    if (add == e->add.end() || *add != f) *out++ = f;
  }
  e->del.erase(out, e->del.end());
}

class NormalForms {
 public:
  NormalForms(const Names& names, const KeyMap& init_atoms, Binding* binding,
              FactTable* facts, Budget* budget)
      : names_(names),
        init_atoms_(init_atoms),
        binding_(*binding),
        facts_(*facts),
        budget_(*budget) {}

  // An atom (kAtom) under the binding holds initially.
  bool InitiallyTrue(const CFormula& f) {
    return init_atoms_.Contains(binding_.KeyOf(f));
  }

  // A literal's truth where it is known before search: 1 TRUE, 0 FALSE,
  // -1 unknown (a fluent).
  int KnownValue(const CFormula& f) {
    if (f.kind == FormulaKind::kEquals) {
      return binding_.Object(f.terms[0]) == binding_.Object(f.terms[1]) ? 1 : 0;
    }
    if (names_.is_static[f.predicate]) return InitiallyTrue(f) ? 1 : 0;
    if (!names_.added[f.predicate]) {
      // Only ever deleted: can hold only if it holds initially.
      return InitiallyTrue(f) ? -1 : 0;
    }
    return -1;
  }

  // The literal (negated if `neg`) under the binding: 1 TRUE, 0 FALSE, 2 a
  // fact (*fact), as ToDnf decides it.
  int Literal(const CFormula& f, bool neg, int* fact) {
    switch (f.kind) {
      case FormulaKind::kTrue:
        return neg ? 0 : 1;
      case FormulaKind::kEquals:
        return (KnownValue(f) == 1) != neg ? 1 : 0;
      case FormulaKind::kAtom: {
        if (names_.is_static[f.predicate]) {
          return InitiallyTrue(f) != neg ? 1 : 0;
        }
        if (!names_.added[f.predicate] && !InitiallyTrue(f)) {
          return neg ? 1 : 0;
        }
        const Key& key = binding_.KeyOf(f);
        *fact = neg ? facts_.Negative(key) : facts_.Positive(key);
        return 2;
      }
      default:
        return 0;  // not a literal: never asked
    }
  }

  // The formula (negated if `neg`) under the binding. False if it grew
  // beyond kMaxNormalForm or the budget.
  bool ToDnf(const CFormula& f, bool neg, Dnf* out);

  // The effect's adds and deletes under the binding by the condition they
  // need (`condition` and those of the `when`s around them). False as
  // ToDnf.
  bool CollectEffects(const CEffect& e, const Dnf& condition,
                      std::map<Conj, EffectSets>* out);

 private:
  bool AtomDnf(const CFormula& f, bool neg, Dnf* out);
  bool ConjunctionDnf(const std::vector<CFormula>& children, bool neg,
                      Dnf* out);
  bool DisjunctionDnf(const std::vector<CFormula>& children, bool neg,
                      Dnf* out);
  bool ImplyDnf(const CFormula& f, bool neg, Dnf* out);
  bool Quantified(const CFormula& f, size_t var, bool conjunctive, bool neg,
                  Dnf* out);
  bool Product(Dnf* acc, const Dnf& other);
  bool ForallEffects(const CEffect& e, size_t var, const Dnf& condition,
                     std::map<Conj, EffectSets>* out);

  const Names& names_;
  const KeyMap& init_atoms_;
  Binding& binding_;
  FactTable& facts_;
  Budget& budget_;
};

}  // namespace nmr_deliberation::planning::grounding

#endif  // NMR_DELIBERATION_SRC_PLANNING_GROUNDING_NORMAL_FORM_H_
