// Object symmetries of a grounded task, for pruning states that are
// symmetric to states already seen (in the spirit of Pochter, Zohar &
// Rosenschein, "Exploiting problem symmetries in state-based planners",
// AAAI 2011, restricted to permutations of objects).
//
// Two objects are interchangeable when swapping their names everywhere maps
// the initial state to itself, the goal to itself and the set of ground
// actions to itself. Such swaps generate, for each class of mutually
// interchangeable objects, every permutation of the class; the search keeps
// real states and actions and uses a canonical representative of each
// state's orbit only to recognise duplicates. Two states with the same
// representative are images of each other under a symmetry, so one reaches
// the goal exactly when the other does, with plans of the same length: it is
// sound to prune the second.
//
// Detection works on the ground task alone: a fact's objects are read from
// its name, "(pred a b)" or "(not (pred a b))", and each candidate swap is
// checked against every fact and action that mentions one of its objects, so
// objects the task treats differently (a constant that an action names,
// objects named differently in the goal or in the initial state) are never
// swapped. Symmetries that must move several classes at once (swap u1 with
// u2 only together with v1 and v2) are not found; only the classes' own.
#ifndef NMR_DELIBERATION_PLANNING_SYMMETRY_H_
#define NMR_DELIBERATION_PLANNING_SYMMETRY_H_

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "nmr_deliberation/planning/grounding.h"

namespace nmr_deliberation::planning {

class ObjectSymmetry {
 public:
  // Finds the classes of interchangeable objects of `task`.
  explicit ObjectSymmetry(const Task& task);

  // Classes of at least two objects (indices into Task::objects, sorted),
  // ordered by their smallest object. Objects that appear in no fact are
  // left out: they cannot tell states apart.
  const std::vector<std::vector<int>>& classes() const { return classes_; }

  // The classes' object names, "{a b} {c d e}": for traces and tests.
  std::string Describe() const;

  // Writes into `key` (a bitset of the same size) the canonical
  // representative of the state `bits`: the state with each class's objects
  // renamed in the order of their role in the state (colour refinement over
  // the facts that hold). Symmetric states usually get the same key; states
  // with the same key are always symmetric.
  void Canonical(const uint64_t* bits, uint64_t* key);

  // Removes from each list of actions applicable in the state `bits` those
  // that a symmetry fixing the state maps onto an action kept before them
  // (their successors are symmetric to the kept one's); the order of the
  // rest stays. Only actions that no other shares schema and arguments with
  // are removed.
  void PruneSymmetricActions(const uint64_t* bits,
                             const std::vector<std::vector<int>*>& lists);

 private:
  struct Atom {
    int predicate = -1;     // index of the name with its non-object tokens
    std::vector<int> args;  // objects, in order
  };

  struct VectorHash {
    size_t operator()(const std::vector<int>& v) const;
  };

  void ParseFacts();
  std::vector<std::vector<int>> CandidateGroups() const;
  void IndexActions(const std::vector<std::vector<int>>& groups);
  static uint64_t AtomHash(const Atom& atom, const std::vector<int>& renaming);
  int MapFact(int fact, const std::vector<int>& renaming) const;
  bool ActionSignature(int action, const std::vector<int>& renaming,
                       std::vector<int>* signature) const;
  bool IsTranspositionSymmetry(int a, int b);
  void FindClasses(const std::vector<std::vector<int>>& groups);
  int MarkTies();
  void RefineOnce(const std::vector<int>& facts);
  int Refine(bool all_facts, int distinct);
  void ColourState();
  void CollectFacts(const uint64_t* bits);
  void MarkUniqueActions();

  const Task& task_;
  std::vector<Atom> atoms_;      // per fact
  std::vector<int> fact_table_;  // facts by AtomHash(), -1: empty slot
  std::vector<std::vector<int>> facts_of_object_;
  std::vector<std::vector<int>> actions_of_object_;
  std::unordered_map<std::vector<int>, int, VectorHash> action_index_;
  std::vector<char> in_init_, in_goal_;
  std::vector<std::vector<int>> classes_;
  std::vector<int> class_of_;    // per object, -1 outside every class
  std::vector<int> class_args_;  // per fact: its arguments in a class

  // Scratch space of Canonical().
  std::vector<int> renaming_;  // identity between calls
  std::vector<int> true_facts_, relational_facts_, order_;
  std::vector<uint64_t> colour_, next_colour_;
  std::vector<uint64_t> coloured_;  // the state colour_ is of, if known
  std::vector<std::vector<uint64_t>> incidences_;
  std::vector<char> tied_;
  std::vector<int> slot_of_;  // per object: its colour's slot in MarkTies()
  std::vector<uint64_t> tie_keys_;
  std::vector<int> tie_counts_;
  std::vector<unsigned> tie_stamps_;
  unsigned stamp_ = 0;

  // PruneSymmetricActions(): per action whether its binding is unique, the
  // largest number of arguments, and scratch space.
  std::vector<char> unique_action_;
  size_t max_args_ = 0;
  std::vector<int> action_slots_;
  std::vector<uint64_t> action_keys_;
};

}  // namespace nmr_deliberation::planning

#endif  // NMR_DELIBERATION_PLANNING_SYMMETRY_H_
