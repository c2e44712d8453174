// The facts of a grounding as they are created: positive atoms, their
// negations (facts of their own) and the artificial goal, numbered in the
// order they first appear.
#ifndef NMR_DELIBERATION_SRC_PLANNING_GROUNDING_FACTS_H_
#define NMR_DELIBERATION_SRC_PLANNING_GROUNDING_FACTS_H_

#include <cstddef>
#include <string>
#include <vector>

#include "keys.h"
#include "normalise.h"

namespace nmr_deliberation::planning::grounding {

class FactTable {
 public:
  size_t size() const { return positive_of_.size(); }

  // For the negation (not p): the fact p; -1 for any other fact.
  int positive_of(int fact) const { return positive_of_[fact]; }
  // The atom of a positive fact; an empty key for the others.
  const Key& key(int fact) const { return keys_[fact]; }

  // A fact without a key: the artificial goal (`positive` -1), or the
  // negation of the positive fact `positive`.
  int NewFact(int positive) {
    const int id = static_cast<int>(positive_of_.size());
    positive_of_.push_back(positive);
    keys_.emplace_back();
    return id;
  }

  // The fact of an atom, created on first use.
  int Positive(const Key& atom) {
    const Key key = atom;  // `atom` may live in a scratch key being reused
    bool inserted = false;
    const int next = static_cast<int>(positive_of_.size());
    const int id = positive_.FindOrInsert(key, next, &inserted);
    if (inserted) {
      NewFact(-1);
      keys_[id] = key;
    }
    return id;
  }

  // The fact (not atom), created on first use (with the atom's).
  int Negative(const Key& atom) {
    const int pos = Positive(atom);
    if (const int* id = negative_.Find(keys_[pos])) return *id;
    const int id = NewFact(pos);
    negative_.Insert(keys_[pos], id);
    return id;
  }

  // "(on a b)", "(not (on a b))", or "(goal-reached)" for the artificial
  // goal.
  std::string Name(int fact, const Names& names) const;

 private:
  KeyMap positive_, negative_;
  std::vector<int> positive_of_;
  std::vector<Key> keys_;
};

}  // namespace nmr_deliberation::planning::grounding

#endif  // NMR_DELIBERATION_SRC_PLANNING_GROUNDING_FACTS_H_
